#pragma once
// Relation detection during execution (thesis 2.1.2.2, Table 2.3): the rules that fuse vision,
// position, force and tactile data into changes of the touching relations.

#include <array>
#include <span>
#include <string>

#include "lam/core/rel.hpp"

namespace lam {

/// The distance thresholds D_ij of Table 2.3 (metres). They belong to the robot's configuration
/// (robots/*.act: d11, d21, …); the defaults are the standard robots'.
struct RuleThresholds {
  double d11 = 0.06, d21 = 0.08;
  double d51 = 0.01, d52 = 0.20;
  double d61 = 0.01, d62 = 0.20;
  double d71 = 0.02, d72 = 0.10;
  double d81 = 0.01, d91 = 0.015;
};

/// The abstract sensor flags of thesis 2.1.2.2.
struct SensorFlags {
  bool grasped = false;    ///< mean tactile force of all three fingers over a threshold
  bool contact_z = false;  ///< external force on the end effector along z over a threshold
};

/// What the rules look at for one relation R(a, b) at one tick. For the hand's relations
/// R(manip, O), a is the manipulator and b the object.
struct RelationInput {
  double manip_distance_a = 1e9;   ///< ||manip, O_a|| (end effector to the object's position)
  double manip_distance_b = 1e9;   ///< ||manip, O_b||
  double object_distance = 1e9;    ///< ||O_a, O_b|| from vision (surface to surface)
  Rel manip_a = Rel::N;            ///< R(manip, O_a), for rules 5–7
  Rel manip_b = Rel::N;            ///< R(manip, O_b)
  SensorFlags flags;
};

/// The value of a relation after applying `rules` (numbers of Table 2.3) to `current`. A rule
/// only ever moves the relation in its own direction (N→T or T→N); rows without rules use
/// vision alone (rules 8 and 9). Absent relations stay absent.
Rel apply_rules(Rel current, std::span<const int> rules, const RelationInput& in, const RuleThresholds& d);

/// Vision's own verdict (Figure 2.4): touching when the surfaces are closer than the threshold.
Rel vision_relation(double object_distance, double threshold);

}  // namespace lam
