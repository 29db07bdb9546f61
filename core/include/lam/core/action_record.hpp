#pragma once
// What one executed action did, column by column: the scene as each column began and the
// primitives it ran with the goals they were sent to — the stuff of its action data table
// (thesis 3.3.1, Figure 3.20; docs/adt.md).

#include <map>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "lam/core/motion/cartesian_dmp.hpp"
#include "lam/core/primitive.hpp"

namespace lam {

/// Where an object was seen: its centre (world frame, m) and its own heading (rad, frames.hpp's
/// own_heading: from its handle to its head, else along its major axis; 0 for neither).
struct ObjectPlace {
  Eigen::Vector3d position = Eigen::Vector3d::Zero();
  double yaw = 0.0;
};

/// The scene as the action entered a column (or ended: `column` is then the column it ended in).
struct ColumnEntry {
  int column = 0;  ///< 1-based
  double t = 0.0;
  motion::Pose ee;       ///< the tool centre point
  bool grasped = false;  ///< the grasp sensor
  std::map<std::string, ObjectPlace> objects;  ///< as perceived, by name
};

/// One primitive as it ran. `t_end` is negative while it runs.
struct ExecutedPrimitive {
  int column = 0;  ///< 1-based, the column it ran in
  PrimitiveCall call;  ///< as the action writes it
  double t_start = 0.0, t_end = -1.0;
  motion::Pose ee_start, ee_end;
  std::optional<motion::Pose> goal;  ///< where it sent the hand (world frame), for the motions that go somewhere
  /// The object its target role names, and where it was seen as the primitive began: the frame
  /// its offset is in (P_goal = P_obj · T_off, thesis 2.1.2.3). Empty for free, goal or no target.
  std::string target_object;
  std::optional<ObjectPlace> target_place;
  /// done; failed; stopped (by the engine: the relations reached the next column first, or an
  /// error); interrupted (a recovery began, or the action ended).
  std::string ended;
};

struct ActionRecord {
  std::vector<ColumnEntry> entries;  ///< every entry into a column, in order, recoveries included
  std::vector<ExecutedPrimitive> primitives;
  std::optional<ColumnEntry> end;  ///< the scene as the action ended
};

}  // namespace lam
