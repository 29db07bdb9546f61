#pragma once
// The robot as primitives drive it: an arm under Cartesian impedance control (thesis eq. 2.9,
// with a force term for eq. 2.13) and a hand of position- or velocity-controlled joints with
// tactile pads (or, on a gripper without them, the drives' efforts). A backend provides them: the
// simulation, or a real robot cell. Nothing here names a robot, a finger count or a joint index:
// a hand says what joints it has (docs/robots.md, "Embodiments").

#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "lam/core/motion/cartesian_dmp.hpp"
#include "lam/core/plugin.hpp"

namespace lam {

class BOOST_SYMBOL_VISIBLE ArmDriver : public Component {
 public:
  /// The measured end-effector pose and velocity, world frame (metres, m/s).
  virtual motion::Pose pose() const = 0;
  virtual Eigen::Vector3d velocity() const = 0;
  /// The set point X* of the impedance law.
  virtual void command_pose(const motion::Pose& desired) = 0;
  /// F_cmd, added to the impedance law (eq. 2.13); zero ends force control.
  virtual void command_force(const Eigen::Vector3d& force) = 0;
  /// The external force on the end effector (the wrist force/torque sensor), world frame, N.
  virtual Eigen::Vector3d external_force() const = 0;
};

/// A moving joint of a hand, as its driver knows it: the order of positions() and of every
/// joint vector (preshapes, closing speeds).
struct HandJoint {
  enum class Kind { revolute, prismatic };
  std::string name;
  Kind kind = Kind::revolute;
  double lower = 0.0, upper = 0.0;  ///< rad for revolute joints, m for prismatic ones
  double velocity = 0.0;            ///< the drive's top speed, rad/s or m/s (0: not limited)
};

class BOOST_SYMBOL_VISIBLE HandDriver : public Component {
 public:
  /// Which way the fingers move under velocity control: closing on an object (a grasp) or
  /// opening (a release). A hand grips only while it closes.
  enum class Motion { closing, opening };

  /// The moving joints that can be commanded (mimic joints follow their leader and are not listed).
  virtual std::vector<HandJoint> joints() const = 0;
  /// Joint positions: rad (revolute) or m (prismatic), in the order of joints().
  virtual std::vector<double> positions() const = 0;
  /// Move every joint to q at up to `speed` (rad/s or m/s; each joint at most at its own top speed).
  virtual void command_positions(const std::vector<double>& q, double speed) = 0;
  /// Move the joints at these velocities, each joint stopping where its force limit is reached
  /// (grasp and release by velocity control, thesis 2.1.2.3).
  virtual void command_velocities(const std::vector<double>& qdot, Motion motion) = 0;
  /// Stop the fingers where they are; a hand that closed on something keeps squeezing it, as a
  /// hand's motors keep their current.
  virtual void stop_fingers() = 0;
  /// The force (prismatic, N) or torque (revolute, Nm) each joint's drive exerts now, signed
  /// along the joint's axis: how a gripper without tactile pads feels what it holds.
  virtual std::vector<double> efforts() const = 0;
  /// The normal force on each tactile pad, N; empty for a hand without tactile sensing.
  virtual std::vector<double> tactile() const = 0;
  /// For each pad, the finger it is on (0-based), so flags can average per finger.
  virtual std::vector<int> pad_fingers() const = 0;
  /// How far the fingers reach now, m: `out` from the grasp axis (the line through the grasp
  /// centre along the hand's approach), the footprint that must pass through an opening; `lead`
  /// the point of the fingers that reaches farthest along the approach (a pointing fingertip, a
  /// fist's knuckle), from the grasp centre in the hand's own axes (z: the approach), and `down()`
  /// how far that is beyond the grasp centre; `palm` how far the palm's foremost point stands
  /// back from the grasp centre along the approach (how deep an object goes in between the
  /// fingers before it meets the palm), and `palm_out` how far the palm reaches out from the
  /// grasp axis. Nothing when the hand does not know its own shape; a preshape is then never
  /// narrowed.
  struct FingerReach {
    double out = 0.0;
    Eigen::Vector3d lead = Eigen::Vector3d::Zero();
    double palm = 0.0;
    double palm_out = 0.0;
    double down() const { return lead.z(); }
  };
  virtual std::optional<FingerReach> finger_reach() const { return std::nullopt; }
};

}  // namespace lam
