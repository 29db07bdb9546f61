#pragma once
// Drivers for testing primitives without a world: an arm that is where it is told at once, a
// hand with no joints, and a context of the two with nothing to see.

#include "lam/core/drivers.hpp"
#include "lam/core/primitive_runtime.hpp"

namespace lam::test {

class FollowingArm : public ArmDriver {
 public:
  explicit FollowingArm(Eigen::Vector3d at = {0.4, 0.0, 0.3}) : pose_{at, Eigen::Quaterniond::Identity()} {}
  motion::Pose pose() const override { return pose_; }
  Eigen::Vector3d velocity() const override { return Eigen::Vector3d::Zero(); }
  void command_pose(const motion::Pose& desired) override { pose_ = desired; }
  void command_force(const Eigen::Vector3d&) override {}
  Eigen::Vector3d external_force() const override { return force; }
  Eigen::Vector3d force = Eigen::Vector3d::Zero();  ///< what the world pushes the hand with

 private:
  motion::Pose pose_;
};

class NoHand : public HandDriver {
 public:
  std::vector<HandJoint> joints() const override { return {}; }
  std::vector<double> positions() const override { return {}; }
  void command_positions(const std::vector<double>&, double) override {}
  void command_velocities(const std::vector<double>&, Motion) override {}
  void stop_fingers() override {}
  std::vector<double> efforts() const override { return {}; }
  std::vector<double> tactile() const override { return {}; }
  std::vector<int> pad_fingers() const override { return {}; }
};

/// What a primitive that only moves the arm sees: the arm above, no hand joints, no objects.
class BareContext : public PrimitiveContext {
 public:
  ArmDriver& arm() override { return arm_; }
  HandDriver& hand() override { return hand_; }
  const PerceivedObject* object(Role, bool) const override { return nullptr; }
  std::vector<double> preshape(const std::string&) const override { return {}; }
  std::optional<Eigen::Vector3d> goal() const override { return std::nullopt; }
  std::string default_preshape() const override { return "power"; }
  bool grasped() const override { return false; }

  FollowingArm arm_;
  NoHand hand_;
};

}  // namespace lam::test
