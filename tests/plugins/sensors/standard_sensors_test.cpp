// The sensor flags of thesis 2.1.2.2 on recorded readings.

#include "standard_sensors.hpp"

#include <gtest/gtest.h>

namespace lam::sensors {
namespace {

class FakeArm : public ArmDriver {
 public:
  motion::Pose pose() const override { return {}; }
  Eigen::Vector3d velocity() const override { return Eigen::Vector3d::Zero(); }
  void command_pose(const motion::Pose&) override {}
  void command_force(const Eigen::Vector3d&) override {}
  Eigen::Vector3d external_force() const override { return force; }
  Eigen::Vector3d force = Eigen::Vector3d::Zero();
};

class FakeHand : public HandDriver {
 public:
  std::vector<HandJoint> joints() const override { return std::vector<HandJoint>(7, {"j", HandJoint::Kind::revolute, -1.57, 1.57, 1.0}); }
  std::vector<double> positions() const override { return std::vector<double>(7, 0.0); }
  void command_positions(const std::vector<double>&, double) override {}
  void command_velocities(const std::vector<double>&, Motion) override {}
  void stop_fingers() override {}
  std::vector<double> efforts() const override { return drives; }
  std::vector<double> tactile() const override { return pads; }
  std::vector<int> pad_fingers() const override { return {0, 0, 1, 1, 2, 2}; }
  std::vector<double> pads = std::vector<double>(6, 0.0);
  std::vector<double> drives = std::vector<double>(7, 0.0);  ///< positive closes (no preshape says otherwise)
};

/// A parallel gripper without pads: one drive (a mimic moves the other finger), 0–4 cm a finger.
class FakeGripper : public HandDriver {
 public:
  std::vector<HandJoint> joints() const override { return {{"finger", HandJoint::Kind::prismatic, 0.0, 0.04, 0.05}}; }
  std::vector<double> positions() const override { return {width}; }
  void command_positions(const std::vector<double>&, double) override {}
  void command_velocities(const std::vector<double>&, Motion) override {}
  void stop_fingers() override {}
  std::vector<double> efforts() const override { return {effort}; }
  std::vector<double> tactile() const override { return {}; }
  std::vector<int> pad_fingers() const override { return {}; }
  double width = 0.04, effort = 0.0;
};

RobotDecl robot(double grasp, double contact) {
  return {"r", {{"grasp_threshold", Value{Quantity{grasp, Dimension::force}}},
                {"contact_threshold", Value{Quantity{contact, Dimension::force}}}},
          {}};
}

/// `grasped` of a robot with a 0.5 N grasp threshold.
std::unique_ptr<Sensor> grasp_sensor() {
  auto grasped = make("grasped");
  grasped->configure(robot(0.5, 3.0));
  return grasped;
}

TEST(Sensors, GraspedNeedsEveryFingerOverTheThreshold) {
  const auto grasps = [](std::vector<double> pads) {
    auto grasped = make("grasped");
    grasped->configure(robot(0.5, 3.0));
    FakeArm arm;
    FakeHand hand;
    hand.pads = std::move(pads);
    return grasped->read(arm, hand);
  };
  EXPECT_FALSE(grasps({0, 0, 0, 0, 0, 0}));
  EXPECT_TRUE(grasps({1.0, 0.2, 0.9, 0.5, 0.8, 0.4}));   // means 0.6, 0.7, 0.6
  EXPECT_FALSE(grasps({2.0, 2.0, 2.0, 2.0, 0.0, 0.0}));  // the third finger feels nothing
  EXPECT_FALSE(grasps({2.0, 2.0, 2.0, 2.0, 0.3, 0.3}));  // under the threshold: not yet a grasp
}

TEST(Sensors, FingersPushedOpenTakeNothingUp) {
  const auto grasped = grasp_sensor();
  FakeArm arm;
  FakeHand hand;
  // Letting go low over the table: every fingertip presses on it as the drives open the hand.
  hand.pads = {0.0, 2.0, 0.0, 1.5, 0.0, 3.0};
  hand.drives = std::vector<double>(7, -0.4);
  EXPECT_FALSE(grasped->read(arm, hand));
  hand.drives = std::vector<double>(7, 0.4);  // closing on it: a grasp
  EXPECT_TRUE(grasped->read(arm, hand));
  hand.drives = std::vector<double>(7, -0.4);  // once held, only the pads let go
  EXPECT_TRUE(grasped->read(arm, hand));
}

TEST(Sensors, GraspedLetsGoOnlyWhenFewerThanTwoFingersStillPress) {
  const auto grasped = grasp_sensor();
  FakeArm arm;
  FakeHand hand;
  hand.pads = {1.0, 1.0, 1.0, 1.0, 1.0, 1.0};
  EXPECT_TRUE(grasped->read(arm, hand));
  hand.pads = {1.0, 1.0, 1.0, 1.0, 0.2, 0.0};  // a fingertip bouncing as the grip settles
  EXPECT_TRUE(grasped->read(arm, hand));
  EXPECT_TRUE(grasped->read(arm, hand));  // reading again changes nothing
  hand.pads = {0.0, 4.0, 0.0, 5.0, 0.0, 0.0};  // a tipped bottle's weight on two fingers: still held
  EXPECT_TRUE(grasped->read(arm, hand));
  hand.pads = {0.0, 4.0, 0.0, 0.04, 0.0, 0.0};  // one finger alone holds nothing
  EXPECT_FALSE(grasped->read(arm, hand));
  hand.pads = {1.0, 1.0, 1.0, 1.0, 0.2, 0.0};  // and a light touch does not grasp again
  EXPECT_FALSE(grasped->read(arm, hand));
}

TEST(Sensors, ContactZIsTheExternalForceAlongZOverTheThreshold) {
  auto contact = make("contact_z");
  contact->configure(robot(0.5, 3.0));
  FakeArm arm;
  FakeHand hand;
  arm.force = {10.0, 0.0, 2.0};  // a big force sideways is no contact along z
  EXPECT_FALSE(contact->read(arm, hand));
  arm.force = {0.0, 0.0, -4.0};
  EXPECT_TRUE(contact->read(arm, hand));
  EXPECT_EQ(make("no_such_flag"), nullptr);
}


// A gripper without tactile pads holds something when its drive pushes and its fingers stalled
// short of closing: pushing while open is nothing held, and neither is pushing on its own end.
TEST(Sensors, AGripperWithoutPadsFeelsByItsDriveStallingShortOfItsEnd) {
  auto grasped = make("grasped");
  RobotDecl gripper = robot(5.0, 3.0);
  gripper.properties.emplace_back("preshape", Value{CallBox(Call{"power", {{"q", Value{Vector{{Quantity{0.04, Dimension::length}}}}},
                                                                         {"close", Value{Vector{{Quantity{-1.0, Dimension::none}}}}}}})});
  grasped->configure(gripper);
  FakeArm arm;
  FakeGripper hand;
  EXPECT_FALSE(grasped->read(arm, hand));  // open, no force
  hand.width = 0.02;
  hand.effort = -60.0;  // closing (towards 0) and held up at 2 cm a finger: a 4 cm object
  EXPECT_TRUE(grasped->read(arm, hand));
  hand.effort = -1.0;  // the squeeze eases, still over a tenth of the threshold
  EXPECT_TRUE(grasped->read(arm, hand));
  hand.effort = -0.2;
  EXPECT_FALSE(grasped->read(arm, hand));
  hand.width = 0.0005;
  hand.effort = -60.0;  // closed on nothing: the drive pushes on its own stop
  EXPECT_FALSE(grasped->read(arm, hand));
  hand.width = 0.03;
  hand.effort = 60.0;  // an open preshape held against an object pushing a finger in
  EXPECT_FALSE(grasped->read(arm, hand));
  hand.width = 0.0402;
  hand.effort = -30.0;  // opened onto its stop, which pushes back the way the fingers close
  EXPECT_FALSE(grasped->read(arm, hand));
}

}  // namespace
}  // namespace lam::sensors
