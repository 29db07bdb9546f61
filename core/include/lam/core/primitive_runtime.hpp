#pragma once
// The running side of a primitive (thesis 2.1.2.3): the engine starts it with its bound call,
// ticks it every control cycle, and stops it as soon as the relations reach the next column.
// Plugins provide primitives by implementing this interface (docs/plugins.md).

#include <string>
#include <vector>

#include "lam/core/drivers.hpp"
#include "lam/core/frames.hpp"
#include "lam/core/perception.hpp"
#include "lam/core/primitive.hpp"
#include "lam/core/robot.hpp"
#include "lam/core/role.hpp"

namespace lam {

/// What a primitive reports each tick.
struct PrimitiveStatus {
  enum class Kind { running, done, failed };
  Kind kind = Kind::running;
  std::string reason;  ///< why it failed
  /// A failure no recovery can mend (a target out of the arm's reach): the action fails at once
  /// instead of retrying what would fail the same way.
  bool permanent = false;

  static PrimitiveStatus running() { return {}; }
  static PrimitiveStatus done() { return {Kind::done, {}}; }
  static PrimitiveStatus failed(std::string why) { return {Kind::failed, std::move(why)}; }
  static PrimitiveStatus impossible(std::string why) { return {Kind::failed, std::move(why), true}; }
};

/// What a primitive may use while it runs.
class PrimitiveContext {
 public:
  virtual ~PrimitiveContext() = default;
  virtual ArmDriver& arm() = 0;
  virtual HandDriver& hand() = 0;
  /// The object bound to a role in the picture the primitives aim by (taken as the action began
  /// or after its last recovery), or at the start of the action; nullptr when the role is not
  /// bound or the object is not seen.
  virtual const PerceivedObject* object(Role role, bool at_start = false) const = 0;
  /// The object bound to a role as this tick's picture sees it: vision runs through the action
  /// (thesis Table 2.3, rules 8 and 9), so a primitive can tell whether an object followed the hand.
  virtual const PerceivedObject* seen(Role role) const { return object(role, false); }
  /// The joint angles of one of the robot's preshapes; empty when it has none of that name.
  virtual std::vector<double> preshape(const std::string& name) const = 0;
  /// Where arm_move(goal) takes the main object's centre: the invocation's `goal = (x, y)` on
  /// the secondary object, or the main object's start moved by the action's `shift`.
  virtual std::optional<Eigen::Vector3d> goal() const = 0;
  /// The preshape hand_preshape() uses without a shape: the `grasp` of the handled object's class.
  virtual std::string default_preshape() const = 0;
  /// The role of the object the action's hand takes: main, or the tool.
  virtual Role handled() const { return Role::main; }
  /// The hand holds something (the `grasped` sensor, thesis 2.1.2.2), confirmed: the sensor has
  /// said so for a short while (a fingertip knocked by an object stalls for a few milliseconds).
  virtual bool grasped() const = 0;
  /// What the `grasped` sensor says this instant, unconfirmed: where closing fingers stop.
  virtual bool grasp_felt() const { return grasped(); }
  /// The role of the object in the hand — the action's handled object (main, or the tool) while
  /// the hand holds it — and where it sits: its centre as perceived in the latest picture (not
  /// the one primitives aim by: it moves with the hand). Nothing while the hand holds nothing.
  struct Held {
    Role role;
    PerceivedObject now;
    Eigen::Quaterniond hand_at_grip = Eigen::Quaterniond::Identity();  ///< the hand's orientation as it took hold
  };
  virtual std::optional<Held> held() const { return std::nullopt; }
  /// The frame the class of the object in a role declares (`frame = NAME(at = …)`), if any.
  virtual std::optional<DeclaredFrame> declared_frame(Role role) const { (void)role; return std::nullopt; }
  /// The robot the action runs on (its preshapes and how they close), or nullptr.
  virtual const RobotDecl* robot() const { return nullptr; }
  /// The preshape the hand was last put in by hand_preshape, in this action; empty if none.
  virtual std::string preshape_in_use() const { return {}; }
  /// `deeper`: how much deeper the fingers reach along the approach than in the preshape as
  /// declared, after narrowing it into a vessel; a grasp from above then aims that much higher.
  virtual void use_preshape(const std::string& name, double deeper = 0.0) { (void)name, (void)deeper; }
  virtual double preshape_deeper() const { return 0.0; }
  /// For a hand shaped to strike (point, fist): its fingers' leading point, from the grasp centre
  /// in the hand's axes (HandDriver::FingerReach::lead). That point, not the empty grasp centre,
  /// is what moves to an object aim at. Nothing otherwise; use_preshape clears it.
  virtual void lead_with(std::optional<Eigen::Vector3d> point) { (void)point; }
  virtual std::optional<Eigen::Vector3d> fingers_lead() const { return std::nullopt; }
};

class BOOST_SYMBOL_VISIBLE Primitive : public Component {
 public:
  virtual void start(const PrimitiveCall& call, PrimitiveContext& context) = 0;
  virtual PrimitiveStatus tick(PrimitiveContext& context, double dt) = 0;
  /// Ends the primitive now; it must leave the robot in a safe, still state.
  virtual void stop(PrimitiveContext& context) = 0;
  /// Where the primitive is taking the end effector, for traces and plots; none by default.
  virtual std::optional<Eigen::Vector3d> goal() const { return std::nullopt; }
  /// The whole pose a motion to one pose ends at (arm_move, arm_rotate), once started: what a
  /// demonstrating operator reaches for in its own way (docs/learning.md). None by default, and
  /// when the goal could not be resolved.
  virtual std::optional<motion::Pose> goal_pose() const { return std::nullopt; }
  /// Why the relations may not move on to the next column while this primitive runs: it has not
  /// yet done what the column is for (arm_move(goal) before main is at the goal: a pushed object
  /// that slips from under the hand leaves it early, thesis Figure 4.3). Nothing by default.
  virtual std::optional<std::string> unfinished(const PrimitiveContext& context) const {
    (void)context;
    return std::nullopt;
  }
};

}  // namespace lam
