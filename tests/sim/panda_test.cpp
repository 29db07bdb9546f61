// The second standard robot, the Franka Emika Panda with the Franka Hand: its models say what the
// published data say, it holds itself up and grips in the simulation through the same drivers and
// sensors as any hand, and nothing outside robots/ knows it (docs/robots.md).

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <regex>

#include "lam/dsl/load.hpp"
#include "arm_controller.hpp"
#include "ode_backend.hpp"
#include "robot_model.hpp"
#include "standard_sensors.hpp"

namespace lam {
namespace {

std::string source(const std::string& path) { return std::string(LAM_SOURCE_DIR) + "/" + path; }

TEST(PandaModel, JointsHaveThePublishedLimitsAndTheFlangeIsWhereTheDhParametersPutIt) {
  const sim::RobotModel m = sim::RobotModel::load(source("robots/franka_panda/panda.urdf"));
  ASSERT_EQ(m.actuated().size(), 7u);
  const double lower[7] = {-2.8973, -1.7628, -2.8973, -3.0718, -2.8973, -0.0175, -2.8973};
  const double upper[7] = {2.8973, 1.7628, 2.8973, -0.0698, 2.8973, 3.7525, 2.8973};
  const double speed[7] = {2.175, 2.175, 2.175, 2.175, 2.61, 2.61, 2.61};
  const double torque[7] = {87, 87, 87, 87, 12, 12, 12};
  double mass = 0.0;
  for (std::size_t k = 0; k < 7; ++k) {
    const sim::ModelJoint& j = m.links[m.actuated()[k]].joint;
    EXPECT_EQ(j.type, sim::ModelJoint::Type::revolute) << j.name;
    EXPECT_DOUBLE_EQ(j.lower, lower[k]) << j.name;
    EXPECT_DOUBLE_EQ(j.upper, upper[k]) << j.name;
    EXPECT_DOUBLE_EQ(j.velocity, speed[k]) << j.name;
    EXPECT_DOUBLE_EQ(j.effort, torque[k]) << j.name;
  }
  for (const sim::ModelLink& l : m.links) mass += l.mass;
  EXPECT_NEAR(mass, 16.06, 0.01);  // links 1–7 as identified by Gaz et al. (2019)
  // At q = 0 the flange stands at (a4 + a5 + a7, 0, d1 + d3 + d5 − d_F) = (0.088, 0, 0.926).
  const auto pose = m.forward(Eigen::Isometry3d::Identity(), std::vector<double>(7, 0.0));
  const Eigen::Vector3d flange = pose[m.find("panda_link8")].translation();
  EXPECT_NEAR(flange.x(), 0.088, 1e-9);
  EXPECT_NEAR(flange.y(), 0.0, 1e-9);
  EXPECT_NEAR(flange.z(), 0.926, 1e-9);
  // Joint 4 bent to -90° folds the forearm forward; the product of the modified DH transforms
  // (Craig: Rx(α_{i-1}) Tx(a_{i-1}) Rz(θ_i) Tz(d_i)) puts the flange at (0.3595, 0, 0.6435).
  std::vector<double> q(7, 0.0);
  q[3] = -M_PI / 2;
  const Eigen::Vector3d bent = m.forward(Eigen::Isometry3d::Identity(), q)[m.find("panda_link8")].translation();
  EXPECT_NEAR(bent.x(), 0.3595, 1e-6);
  EXPECT_NEAR(bent.y(), 0.0, 1e-6);
  EXPECT_NEAR(bent.z(), 0.6435, 1e-6);
}

// Joint 6 turns to 3.75 rad, past π: a pose that needs it past π is solved there, not refused as
// out of range once the angle is wrapped into ±π.
TEST(PandaModel, APoseThatNeedsJoint6PastPiIsSolvedThere) {
  const sim::RobotModel m = sim::RobotModel::load(source("robots/franka_panda/panda.urdf"));
  sim::ArmLimits limits;
  for (int l : m.actuated()) {
    const sim::ModelJoint& j = m.links[l].joint;
    limits.effort.push_back(j.effort);
    limits.velocity.push_back(j.velocity);
    limits.lower.push_back(j.lower);
    limits.upper.push_back(j.upper);
  }
  const sim::ArmController arm(m.chain("panda_link0", "panda_link8", Eigen::Vector3d(0, 0, 0.1034)), {}, limits);
  const std::vector<double> q = {0.1, 0.4, -0.1, -2.9, 0.2, 3.5, 0.8};
  std::vector<double> seed = q;
  seed[5] -= 0.1;
  seed[1] += 0.05;
  const std::vector<double> solved = arm.inverse(arm.tcp(q), seed);
  ASSERT_EQ(solved.size(), 7u);
  EXPECT_NEAR(solved[5], 3.5, 1e-3);
}

TEST(FrankaHand, TwoFingersSlideFromTheMiddleOnOneDrive) {
  const sim::RobotModel m = sim::RobotModel::load(source("robots/franka_hand/hand.urdf"));
  ASSERT_EQ(m.actuated().size(), 1u);  // the right finger mimics the left
  const sim::ModelJoint& drive = m.links[m.actuated()[0]].joint;
  EXPECT_EQ(drive.type, sim::ModelJoint::Type::prismatic);
  EXPECT_DOUBLE_EQ(drive.lower, 0.0);
  EXPECT_DOUBLE_EQ(drive.upper, 0.04);
  EXPECT_DOUBLE_EQ(drive.effort, 70.0);
  const auto pose = m.forward(Eigen::Isometry3d::Identity(), {0.03});
  EXPECT_NEAR(pose[m.find("panda_leftfinger")].translation().y(), 0.03, 1e-12);
  EXPECT_NEAR(pose[m.find("panda_rightfinger")].translation().y(), -0.03, 1e-12);
  EXPECT_NEAR(pose[m.find("panda_leftfinger")].translation().z(), 0.0584, 1e-12);
}

struct PandaWorld {
  dsl::LoadResult program;
  sim::OdeBackend backend;
  const RobotDecl* robot = nullptr;
};

std::unique_ptr<PandaWorld> panda_world(const std::string& items) {
  auto w = std::make_unique<PandaWorld>();
  dsl::LoadOptions options;
  options.act_path = {source("actions"), source("robots")};
  w->program = dsl::load_source("import \"std.act\"\nscene s {\n  robot panda\n" + items + "\n}\n", "panda.act", options);
  if (!w->program.ok()) throw std::runtime_error("the scene does not load");
  const dsl::Program& p = w->program.program;
  w->robot = &p.robots.at("panda");
  w->backend.load({&p.scenes.at("s"), &p.classes, w->robot, 1});
  return w;
}

void move_to(sim::OdeBackend& b, const Eigen::Vector3d& to, double seconds) {
  const motion::Pose from = b.arm().pose();
  const int n = static_cast<int>(seconds / sim::OdeBackend::kStep);
  for (int k = 1; k <= n; ++k) {
    motion::Pose p = from;
    p.position = from.position + (to - from.position) * std::min(1.0, 1.5 * k / n);
    b.arm().command_pose(p);
    b.step(sim::OdeBackend::kStep);
  }
}

TEST(OdePanda, StartsWhereItsDeclarationSaysAndHoldsStill) {
  auto w = panda_world("");
  const motion::Pose start = w->backend.arm().pose();
  EXPECT_LT((start.position - w->robot->start()).norm(), 0.005);
  for (int k = 0; k < 3000; ++k) w->backend.step(sim::OdeBackend::kStep);
  EXPECT_LT((w->backend.arm().pose().position - start.position).norm(), 0.005);
  // The hand reports its one drive and no tactile pads.
  ASSERT_EQ(w->backend.hand().joints().size(), 1u);
  EXPECT_EQ(w->backend.hand().joints()[0].kind, HandJoint::Kind::prismatic);
  EXPECT_TRUE(w->backend.hand().tactile().empty());
  // The palm's face is 5.84 cm out from the flange, the grasp centre between the pads 10.34 cm:
  // an object goes 4.5 cm in between the fingers before it meets the palm.
  const auto reach = w->backend.hand().finger_reach();
  ASSERT_TRUE(reach);
  EXPECT_NEAR(reach->palm, 0.1034 - 0.0584, 1e-3);
  // Its palm, 20 cm long across the fingers, reaches 10.4 cm out from the axis at its corners.
  EXPECT_NEAR(reach->palm_out, std::hypot(0.10, 0.03), 1e-3);
}

// The gripper closes on a 5 cm cube, stalls at 2.5 cm a finger, the drive pushes the way it
// closes and 'grasped' (by the drive, not pads) turns on; held, it squeezes with its 70 N; the
// cube comes up with the hand.
TEST(OdePanda, TheGripperStallsOnACubeFeelsItByItsDriveAndLiftsIt) {
  auto w = panda_world("object c : small_cube at (0.5, 0.1)");
  sim::OdeBackend& b = w->backend;
  auto grasped = sensors::make("grasped");
  grasped->configure(*w->robot);
  b.hand().command_positions(w->robot->preshape("power"), 1.0);
  move_to(b, {0.5, 0.1, 0.12}, 2.0);
  move_to(b, {0.5, 0.1, 0.026}, 2.0);
  EXPECT_FALSE(grasped->read(b.arm(), b.hand()));
  std::vector<double> close = w->robot->closing("power", 1);
  close[0] *= 0.5;
  b.hand().command_velocities(close, HandDriver::Motion::closing);
  for (int k = 0; k < 3000 && !grasped->read(b.arm(), b.hand()); ++k) b.step(sim::OdeBackend::kStep);
  ASSERT_TRUE(grasped->read(b.arm(), b.hand()));
  EXPECT_NEAR(b.hand().positions()[0], 0.025, 0.003);
  EXPECT_LT(b.hand().efforts()[0], 0.0);
  b.hand().stop_fingers();
  for (int k = 0; k < 300; ++k) b.step(sim::OdeBackend::kStep);
  // Holding, the drive pushes with the declared grasp force (a force-controlled grasp), and the
  // fingers stay where they met the cube (the rubber gives half a millimetre).
  EXPECT_NEAR(b.hand().efforts()[0], -w->robot->grasp_force(), 0.5);
  EXPECT_NEAR(b.hand().positions()[0], 0.025, 0.002);
  move_to(b, {0.5, 0.1, 0.15}, 2.0);
  EXPECT_EQ(b.attached(), "c");
  EXPECT_GT(b.object_pose("c")->position.z(), 0.12);
  EXPECT_TRUE(grasped->read(b.arm(), b.hand()));
}

/// Moves the set point to `to` along a minimum-jerk path, orientation too, then waits `settle`.
void move_to(sim::OdeBackend& b, const motion::Pose& to, double seconds, double settle) {
  const motion::Pose from = b.arm().pose();
  const int n = static_cast<int>(seconds / sim::OdeBackend::kStep);
  for (int k = 1; k <= n; ++k) {
    const double s = static_cast<double>(k) / n, u = s * s * s * (10 - 15 * s + 6 * s * s);
    b.arm().command_pose({from.position + u * (to.position - from.position), from.orientation.slerp(u, to.orientation)});
    b.step(sim::OdeBackend::kStep);
  }
  for (int k = 0; k < static_cast<int>(settle / sim::OdeBackend::kStep); ++k) b.step(sim::OdeBackend::kStep);
}

// A grasp from the side (docs/dsl.md, arm_rotate's axes): the hand rolled a quarter turn and
// tipped level across the line from the base, brought to a 9 cm cup from 14 cm back along its
// approach, takes it, lifts it, rolls it over and sets it down upside down. (The SDH-2's fingers
// meet the table with the grasp centre 6 to 7 cm up, over the middle of so low a cup: docs/results.md.)
TEST(OdePanda, TakesACupFromTheSideAndSetsItDownUpsideDown) {
  auto w = panda_world("object cup1 : yellow_cup at (0.52, 0.15)");
  sim::OdeBackend& b = w->backend;
  b.hand().command_positions(w->robot->preshape("power"), 1.0);
  for (int k = 0; k < 1500; ++k) b.step(sim::OdeBackend::kStep);
  const Eigen::Vector3d cup = b.object_pose("cup1")->position;
  const Eigen::Vector3d radial = Eigen::Vector3d(cup.x(), cup.y(), 0.0).normalized();
  const motion::Pose start = b.arm().pose();
  const Eigen::Quaterniond rolled = Eigen::AngleAxisd(M_PI / 2, start.orientation * Eigen::Vector3d::UnitZ()) * start.orientation;
  const Eigen::Quaterniond side(Eigen::AngleAxisd(-M_PI / 2, radial) * rolled);
  const Eigen::Vector3d approach = side * Eigen::Vector3d::UnitZ();
  ASSERT_NEAR(approach.z(), 0.0, 1e-3);  // level, as the measured start pose is upright
  move_to(b, {cup - 0.14 * approach + Eigen::Vector3d(0, 0, 0.10), side}, 3.0, 0.5);
  move_to(b, {cup - 0.14 * approach, side}, 1.5, 0.3);
  move_to(b, {cup, side}, 2.0, 0.5);
  b.hand().command_velocities(w->robot->closing("power", 1), HandDriver::Motion::closing);
  for (int k = 0; k < 5000 && b.attached().empty(); ++k) b.step(sim::OdeBackend::kStep);
  b.hand().stop_fingers();
  ASSERT_EQ(b.attached(), "cup1");
  move_to(b, {cup + Eigen::Vector3d(0, 0, 0.20), side}, 2.0, 0.3);
  EXPECT_GT(b.object_pose("cup1")->position.z(), cup.z() + 0.15);
  const Eigen::Quaterniond over(Eigen::AngleAxisd(-M_PI, approach) * side);
  move_to(b, {cup + Eigen::Vector3d(0, 0, 0.20), over}, 3.0, 0.5);
  move_to(b, {cup + Eigen::Vector3d(0, 0, 0.005), over}, 3.0, 0.5);
  std::vector<double> open = w->robot->closing("power", 1);
  open[0] = -open[0];
  b.hand().command_velocities(open, HandDriver::Motion::opening);
  for (int k = 0; k < 2000; ++k) b.step(sim::OdeBackend::kStep);
  move_to(b, {cup - 0.14 * approach, over}, 2.0, 1.0);
  const motion::Pose end = *b.object_pose("cup1");
  EXPECT_LT((end.orientation * Eigen::Vector3d::UnitZ()).z(), -0.95) << "upside down";
  EXPECT_NEAR(end.position.z(), cup.z(), 0.005) << "standing on its rim on the table";
  EXPECT_LT((end.position - cup).head<2>().norm(), 0.05) << "where it was";
}

// The robot is a drop-in: core, the language, the plugins and the tools name no robot, hand,
// or robot part; everything a robot is lives in robots/ (its URDF and its declaration).
TEST(Embodiment, CoreTheLanguageThePluginsAndTheToolsNameNoRobot) {
  const std::regex robot_words("sdh|schunk|lwr|kuka|panda|franka", std::regex::icase);
  int files = 0;
  for (const char* dir : {"core", "dsl", "plugins", "tools"}) {
    for (const auto& entry : std::filesystem::recursive_directory_iterator(source(dir))) {
      const std::string ext = entry.path().extension().string();
      if (!entry.is_regular_file() || (ext != ".cpp" && ext != ".hpp" && ext != ".txt")) continue;
      ++files;
      std::ifstream in(entry.path());
      std::string line;
      for (int n = 1; std::getline(in, line); ++n)
        EXPECT_FALSE(std::regex_search(line, robot_words)) << entry.path().string() << ":" << n << ": " << line;
    }
  }
  EXPECT_GT(files, 50);
}

}  // namespace
}  // namespace lam
