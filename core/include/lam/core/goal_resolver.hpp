#pragma once
// Where arm_move takes the hand (thesis eq. 2.1, P_goal = P_obj · T_off; docs/dsl.md, arm_move):
// a pure function of what the robot perceives and how the call asks — the target's frame, the
// offset in the world's or the frame's axes, the point of a held object that goes there, and the
// turns of the hand about the vertical. No driver, no clock: unit-tested on its own.

#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "lam/core/frames.hpp"
#include "lam/core/motion/cartesian_dmp.hpp"
#include "lam/core/perception.hpp"
#include "lam/core/primitive_runtime.hpp"

namespace lam {

struct GoalRequest {
  enum class Target { object, free, goal };
  Target target = Target::free;
  std::string target_name;                       ///< the role's name, for messages
  std::optional<PerceivedObject> object;         ///< Target::object: as aimed at (pose = current or initial)
  std::optional<PerceivedObject> object_now;     ///< Target::object: in the current picture (the grasp-height rule)
  std::optional<DeclaredFrame> declared;         ///< the frame the target's class declares
  Eigen::Vector3d place = Eigen::Vector3d::Zero();  ///< Target::free: the robot's start; Target::goal: the goal place
  double place_top = 0.0;                        ///< Target::goal: where main's top will be

  std::string from = "center";                   ///< the target's frame
  std::optional<std::string> held_point;         ///< center or bottom; default: bottom onto `top`, else center
  Eigen::Vector3d offset = Eigen::Vector3d::Zero();
  /// The axes of the offset and the heading: the world's, the target frame's own, the hand's as it
  /// will be at the goal (z its approach, from the palm out between the fingers: back off along
  /// it, a grasp from the side), or a horizontal line's (`line`).
  enum class Axes { world, own, hand, line };
  Axes axes = Axes::world;
  /// axes = line(A, B): from A's centre (or the robot's base) to B's; x along it, y to its left, z up.
  struct Line {
    Eigen::Vector3d from = Eigen::Vector3d::Zero(), to = Eigen::Vector3d::Zero();
    std::string text;  ///< as written, for messages
  };
  std::optional<Line> line;
  Eigen::Vector3d along = Eigen::Vector3d::Zero();  ///< a further offset along the target's major axis
  bool initial = false;                          ///< pose = initial
  /// from = over(R) (or the older over = R): R's x and y at the target's top.
  std::optional<PerceivedObject> over;
  /// Older forms: away_from / toward turn a world offset to the line between the target and that
  /// object; bearing measures the heading from the line from the base to it; facing turns the
  /// hand's open side towards it.
  std::optional<PerceivedObject> away_from, toward, facing, bearing;
  /// bring = OBJ: the hand moves OBJ (pushes it, or holds it) along the line from OBJ's centre to
  /// the target's until their boxes meet: it aims at OBJ's frame `from`, moved that far, the
  /// offset in the line's axes (x along it, y to its left, z up); `over`, `along` and the turn to
  /// an elongated target do not apply.
  std::optional<PerceivedObject> bring;
  /// With bring: the other objects the action names (not the brought one, the target or what it
  /// rests on), as perceived now. One that stands in the brought object's straight way makes the
  /// hand go round it (ResolvedGoal::via).
  std::vector<PerceivedObject> in_the_way;
  /// How far the hand's fingers reach out from the grasp axis now (HandDriver::FingerReach): going
  /// round, the hand must pass as well as what it brings. 0 when the hand does not say.
  double hand_out = 0.0;
  /// How far the palm reaches out from the grasp axis (HandDriver::FingerReach::palm_out): going
  /// round an object taller than where the palm passes (the grasp centre plus `palm_depth`, the
  /// hand pointing down), the palm must pass it too. 0 when the hand does not say.
  double palm_out = 0.0;
  /// Going round, the hand keeps at least this far from the base horizontally where it can
  /// (an arm does not reach down to the table close to its base): the robot's `start`.
  double inner_reach = 0.0;
  std::optional<double> heading, yaw;            ///< yaw: a further turn
  std::optional<double> grasp_height;            ///< the preshape's height over a flat object's bottom
  /// The side the preshape leaves open, in the hand's axes: what `facing` turns to the object.
  Eigen::Vector3d open_side = -Eigen::Vector3d::UnitY();
  double fingers_deeper = 0.0;                   ///< how much deeper a narrowed preshape's fingers reach
  /// How far the palm stands back from the grasp centre along the approach (HandDriver::
  /// FingerReach::palm): taken from above, an object goes no deeper between the fingers.
  std::optional<double> palm_depth;
  /// A striking hand's leading point from the grasp centre, in the hand's axes: it goes to the
  /// goal instead of the grasp centre (PrimitiveContext::fingers_lead).
  std::optional<Eigen::Vector3d> fingers_lead;
  /// The preshape's grasp centre from the tool centre point, in the hand's axes, when it is not
  /// the tool centre point (RobotDecl::preshape_centre): it goes to the goal instead.
  std::optional<Eigen::Vector3d> grasp_centre;
  /// aim = tcp: the tool centre point goes to the target point plus offset — not what the hand
  /// holds, and with none of the hand's own rules (lead point, grasp height, narrowed depth): a
  /// T_off learned from a recording (thesis 3.2.3.2: the manipulator's pose to the target).
  bool aim_tcp = false;

  motion::Pose hand;                             ///< the hand now
  std::optional<PrimitiveContext::Held> in_hand;  ///< what the hand holds
  bool target_in_hand = false;                   ///< the hand holds the target itself
  Eigen::Vector3d base = Eigen::Vector3d::Zero();  ///< the robot's base, for `bearing`
};

struct ResolvedGoal {
  motion::Pose pose;
  std::string error;  ///< why there is none (a frame the target lacks)
  /// Where the hand passes first, in order, turned as at `pose`: bringing an object round one in
  /// its way.
  std::vector<Eigen::Vector3d> via;
};

ResolvedGoal resolve_goal(const GoalRequest& request);

/// Which way a hand axis points about the vertical, from the world's x axis.
double heading_of(const Eigen::Quaterniond& hand, const Eigen::Vector3d& axis);
/// The hand turned by `angle` about the vertical.
Eigen::Quaterniond turned(const Eigen::Quaterniond& hand, double angle);

}  // namespace lam
