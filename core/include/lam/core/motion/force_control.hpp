#pragma once
// Parallel position/force control (thesis eqs. 2.13–2.14): the Cartesian impedance command gets
//   F_cmd = F_des + K_p (F_des − f) + K_I ∫ (F_des − f) dt
// added, so the arm presses with F_des along the constrained directions while the position
// controller keeps moving it in the others.

#include <Eigen/Core>

namespace lam::motion {

class ForceController {
 public:
  ForceController(double kp, double ki) : kp_(kp), ki_(ki) {}

  /// F_cmd for the desired and the measured force (the force the end effector exerts), after dt.
  Eigen::Vector3d command(const Eigen::Vector3d& desired, const Eigen::Vector3d& measured, double dt);
  void reset() { integral_.setZero(); }

 private:
  double kp_, ki_;
  Eigen::Vector3d integral_ = Eigen::Vector3d::Zero();
};

}  // namespace lam::motion
