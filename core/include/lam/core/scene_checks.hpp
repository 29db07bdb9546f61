#pragma once
// Checks of a scene's geometry before anything moves (docs/dsl.md, "Scenes are checked"): an
// object off the table, one resting on another's edge, a place beyond the robot's reach. Each
// problem is a sentence naming the object and the numbers, for the loader to report at the
// object's line.

#include <string>
#include <vector>

#include "lam/core/object_class.hpp"
#include "lam/core/robot.hpp"
#include "lam/core/scene.hpp"

namespace lam {

struct PlacementProblem {
  std::string object;   ///< the object the problem is reported at
  std::string message;  ///< a sentence
};

/// Objects whose centre is off the table's top, and objects written to rest (at (x, y)) where
/// their footprint overlaps an object below them but their centre is not over its top (for a
/// ball or a lying capsule, not within 1 cm of its crest), so that they would rest on its edge.
/// An object inside a vessel's opening, or centred on another, is meant to be there.
std::vector<PlacementProblem> check_placements(const Scene& scene, const ClassLibrary& classes);

/// Why the place (x, y) is not on the scene's table top ("" when it is, or the scene has none).
std::string off_table(const Scene& scene, const ClassLibrary& classes, double x, double y);

/// Why the hand of `robot` (placed where its scene puts it) cannot reach (x, y): "0.88 m from
/// the base of my_robot, which reaches 0.85 m"; "" when it can.
std::string beyond_reach(const RobotDecl& robot, double x, double y);

}  // namespace lam
