#pragma once
// The force term of arm_exert (thesis eq. 2.14), added to the impedance law's wrench (eq. 2.13):
//
//   F_cmd = F_des + K_p (F_des − f) + K_I ∫ (F_des − f) dt
//
// f is the force the hand exerts on the world (minus what the wrist sensor feels). The PI part
// acts only along F_des: sideways, the hand stays position-controlled (the parallel scheme the
// thesis cites), so friction met while pushing or sawing is not fought by the force loop. The
// integral is bounded, and forgotten when the desired force changes, so a hand pressing on
// nothing does not wind up.

#include <algorithm>

#include <Eigen/Dense>

namespace lam::sim {

class ForceController {
 public:
  ForceController(double kp, double ki, double integral_limit) : kp_(kp), ki_(ki), limit_(integral_limit) {}

  /// The commanded force for a desired force and the force measured on the world, after dt.
  Eigen::Vector3d command(const Eigen::Vector3d& desired, const Eigen::Vector3d& exerted, double dt) {
    if (desired != desired_) {
      desired_ = desired;
      integral_ = 0.0;
    }
    const double magnitude = desired.norm();
    if (magnitude == 0.0) return Eigen::Vector3d::Zero();
    const Eigen::Vector3d along = desired / magnitude;
    const double error = magnitude - exerted.dot(along);
    integral_ = std::clamp(integral_ + error * dt, -limit_ / std::max(ki_, 1e-9), limit_ / std::max(ki_, 1e-9));
    return desired + (kp_ * error + ki_ * integral_) * along;
  }

 private:
  double kp_, ki_, limit_;
  Eigen::Vector3d desired_ = Eigen::Vector3d::Zero();
  double integral_ = 0.0;
};

}  // namespace lam::sim
