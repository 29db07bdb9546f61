#include "recovery_motion.hpp"

#include <algorithm>

namespace lam::run {

void RecoveryMotion::start(ArmDriver& arm, HandDriver& hand, bool open_hand, const std::vector<double>& closing,
                           const Eigen::Quaterniond& start_orientation) {
  arm.command_force(Eigen::Vector3d::Zero());
  if (open_hand) {
    // Open the way the hand closed from its preshape (a joint that turns fingers about the palm
    // keeps its place).
    std::vector<double> qdot = closing;
    for (double& v : qdot) v *= -0.8;
    hand.command_velocities(qdot, HandDriver::Motion::opening);
  }
  motion::Pose up = arm.pose();
  up.position.z() = std::max(up.position.z() + 0.15, 0.30);
  up.orientation = start_orientation;
  retract_.emplace(arm.pose(), up, 1.5);
  retract_->join(arm.pose().position, arm.velocity());
  time_ = 0.0;
}

bool RecoveryMotion::tick(ArmDriver& arm, double dt) {
  time_ += dt;
  arm.command_pose(retract_->step(dt));
  return time_ >= 2.0;
}

}  // namespace lam::run
