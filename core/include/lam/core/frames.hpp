#pragma once
// An object's frames (thesis 2.1.2.3: a primitive's goal is an object's pose times an offset,
// P_goal = P_obj · T_off): named points on the object that a primitive aims at, each with the
// object's own axes — x along its heading (from its handle to its head, else its major axis),
// z up. Every object has the frames of its shape; a class may declare one more
// (`frame = grip(at = (-7 cm, 0, 0))`, in its own axes from its centre). docs/dsl.md, "Frames".

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <Eigen/Core>

#include "lam/core/perception.hpp"

namespace lam {

struct Frame {
  Eigen::Vector3d origin = Eigen::Vector3d::Zero();
  double heading = 0.0;  ///< the frame's x axis about the vertical, from the world's x axis

  /// A point given in the frame's axes, in the world.
  Eigen::Vector3d point(const Eigen::Vector3d& local) const;
  /// A direction given in the frame's axes (a length vector), in world axes.
  Eigen::Vector3d direction(const Eigen::Vector3d& local) const;
};

/// A frame a class declares: its name and where it is in the object's own axes from its centre.
struct DeclaredFrame {
  std::string name;
  Eigen::Vector3d at = Eigen::Vector3d::Zero();
};

/// The frames every object's shape gives it: center, top (the middle of its top), bottom (the
/// middle of its lowest point), rest (where an object put on it comes to rest: its top, or an
/// open vessel's inner floor; arm_move takes the floor when what the hand holds fits through the
/// opening), and for an object with a handle, handle (the handle's middle) and head (what the
/// handle holds: the object's centre).
inline const std::vector<std::string> kShapeFrames = {"center", "top", "bottom", "rest", "handle", "head"};

/// Which way an object's own x axis points about the vertical: from its handle to its head, else
/// along its major axis; 0 when it has neither.
double own_heading(const PerceivedObject& o);

/// The height of an object's lowest point (as far below its centre as its top is above, when the
/// perception does not say).
double bottom_of(const PerceivedObject& o);

/// The frame `name` of an object, from its shape or the frame its class declares; nullopt when it
/// has none of that name (a handle on an object without one).
std::optional<Frame> object_frame(const PerceivedObject& o, std::string_view name,
                                  const std::optional<DeclaredFrame>& declared = std::nullopt);

/// The names of an object's frames, for messages.
std::vector<std::string> frame_names(const PerceivedObject& o, const std::optional<DeclaredFrame>& declared);

}  // namespace lam
