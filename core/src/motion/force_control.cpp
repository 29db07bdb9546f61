#include "lam/core/motion/force_control.hpp"

namespace lam::motion {

Eigen::Vector3d ForceController::command(const Eigen::Vector3d& desired, const Eigen::Vector3d& measured,
                                         double dt) {
  const Eigen::Vector3d error = desired - measured;
  integral_ += error * dt;
  return desired + kp_ * error + ki_ * integral_;
}

}  // namespace lam::motion
