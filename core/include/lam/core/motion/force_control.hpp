#pragma once
// Parallel position/force control (thesis eqs. 2.13–2.14): the Cartesian impedance command gets
//   F_cmd = F_des + K_p (F_des − f) + K_I ∫ (F_des − f) dt
// added, so the arm presses with F_des along the constrained direction while the position
// controller keeps moving it in the others. f is the force the end effector exerts on the world.
//
// The PI part acts only along F_des: sideways the arm stays position-controlled (the parallel
// scheme the thesis cites), so friction met while pushing or sawing is not fought by the force
// loop. The integral is bounded, and forgotten when F_des changes, so a hand pressing on nothing
// does not wind up.

#include <limits>

#include <Eigen/Core>

namespace lam::motion {

class ForceController {
 public:
  /// `integral_limit`: the most, in newtons, the integral term may add.
  ForceController(double kp, double ki, double integral_limit = std::numeric_limits<double>::infinity())
      : kp_(kp), ki_(ki), limit_(integral_limit) {}

  /// F_cmd for the desired and the measured force (the force the end effector exerts), after dt.
  Eigen::Vector3d command(const Eigen::Vector3d& desired, const Eigen::Vector3d& measured, double dt);
  void reset() { integral_ = 0.0; }

 private:
  double kp_, ki_, limit_;
  Eigen::Vector3d desired_ = Eigen::Vector3d::Zero();
  double integral_ = 0.0;  ///< ∫ (|F_des| − f · F̂_des) dt
};

}  // namespace lam::motion
