// The ODE simulation (docs/simulation.md): the arm reaches and holds poses under impedance
// control, the hand grips, the sensors feel contact and grasps, objects behave (cutting, liquids,
// containment), vision measures, broken models are refused, and runs are reproducible. The
// library's actions run by the engine in this world are tested in ode_actions_test.cpp.

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <random>

#include <fmt/format.h>

#include "ode_world.hpp"
#include "robot_model.hpp"
#include "standard_sensors.hpp"

namespace lam {
namespace {

using sim_test::GraspResult;
using sim_test::grasp_and_lift;
using sim_test::move_to;
using sim_test::World;
using sim_test::run;
using sim_test::world;

constexpr double kDeg = M_PI / 180.0;

double angle_between(const Eigen::Quaterniond& a, const Eigen::Quaterniond& b) { return a.angularDistance(b); }

TEST(OdeArm, HoldsItsPoseUnderGravityForTenSeconds) {
  auto w = world("");
  const motion::Pose start = w->backend.arm().pose();
  run(w->backend, 10.0);
  const motion::Pose now = w->backend.arm().pose();
  EXPECT_LT((now.position - start.position).norm(), 0.005);
  EXPECT_LT(angle_between(now.orientation, start.orientation), 2 * kDeg);
}

TEST(OdeArm, ReachesTwentyRandomGoalsWithinFiveMillimetresAndTwoDegrees) {
  auto w = world("");
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> x(0.35, 0.65), y(-0.3, 0.3), z(0.10, 0.45), yaw(-0.8, 0.8), tilt(-0.35, 0.35);
  for (int i = 0; i < 20; ++i) {
    const motion::Pose goal{{x(rng), y(rng), z(rng)},
                            Eigen::Quaterniond(Eigen::AngleAxisd(yaw(rng), Eigen::Vector3d::UnitZ()) *
                                               Eigen::AngleAxisd(tilt(rng), Eigen::Vector3d::UnitX()) *
                                               Eigen::AngleAxisd(M_PI, Eigen::Vector3d::UnitY()))};
    move_to(w->backend, goal, 2.0, 1.5);
    const motion::Pose now = w->backend.arm().pose();
    EXPECT_LT((now.position - goal.position).norm(), 0.005) << "goal " << i << ": " << goal.position.transpose();
    EXPECT_LT(angle_between(now.orientation, goal.orientation), 2 * kDeg) << "goal " << i;
  }
}

// A robot the scene places elsewhere (`robot lwr_sdh at (…)`, RobotDecl::placed_at) stands there,
// and its arm takes and reports poses in the world, like the objects. Before, the arm's pose was
// its base frame's: the hand started 30 cm behind its declared start, and a goal in the world
// was reached that far past where it was meant, out of reach.
TEST(OdeArm, ARobotPlacedByTheSceneStartsAndMovesInTheWorld) {
  auto w = std::make_unique<World>();
  dsl::LoadOptions options;
  options.act_path = {std::string(LAM_SOURCE_DIR) + "/actions", std::string(LAM_SOURCE_DIR) + "/robots"};
  w->program = dsl::load_source("import \"std.act\"\nscene s { robot lwr_sdh at (0.3, 0.2, 0) }\n", "placed.act", options);
  ASSERT_TRUE(w->program.ok());
  const dsl::Program& p = w->program.program;
  const RobotDecl placed = p.robots.at("lwr_sdh").placed_at(p.scenes.at("s").robot_at);
  w->backend.load({&p.scenes.at("s"), &p.classes, &placed, 1});
  const motion::Pose start = w->backend.arm().pose();
  EXPECT_LT((start.position - (Eigen::Vector3d(0.3, 0.2, 0) + placed.start())).norm(), 0.005) << start.position.transpose();
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> x(0.35, 0.6), y(-0.3, 0.3), z(0.1, 0.4);
  for (int i = 0; i < 3; ++i) {
    const motion::Pose goal{Eigen::Vector3d(0.3, 0.2, 0) + Eigen::Vector3d(x(rng), y(rng), z(rng)), start.orientation};
    move_to(w->backend, goal, 2.0, 1.5);
    EXPECT_LT((w->backend.arm().pose().position - goal.position).norm(), 0.005) << "goal " << goal.position.transpose();
  }
}

TEST(OdeHand, GraspsAnAppleAndLiftsIt) {
  auto w = world("object a : red_apple at (0.5, 0.0)");
  const GraspResult r = grasp_and_lift(*w, "a", "power", 0.2, 1.0);
  std::string pads;
  for (double f : r.tactile) pads += fmt::format(" {:.2f}", f);
  EXPECT_TRUE(r.grasped) << "pads:" << pads;
  EXPECT_NEAR(r.lifted, 0.2, 0.01) << "pads:" << pads;
}

std::unique_ptr<Sensor> sensor(const World& w, const std::string& name) {
  auto s = sensors::make(name);
  s->configure(w.program.program.robots.at("lwr_sdh"));
  return s;
}

TEST(OdeSensors, ContactZRisesWhenTheHandTouchesTheTable) {
  auto w = world("");
  sim::OdeBackend& b = w->backend;
  const auto contact_z = sensor(*w, "contact_z");
  run(b, 1.0);
  EXPECT_FALSE(contact_z->read(b.arm(), b.hand()));
  motion::Pose down = b.arm().pose();
  down.position = {0.45, 0.0, 0.0};  // the straight fingers reach 3.5 cm past the grasp centre
  move_to(b, down, 3.0, 1.0);
  EXPECT_GT(b.arm().external_force().z(), 3.0);
  EXPECT_TRUE(contact_z->read(b.arm(), b.hand()));
}

// A hand tipped a quarter turn about the line from the base to it (arm_rotate(…, axes = base))
// approaches level, across that line: the posture for taking an object from the side. The arm
// holds it anywhere in the workspace, down to 8 cm over the table. (Tipped along the line
// instead, pointing back at the base or away from it, the LWR's wrist stops it 15 to 40° short.)
TEST(OdeArm, HoldsAHandTippedLevelAcrossTheLineFromItsBase) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> x(0.40, 0.62), y(-0.25, 0.25), z(0.08, 0.25);
  for (int i = 0; i < 8; ++i) {
    auto w = world("");
    const motion::Pose start = w->backend.arm().pose();
    const Eigen::Vector3d at(x(rng), y(rng), z(rng));
    const Eigen::Vector3d radial = Eigen::Vector3d(at.x(), at.y(), 0.0).normalized();
    const double side = i % 2 == 0 ? 1.0 : -1.0;
    const motion::Pose goal{at, Eigen::Quaterniond(Eigen::AngleAxisd(side * M_PI / 2, radial)) * start.orientation};
    move_to(w->backend, goal, 3.0, 1.0);
    const motion::Pose now = w->backend.arm().pose();
    EXPECT_LT((now.position - goal.position).norm(), 0.005) << "goal " << i << ": " << at.transpose();
    EXPECT_LT(angle_between(now.orientation, goal.orientation), 2 * kDeg) << "goal " << i;
  }
}

TEST(OdeArm, APressingHandHeldWhereItIsKeepsPressing) {
  // The hand presses on the table with 8 N while its reference lies 3 cm under the surface (a
  // move that the table stopped): the force loop's integral takes most of the spring's 45 N off
  // again. Then the reference jumps to where the hand is, as when a motion is stopped or the next
  // one starts there: the hand must go on pressing with about 8 N, not be pulled off.
  auto w = world("");
  sim::OdeBackend& b = w->backend;
  run(b, 1.0);
  motion::Pose down = b.arm().pose();
  down.position = {0.45, 0.0, 0.0};  // the straight fingers reach 3.5 cm past the grasp centre
  move_to(b, down, 3.0, 0.5);
  b.arm().command_force({0.0, 0.0, -8.0});
  down.position.z() = b.arm().pose().position.z() - 0.03;
  b.arm().command_pose(down);
  run(b, 3.0);
  ASSERT_NEAR(b.arm().external_force().z(), 8.0, 1.5) << "the loop presses with F_des";
  b.arm().command_pose(b.arm().pose());
  double least = 1e9;
  for (int k = 0; k < 500; ++k) {
    b.step(sim::OdeBackend::kStep);
    least = std::min(least, b.arm().external_force().z());
  }
  EXPECT_GT(least, 5.0) << "the hand let go of the table";
  EXPECT_NEAR(b.arm().external_force().z(), 8.0, 1.5);
}

TEST(OdeSensors, GraspedRisesWhenTheHandClosesOnAnApple) {
  auto w = world("object a : red_apple at (0.5, 0.0)");
  const auto grasped = sensor(*w, "grasped");
  EXPECT_FALSE(grasped->read(w->backend.arm(), w->backend.hand()));
  const GraspResult r = grasp_and_lift(*w, "a", "power", 0.05, 0.5);
  EXPECT_TRUE(r.grasped);
  EXPECT_TRUE(grasped->read(w->backend.arm(), w->backend.hand()));
}

TEST(OdeObjects, ACupSetDownStaysUpright) {
  auto w = world("object c : blue_cup at (0.5, 0.0)");
  sim::OdeBackend& b = w->backend;
  grasp_and_lift(*w, "c", "power", 0.10, 0.5);
  motion::Pose down = b.arm().pose();
  down.position += Eigen::Vector3d(0.0, 0.15, -0.095);
  move_to(b, down, 3.0, 0.5);
  std::vector<double> open = w->program.program.robots.at("lwr_sdh").closing("power", 7);
  for (double& v : open) v *= -0.5;
  b.hand().command_velocities(open, HandDriver::Motion::opening);
  run(b, 1.5);
  motion::Pose up = b.arm().pose();
  up.position.z() += 0.15;
  move_to(b, up, 2.0, 2.0);
  const motion::Pose cup = *b.object_pose("c");
  EXPECT_TRUE(b.attached().empty());
  EXPECT_LT(std::acos((cup.orientation * Eigen::Vector3d::UnitZ()).z()), 5 * kDeg);
  EXPECT_NEAR(cup.position.y(), 0.15, 0.02);
  EXPECT_EQ(b.support_of("c"), "table");
}

TEST(OdeWorld, TheSameSceneAndSeedGiveTheSameMotion) {
  auto run_once = [](unsigned seed) {
    auto w = world("object a : red_apple at (0.5, 0.0)\n  noise = 2 mm", seed);
    grasp_and_lift(*w, "a", "power", 0.1, 0.2);
    Eigen::Vector3d seen = Eigen::Vector3d::Zero();
    for (const PerceivedObject& o : w->backend.perception().perceive())
      if (o.name == "a") seen = o.position;
    return std::make_pair(w->backend.object_pose("a")->position, seen);
  };
  const auto a = run_once(5), b = run_once(5), c = run_once(6);
  EXPECT_EQ(a.first, b.first);    // bit for bit
  EXPECT_EQ(a.second, b.second);  // the noise too
  EXPECT_NE(a.second, c.second);
}

// Cutting (thesis 2.4.2, Table B.9): a knife pressed down on a fruit and drawn back and forth
// sinks in by force × stroke against cut_resistance × thickness; through, the fruit is two bodies
// (the larger keeps the name). At the same force and strokes a cucumber is cut, an eggplant not.
std::vector<std::string> saw(const std::string& fruit) {
  auto w = world("object knife1 : yellow_knife at (0.45, -0.25)\nobject f : " + fruit + " at (0.5, 0.1)");
  sim::OdeBackend& b = w->backend;
  const GraspResult knife = grasp_and_lift(*w, "knife1", "precision", 0.15, 0.2);
  EXPECT_TRUE(knife.grasped);
  // Across the fruit (it lies along x; the knife along the hand's x), pressing 2 cm into its top.
  motion::Pose p = b.arm().pose();
  p.orientation = Eigen::Quaterniond(Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitZ())) * p.orientation;
  const Eigen::Vector3d in_hand = b.object_pose("knife1")->position - b.arm().pose().position;
  double top = 0.0;
  for (const PerceivedObject& o : b.perception().perceive())
    if (o.name == "f") top = o.top;
  p.position = Eigen::Vector3d(0.5, 0.1, top + 0.006 - 0.02) - in_hand;
  motion::Pose above = p;
  above.position.z() += 0.05;
  move_to(b, above, 2.0, 0.5);
  move_to(b, p, 1.5, 0.5);
  for (int k = 0; k < 10000; ++k) {  // 10 s of strokes of ±2 cm along the knife at 1 Hz
    motion::Pose q = p;
    q.position.y() += 0.02 * std::sin(2 * M_PI * k * sim::OdeBackend::kStep);
    b.arm().command_pose(q);
    b.step(sim::OdeBackend::kStep);
  }
  return b.objects();
}

TEST(OdeCutting, AKnifeSawsACucumberInTwoAndLeavesAnEggplantWhole) {
  const std::vector<std::string> cucumber = saw("cucumber");
  EXPECT_NE(std::find(cucumber.begin(), cucumber.end(), "f.1"), cucumber.end());
  EXPECT_NE(std::find(cucumber.begin(), cucumber.end(), "f"), cucumber.end());
  const std::vector<std::string> eggplant = saw("eggplant");
  EXPECT_EQ(std::find(eggplant.begin(), eggplant.end(), "f.1"), eggplant.end());
}

// Pouring (issue 5): the dressing is sixteen drops in the bottle; carried upright they stay in
// it, tipped past the level of their content over a bowl they flow out and land in the bowl, and
// the liquid's relations follow where most of its drops are.
TEST(OdeLiquid, DropsStayInACarriedBottleAndPourIntoABowlWhenItIsTipped) {
  auto w = world("object bottle : glass_bottle at (0.45, -0.2)\nobject dressing : salad_dressing at (0.45, -0.2)\n"
                 "object bowl : salad_bowl at (0.55, 0.2)");
  sim::OdeBackend& b = w->backend;
  const std::vector<std::string> seen = b.objects();
  EXPECT_EQ(std::count(seen.begin(), seen.end(), "dressing"), 1);  // one liquid, its drops unseen
  EXPECT_EQ(seen.size(), 4u);                                      // and the table
  EXPECT_EQ(b.support_of("dressing"), "bottle");
  const GraspResult bottle = grasp_and_lift(*w, "bottle", "power", 0.25, 0.5);
  ASSERT_TRUE(bottle.held_at_end);
  EXPECT_EQ(b.support_of("dressing"), "bottle");  // carried along
  EXPECT_EQ(b.perception().surface_distance("dressing", "bottle"), 0.0);
  // Over the bowl, 30 cm up, then tipped 110° about y.
  motion::Pose over = b.arm().pose();
  over.position = Eigen::Vector3d(0.50, 0.2, 0.40);
  move_to(b, over, 3.0, 0.5);
  motion::Pose tipped = over;
  tipped.orientation = Eigen::Quaterniond(Eigen::AngleAxisd(110 * kDeg, Eigen::Vector3d::UnitY())) * over.orientation;
  move_to(b, tipped, 5.0, 2.0);
  EXPECT_EQ(b.support_of("dressing"), "bowl");
  EXPECT_EQ(b.perception().surface_distance("dressing", "bowl"), 0.0);
  EXPECT_GT(b.perception().surface_distance("dressing", "bottle"), 0.02);
}

// Vision's distance between two shapes is their real gap, not their bounding boxes': two knives
// lying parallel at 45°, 6 cm apart centre to centre, have boxes that overlap and a 3.6 cm gap.
TEST(OdeVision, TheGapBetweenTurnedBoxesIsTheirOwnNotTheirBoundingBoxes) {
  const double d = 0.06 / std::sqrt(2.0);
  auto w = world(fmt::format("object a : yellow_knife at (0.5, 0.0) yaw 45 deg\nobject b : yellow_knife at ({}, {}) yaw 45 deg", 0.5 - d, d));
  run(w->backend, 0.2);
  EXPECT_NEAR(w->backend.perception().surface_distance("a", "b"), 0.06 - 0.024, 0.002);
}

// A capsule's gap is its own too: a cucumber turned 60° whose bounding box comes within 2 mm of
// a board's is 4.75 cm from it; two cucumbers lying parallel at 45°, 6 cm apart, are 2 cm apart.
TEST(OdeVision, TheGapOfATurnedCucumberIsItsOwnNotItsBoundingBoxs) {
  auto w = world("object c : cucumber at (0.45, 0.10) yaw 60 deg\nobject board : gray_board at (0.62, -0.10)");
  run(w->backend, 0.2);
  EXPECT_NEAR(w->backend.perception().surface_distance("c", "board"), 0.0475, 0.002);
  const double d = 0.06 / std::sqrt(2.0);
  auto two = world(fmt::format("object a : cucumber at (0.5, 0.0) yaw 45 deg\nobject b : cucumber at ({}, {}) yaw 45 deg", 0.5 - d, d));
  run(two->backend, 0.2);
  EXPECT_NEAR(two->backend.perception().surface_distance("a", "b"), 0.02, 0.002);
  EXPECT_EQ(two->backend.perception().surface_distance("a", "table"), 0.0);
}

// A flat board cannot be pinched from above; a paddle board is taken by its handle and lifted.
TEST(OdeHand, LiftsACuttingBoardByItsHandle) {
  auto w = world("object board : cutting_board at (0.62, 0.0)");
  sim::OdeBackend& b = w->backend;
  Eigen::Vector3d handle = Eigen::Vector3d::Zero();
  bool seen = false;
  for (const PerceivedObject& o : b.perception().perceive()) {
    if (o.name == "board" && o.handle) {
      handle = *o.handle;
      seen = true;
    }
  }
  ASSERT_TRUE(seen);
  EXPECT_NEAR(handle.x(), 0.62 - 0.21, 0.002);
  const RobotDecl& robot = w->program.program.robots.at("lwr_sdh");
  b.hand().command_positions(robot.preshape("precision"), 1.0);
  run(b, 1.5);
  motion::Pose at = b.arm().pose();
  at.position = handle + Eigen::Vector3d(0, 0, 0.10);
  move_to(b, at, 2.0, 0.5);
  at.position.z() = 0.035;  // the precision pinch's grasp height over the table
  move_to(b, at, 2.0, 0.5);
  std::vector<double> close = robot.closing("precision", 7);
  for (double& v : close) v *= 0.5;
  b.hand().command_velocities(close, HandDriver::Motion::closing);
  for (int k = 0; k < 5000 && b.attached().empty(); ++k) b.step(sim::OdeBackend::kStep);
  b.hand().stop_fingers();
  ASSERT_EQ(b.attached(), "board");
  at.position.z() += 0.2;
  move_to(b, at, 2.0, 2.0);
  EXPECT_GT(b.object_pose("board")->position.z(), 0.15);
  EXPECT_EQ(b.attached(), "board");
}

// Every graspable kind of object of the library is lifted 20 cm with its class's grasp and held
// for 10 s without slipping. Elongated ones lie along the hand's x axis, as arm_move turns it.
// Knives and spoons lying flat too: the precision pinch's fingertips move level above the table.
struct Graspable {
  const char* cls;
  const char* grasp;
};
class OdeGrasp : public ::testing::TestWithParam<Graspable> {};

TEST_P(OdeGrasp, LiftsTwentyCentimetresAndHoldsTenSeconds) {
  const Graspable g = GetParam();
  auto w = world(fmt::format("object o : {} at (0.5, 0.0)", g.cls));
  const GraspResult r = grasp_and_lift(*w, "o", g.grasp, 0.2, 10.0);
  std::string pads;
  for (double f : r.tactile) pads += fmt::format(" {:.2f}", f);
  EXPECT_TRUE(r.grasped) << "pads:" << pads;
  EXPECT_GT(r.lifted, 0.18) << "pads:" << pads;
  EXPECT_LT(r.slipped, 0.01);
  EXPECT_TRUE(r.held_at_end);
}

INSTANTIATE_TEST_SUITE_P(Library, OdeGrasp,
                         ::testing::Values(Graspable{"red_apple", "power"}, Graspable{"green_apple", "power"},
                                           Graspable{"orange", "power"}, Graspable{"cucumber", "precision"},
                                           Graspable{"zucchini", "precision"}, Graspable{"banana", "precision"},
                                           Graspable{"carrot", "precision"}, Graspable{"eggplant", "precision"},
                                           Graspable{"yellow_cup", "power"}, Graspable{"blue_cup", "power"},
                                           Graspable{"small_cube", "power"}, Graspable{"glass_bottle", "power"},
                                           Graspable{"yellow_knife", "precision"}, Graspable{"red_knife", "precision"},
                                           Graspable{"orange_spoon", "precision"}, Graspable{"black_spoon", "precision"}),
                         [](const auto& info) { return std::string(info.param.cls); });


// Broken robot models are refused with the path and the element at fault, never a crash.
std::string model_error(const std::string& urdf) {
  const std::string path = ::testing::TempDir() + "/broken.urdf";
  std::ofstream(path) << urdf;
  try {
    sim::RobotModel::load(path);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "no error";
}

TEST(RobotModel, BrokenModelsAreRefusedWithThePathAndTheElement) {
  EXPECT_THAT(model_error("<robot name=\"r\"><link name=\"a\"/>"), ::testing::HasSubstr("broken.urdf: not a valid URDF model"));
  EXPECT_THAT(model_error("<robot name=\"r\"><link name=\"a\"/><link name=\"b\"/>"
                          "<joint name=\"j\" type=\"floating\"><parent link=\"a\"/><child link=\"b\"/></joint></robot>"),
              ::testing::HasSubstr("joint 'j': only revolute, prismatic and fixed joints are simulated"));
  EXPECT_THAT(model_error("<robot name=\"r\"><link name=\"a\"/><link name=\"b\"/>"
                          "<joint name=\"j\" type=\"prismatic\"><parent link=\"a\"/><child link=\"b\"/></joint></robot>"),
              ::testing::HasSubstr("not a valid URDF model"));  // urdfdom itself wants a prismatic joint's <limit>
  EXPECT_THAT(model_error("<robot name=\"r\"><link name=\"a\"/><link name=\"b\"/>"
                          "<joint name=\"j\" type=\"prismatic\"><parent link=\"a\"/><child link=\"b\"/>"
                          "<limit lower=\"0.04\" upper=\"0\" effort=\"1\" velocity=\"1\"/></joint></robot>"),
              ::testing::HasSubstr("joint 'j': <limit> lower 0.04 is above upper 0"));
  EXPECT_THAT(model_error("<robot name=\"r\"><link name=\"a\"><collision><geometry><mesh filename=\"x.stl\"/></geometry>"
                          "</collision></link></robot>"),
              ::testing::HasSubstr("link 'a': a <collision> must be a box, cylinder or sphere"));
  EXPECT_THAT(model_error("<robot name=\"r\"><link name=\"a\"><inertial><mass value=\"0\"/>"
                          "<inertia ixx=\"1\" ixy=\"0\" ixz=\"0\" iyy=\"1\" iyz=\"0\" izz=\"1\"/></inertial></link></robot>"),
              ::testing::HasSubstr("link 'a': <mass> must be positive"));
  try {
    sim::RobotModel::load("/nonexistent/arm.urdf");
    ADD_FAILURE() << "no error";
  } catch (const std::invalid_argument& e) {
    EXPECT_THAT(e.what(), ::testing::HasSubstr("/nonexistent/arm.urdf: cannot read the robot model"));
  }
}

TEST(RobotModel, AMovingLinkWithoutMassIsRefusedWhenTheWorldIsBuilt) {
  // The SDH-2's pads have no mass of their own but ride on their finger; a finger without one
  // cannot be simulated.
  const std::string dir = ::testing::TempDir() + "/massless";
  std::filesystem::create_directories(dir);
  std::ofstream(dir + "/arm.urdf") << "<robot name=\"r\"><link name=\"base\"/><link name=\"l1\"/>"
                                      "<joint name=\"j1\" type=\"revolute\"><parent link=\"base\"/><child link=\"l1\"/>"
                                      "<axis xyz=\"0 0 1\"/><limit lower=\"-1\" upper=\"1\" effort=\"1\" velocity=\"1\"/></joint></robot>";
  dsl::LoadOptions options;
  options.act_path = {std::string(LAM_SOURCE_DIR) + "/actions", std::string(LAM_SOURCE_DIR) + "/robots"};
  const auto program = dsl::load_source("import \"std.act\"\nrobot tiny { arm = one_link(urdf = \"" + dir +
                                            "/arm.urdf\") }\nscene s { robot tiny }\n",
                                        "tiny.act", options);
  ASSERT_TRUE(program.ok());
  sim::OdeBackend b;
  const dsl::Program& p = program.program;
  try {
    b.load({&p.scenes.at("s"), &p.classes, &p.robots.at("tiny"), 1});
    ADD_FAILURE() << "no error";
  } catch (const std::invalid_argument& e) {
    EXPECT_THAT(e.what(), ::testing::HasSubstr("link 'l1' moves but has no <inertial>"));
  }
}


// Containment (thesis Table B.6 nos. 2–4): what is in a vessel is seen touching the vessel only,
// not the table under the vessel's bottom, so an action can take it out.
TEST(OdeContainment, AnAppleInABucketIsNotSeenTouchingTheTable) {
  auto w = world("object bucket : orange_bucket at (0.5, 0.0)\nobject apple : green_apple at (0.5, 0.0)");
  run(w->backend, 0.5);
  Perception& vision = w->backend.perception();
  vision.perceive();
  EXPECT_EQ(vision.surface_distance("apple", "bucket"), 0.0);
  EXPECT_GT(vision.surface_distance("apple", "table"), 0.01) << "seen through the bucket's bottom";
  EXPECT_EQ(vision.surface_distance("bucket", "table"), 0.0);
  EXPECT_EQ(vision.support_of("apple"), "bucket");
}

// The hand knows its own footprint: the SDH-2's open power preshape reaches out about 12.7 cm
// from the grasp axis (the fingers' outer corners), straight fingers about their roots' 3.8 cm
// plus their box's half diagonal; spread fingers reach 2 cm less far down than straight ones. An
// object taken from above goes 7.2 cm in between the open fingers before it meets the palm.
TEST(OdeHand, KnowsHowFarItsFingersReach) {
  auto w = world("");
  sim::OdeBackend& b = w->backend;
  const RobotDecl& robot = w->program.program.robots.at("lwr_sdh");
  b.hand().command_positions(robot.preshape("power"), 1.0);
  run(b, 1.5);
  const auto power = b.hand().finger_reach();
  ASSERT_TRUE(power);
  EXPECT_NEAR(power->out, 0.127, 0.01);
  EXPECT_NEAR(power->palm, 0.072, 0.003) << "the palm's face 7.2 cm back from the grasp centre";
  EXPECT_LT(power->palm_out, power->out) << "the open fingers reach out farther than the palm";
  b.hand().command_positions(std::vector<double>(7, 0.0), 1.0);
  run(b, 1.5);
  const auto straight = b.hand().finger_reach();
  ASSERT_TRUE(straight);
  EXPECT_NEAR(straight->out, 0.038 + 0.014, 0.006) << "a finger's root and its box's half diagonal";
  EXPECT_GT(straight->down(), power->down() + 0.015) << "straight fingers reach farther down than the spread ones";
}

}  // namespace
}  // namespace lam

