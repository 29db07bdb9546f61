#pragma once
// The robot as primitives drive it: an arm under Cartesian impedance control (thesis eq. 2.9,
// with a force term for eq. 2.13) and a hand of position- or velocity-controlled joints with
// tactile pads. A backend provides them: the simulation, or a real robot cell.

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

class BOOST_SYMBOL_VISIBLE HandDriver : public Component {
 public:
  /// Joint angles, radians.
  virtual std::vector<double> positions() const = 0;
  /// Move every joint to q at up to `speed` rad/s (preshapes).
  virtual void command_positions(const std::vector<double>& q, double speed) = 0;
  /// Move the joints at these velocities, each joint stopping where its force limit is reached
  /// (grasp and release by velocity control, thesis 2.1.2.3).
  virtual void command_velocities(const std::vector<double>& qdot) = 0;
  /// The normal force on each tactile pad, N.
  virtual std::vector<double> tactile() const = 0;
  /// For each pad, the finger it is on (0-based), so flags can average per finger.
  virtual std::vector<int> pad_fingers() const = 0;
};

}  // namespace lam
