#pragma once
// A primitive found in a recording (thesis 3.2.3): its type, its target and parameters, when it
// ran and in which SEC column.

#include <string>
#include <string_view>
#include <vector>

#include <Eigen/Core>

#include "lam/learning/target_measures.hpp"

namespace lam::learning {

enum class PrimitiveType { arm_move, arm_rotate, arm_move_periodic, arm_exert, hand_preshape, hand_grasp, hand_release };

std::string_view type_name(PrimitiveType type);

struct LearnedPrimitive {
  PrimitiveType type = PrimitiveType::arm_move;
  /// arm_move: the target's role name, or "free" when no object fits (thesis 3.2.3.2).
  std::string target;
  /// arm_move: the target as it was at the action's start (it is in the hand now: a lift).
  bool initial = false;
  /// arm_move: the role whose x and y the target's frame takes, at the target's top (`from =
  /// over(ROLE)`): the lift of what the hand took off the target, over where it was.
  std::string over;
  /// arm_move: T_off's translation, from the target's centre (or `over`'s place) to where the tool centre point goes
  /// (thesis 3.2.3.2: the manipulator's pose relative to the target), in the world's axes; the
  /// action writes it with `aim = tcp`.
  Eigen::Vector3d offset = Eigen::Vector3d::Zero();
  Eigen::Vector3d force = Eigen::Vector3d::Zero();  ///< arm_exert, world axes (N)
  Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();  ///< arm_rotate, in the world's axes
  double angle = 0.0;                               ///< arm_rotate, rad
  Eigen::Vector3d amplitude = Eigen::Vector3d::Zero();  ///< arm_move_periodic: a of eq. 2.10
  Eigen::Vector3d cosine = Eigen::Vector3d::Zero();     ///< arm_move_periodic: b of eq. 2.10
  double omega = 0.0;                                   ///< arm_move_periodic, rad/s
  /// arm_move: the objects it was measured against and the measures (eqs. 3.3–3.9, Figure 3.15).
  std::vector<std::string> candidates;
  TargetMeasures measures;
  std::string shape;  ///< hand_preshape: the robot's grasp type its posture is nearest, if any is near
  double t_start = 0.0, t_end = 0.0;
  /// When it first moves faster than the motion threshold (its slow start, included in
  /// t_start, may reach back into the column before): what assigns it its column.
  double t_onset = 0.0;
  /// arm_move: where the tool centre point went, from its start to its end (m).
  Eigen::Vector3d displacement = Eigen::Vector3d::Zero();
  int column = 0;  ///< 1-based SEC column it starts in

  /// What the vote of thesis Table 3.3 counts: the type, and an arm_move's target.
  std::string kind() const;
  /// The primitive as an `.act` call, e.g. `arm_move(main, offset = (0, 0, 10 cm), duration = 1.5 s)`.
  std::string call() const;
};

}  // namespace lam::learning
