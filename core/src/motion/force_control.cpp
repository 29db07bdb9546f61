#include "lam/core/motion/force_control.hpp"

#include <algorithm>

namespace lam::motion {

Eigen::Vector3d ForceController::command(const Eigen::Vector3d& desired, const Eigen::Vector3d& measured,
                                         double dt) {
  if (desired != desired_) {
    desired_ = desired;
    integral_ = 0.0;
  }
  const double magnitude = desired.norm();
  if (magnitude == 0.0) return Eigen::Vector3d::Zero();
  const Eigen::Vector3d along = desired / magnitude;
  const double error = magnitude - measured.dot(along);
  const double bound = ki_ > 0.0 ? limit_ / ki_ : 0.0;
  integral_ = std::clamp(integral_ + error * dt, -bound, bound);
  return desired + (kp_ * error + ki_ * integral_) * along;
}

}  // namespace lam::motion
