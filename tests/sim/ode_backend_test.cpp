// The ODE simulation (issue: the simulation of the LWR IV with the SDH-2): the arm reaches and
// holds poses under impedance control, the sensors feel contact and grasps, objects behave, and
// runs are reproducible.

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>

#include <random>

#include <fmt/format.h>

#include "lam/dsl/load.hpp"
#include "lam/core/task_runner.hpp"
#include "ode_backend.hpp"
#include "standard_primitives.hpp"
#include "standard_sensors.hpp"

namespace lam {
namespace {

constexpr double kDeg = M_PI / 180.0;

struct World {
  dsl::LoadResult program;
  sim::OdeBackend backend;
};

/// A world made of std.act and a scene with these items.
std::unique_ptr<World> world(const std::string& scene_items, unsigned seed = 1) {
  auto w = std::make_unique<World>();
  dsl::LoadOptions options;
  options.act_path = {std::string(LAM_SOURCE_DIR) + "/actions", std::string(LAM_SOURCE_DIR) + "/robots"};
  w->program = dsl::load_source("import \"std.act\"\nscene s {\n  robot lwr_sdh\n" + scene_items + "\n}\n", "world.act", options);
  std::string text;
  for (const auto& d : w->program.diagnostics) text += dsl::format(d);
  if (!w->program.ok()) throw std::runtime_error(text);
  const dsl::Program& p = w->program.program;
  w->backend.load({&p.scenes.at("s"), &p.classes, &p.robots.at("lwr_sdh"), seed});
  return w;
}

void run(sim::OdeBackend& b, double seconds) {
  const int n = static_cast<int>(std::lround(seconds / sim::OdeBackend::kStep));
  for (int k = 0; k < n; ++k) b.step(sim::OdeBackend::kStep);
}

double angle_between(const Eigen::Quaterniond& a, const Eigen::Quaterniond& b) { return a.angularDistance(b); }

TEST(OdeArm, HoldsItsPoseUnderGravityForTenSeconds) {
  auto w = world("");
  const motion::Pose start = w->backend.arm().pose();
  run(w->backend, 10.0);
  const motion::Pose now = w->backend.arm().pose();
  EXPECT_LT((now.position - start.position).norm(), 0.005);
  EXPECT_LT(angle_between(now.orientation, start.orientation), 2 * kDeg);
}

/// Moves the set point from the current pose to `goal` along a minimum-jerk path, then waits.
void move_to(sim::OdeBackend& b, const motion::Pose& goal, double duration, double settle) {
  const motion::Pose from = b.arm().pose();
  const int n = static_cast<int>(duration / sim::OdeBackend::kStep);
  for (int k = 1; k <= n; ++k) {
    const double s = static_cast<double>(k) / n;
    const double u = s * s * s * (10 - 15 * s + 6 * s * s);
    b.arm().command_pose({from.position + u * (goal.position - from.position), from.orientation.slerp(u, goal.orientation)});
    b.step(sim::OdeBackend::kStep);
  }
  run(b, settle);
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

/// Preshapes the hand, brings the grasp centre onto the object from above, closes the hand by
/// velocity until it holds (or 5 s pass), and lifts by `lift`.
struct GraspResult {
  bool grasped = false;
  double lifted = 0.0;  ///< how far the object rose
  double slipped = 0.0; ///< how far it moved in the hand while held
  bool held_at_end = false;
  std::vector<double> tactile;
};
GraspResult grasp_and_lift(World& w, const std::string& object, const std::string& preshape, double lift, double hold) {
  sim::OdeBackend& b = w.backend;
  const std::vector<double> q = w.program.program.robots.at("lwr_sdh").preshape(preshape);
  b.hand().command_positions(q, 1.0);
  run(b, 1.5);
  const motion::Pose start = *b.object_pose(object);
  // Where the hand takes it: its middle, or the middle of its handle (a spoon's, a board's).
  Eigen::Vector3d take = start.position;
  for (const PerceivedObject& o : b.perception().perceive())
    if (o.name == object && o.handle) take = *o.handle;
  motion::Pose above = b.arm().pose();
  above.position = take + Eigen::Vector3d(0, 0, 0.10);
  move_to(b, above, 2.0, 0.5);
  motion::Pose at = above;
  at.position = take;
  // As arm_move does: a preshape with a height keeps the grasp centre that far above the bottom.
  if (const auto height = w.program.program.robots.at("lwr_sdh").preshape_height(preshape)) {
    double bottom = start.position.z();
    for (const PerceivedObject& o : b.perception().perceive())
      if (o.name == object) bottom = o.position.z() - (o.top - o.position.z());
    at.position.z() = std::max(at.position.z(), bottom + *height);
  }
  move_to(b, at, 2.0, 0.5);
  std::vector<double> close = w.program.program.robots.at("lwr_sdh").closing(preshape, 7);
  for (double& v : close) v *= 0.5;
  b.hand().command_velocities(close, HandDriver::Motion::closing);
  for (int k = 0; k < 5000 && b.attached().empty(); ++k) b.step(sim::OdeBackend::kStep);
  b.hand().stop_fingers();
  GraspResult r;
  r.grasped = b.attached() == object;
  r.tactile = b.hand().tactile();
  motion::Pose up = at;
  up.position.z() += lift;
  move_to(b, up, 2.0, 0.5);
  r.lifted = b.object_pose(object)->position.z() - start.position.z();
  const Eigen::Vector3d in_hand = b.object_pose(object)->position - b.arm().pose().position;
  run(b, hold);
  r.slipped = (b.object_pose(object)->position - b.arm().pose().position - in_hand).norm();
  r.held_at_end = b.attached() == object;
  return r;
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

// Stirring (thesis Table B.10): the library's stir, run by the engine in the simulation. A
// spoon's head goes through a cup's opening that is wider than it and stirs; one wider than the
// opening is held back on the rim, and the action fails for that reason.
struct StirRun {
  TaskResult result;
  double deepest = -1.0;  ///< how far under the cup's rim the spoon's lowest point got (m)
};
/// A world of std.act and a scene with these items, and its task `t` of these lines.
/// `declarations` (classes, say) go before the scene.
std::unique_ptr<World> world_with_task(const std::string& scene_items, const std::string& task_lines,
                                       const std::string& declarations = "") {
  auto w = std::make_unique<World>();
  dsl::LoadOptions options;
  options.act_path = {std::string(LAM_SOURCE_DIR) + "/actions", std::string(LAM_SOURCE_DIR) + "/robots"};
  w->program = dsl::load_source("import \"std.act\"\n" + declarations + "\nscene s {\n  robot lwr_sdh\n" + scene_items +
                                    "\n}\ntask t in s {\n" + task_lines + "\n}\n",
                                "task.act", options);
  std::string text;
  for (const auto& d : w->program.diagnostics) text += dsl::format(d);
  if (!w->program.ok()) throw std::runtime_error(text);
  const dsl::Program& p = w->program.program;
  w->backend.load({&p.scenes.at("s"), &p.classes, &p.robots.at("lwr_sdh"), 1});
  return w;
}

/// Runs the world's task with the library's primitives and the standard sensors.
TaskResult run_task(World& w, const RunSettings& settings = {}) {
  const dsl::Program& p = w.program.program;
  const RobotDecl& robot = p.robots.at("lwr_sdh");
  SensorSet sensors{sensors::make("grasped"), sensors::make("contact_z")};
  sensors.grasped->configure(robot);
  sensors.contact_z->configure(robot);
  return run_task({&p.tasks.front(), &p.ontology, &p.classes, &p.scenes.at("s"), &robot}, w.backend,
                  [](const std::string& name) { return std::shared_ptr<Primitive>(primitives::make(name)); }, sensors,
                  settings);
}

/// Runs the world's task as the thesis measured its actions: no recoveries.
TaskResult run_task_once(World& w) {
  RunSettings settings;
  settings.engine.max_retries = 0;
  return run_task(w, settings);
}

StirRun stir(const std::string& spoon, const std::string& cup) {
  auto w = world_with_task(fmt::format("object spoon1 : {} at (0.40, -0.25) yaw 180 deg\nobject cup1 : {} at (0.55, 0.1)",
                                       spoon, cup),
                           "stir(tool = spoon1, main = cup1)");
  StirRun out;
  RunSettings settings;
  // Watch the spoon's lowest point against the cup's rim in the column that goes in and stirs (at
  // each primitive and once a simulated second: the circle takes 12.6 s at one depth).
  settings.on_progress = [&](const Progress& at) {
    if (at.column != 3) return;
    double rim = 0.0, bottom = 1e9;
    for (const PerceivedObject& o : w->backend.perception().perceive()) {
      if (o.name == "cup1") rim = o.top;
      if (o.name == "spoon1" && o.bottom) bottom = *o.bottom;
    }
    out.deepest = std::max(out.deepest, rim - bottom);
  };
  out.result = run_task(*w, settings);
  return out;
}

bool held_back(const TaskResult& r) {
  for (const ActionResult& a : r.actions)
    for (const Recovery& c : a.recoveries)
      if (c.cause.find("was held back: spoon1 got") != std::string::npos) return true;
  return false;
}

TEST(OdeStirring, ASpoonStirsInACupWiderThanItsHead) {
  const StirRun r = stir("orange_spoon", "yellow_cup");  // 5.8 cm head, 8.2 cm opening
  EXPECT_TRUE(r.result.success) << r.result.reason;
  EXPECT_GT(r.deepest, 0.03);
}

TEST(OdeStirring, ASpoonWiderThanTheOpeningIsHeldBackOnTheRim) {
  for (const auto& [spoon, cup] : {std::pair{"orange_spoon", "blue_cup"}, std::pair{"black_spoon", "yellow_cup"}}) {
    const StirRun r = stir(spoon, cup);
    EXPECT_FALSE(r.result.success) << spoon << " in " << cup;
    EXPECT_TRUE(held_back(r.result)) << spoon << " in " << cup << ": " << r.result.reason;
    EXPECT_LT(r.deepest, 0.01) << spoon << " in " << cup;
  }
}

// Unloading (issue 5): the library's unload takes the paddle board by its handle, lifts it, and
// tips it beside the bowl: the cucumber on it rolls off into the bowl.
TEST(OdeUnloading, ATippedBoardLetsWhatLiesOnItRollIntoTheBowl) {
  auto w = world_with_task("object board1 : cutting_board at (0.62, 0.0)\nobject cucumber1 : cucumber at (0.62, 0.0)\n"
                           "object bowl1 : salad_bowl at (0.50, 0.35)",
                           "unload(main = board1, load = cucumber1, secondary = bowl1)");
  EXPECT_EQ(w->backend.support_of("cucumber1"), "board1");
  const TaskResult r = run_task(*w);
  EXPECT_TRUE(r.success) << r.reason;
  EXPECT_EQ(w->backend.support_of("cucumber1"), "bowl1");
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

}  // namespace
}  // namespace lam

#include "robot_model.hpp"

namespace lam {
namespace {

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

}  // namespace
}  // namespace lam

namespace lam {
namespace {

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
// plus their box's half diagonal; spread fingers reach 2 cm less far down than straight ones.
TEST(OdeHand, KnowsHowFarItsFingersReach) {
  auto w = world("");
  sim::OdeBackend& b = w->backend;
  const RobotDecl& robot = w->program.program.robots.at("lwr_sdh");
  b.hand().command_positions(robot.preshape("power"), 1.0);
  run(b, 1.5);
  const auto power = b.hand().finger_reach();
  ASSERT_TRUE(power);
  EXPECT_NEAR(power->out, 0.127, 0.01);
  b.hand().command_positions(std::vector<double>(7, 0.0), 1.0);
  run(b, 1.5);
  const auto straight = b.hand().finger_reach();
  ASSERT_TRUE(straight);
  EXPECT_NEAR(straight->out, 0.038 + 0.014, 0.006) << "a finger's root and its box's half diagonal";
  EXPECT_GT(straight->down(), power->down() + 0.015) << "straight fingers reach farther down than the spread ones";
}

// Before, take_down out of the bucket failed at its first column ("relation 'main, secondary'
// is T"), then at the grasp: the open power preshape (12.7 cm from the grasp axis) came down on
// the bucket's rim (8.5 cm inside). The hand now narrows into the vessel and takes what is in it,
// at poses drawn across the workspace.
TEST(OdeContainment, TakeDownOutOfTheBucketSucceedsAcrossTheWorkspace) {
  std::mt19937 rng(17);
  std::uniform_real_distribution<double> x(0.42, 0.60), y(-0.22, 0.22);
  for (const char* what : {"blue_cup", "orange"}) {
    for (int trial = 0; trial < 2; ++trial) {
      const double bx = x(rng), by = y(rng);
      const double gx = bx > 0.5 ? bx - 0.1 : bx + 0.1, gy = by > 0 ? by - 0.2 : by + 0.2;
      auto w = world_with_task(fmt::format("object bucket1 : orange_bucket at ({:.3f}, {:.3f})\nobject m1 : {} at ({:.3f}, {:.3f})",
                                           bx, by, what, bx, by),
                               fmt::format("take_down(main = m1, primary = bucket1, secondary = table, goal = ({:.3f}, {:.3f}))", gx, gy));
      const TaskResult r = run_task(*w);
      EXPECT_TRUE(r.success) << what << " at (" << bx << ", " << by << "): " << r.reason;
    }
  }
}

// The hand that sets a cup down in the bucket lets go no wider than the opening: before, it
// opened against the wall and tipped the bucket off the table ("relation 'primary, secondary'
// became N" as it settled).
TEST(OdeContainment, PutOnTopIntoTheBucketLetsGoInsideItAcrossTheWorkspace) {
  std::mt19937 rng(23);
  std::uniform_real_distribution<double> x(0.42, 0.60), y(-0.22, 0.22);
  for (int trial = 0; trial < 3; ++trial) {
    const double bx = x(rng), by = y(rng);
    const double cx = bx > 0.5 ? bx - 0.16 : bx + 0.16, cy = by > 0 ? by - 0.12 : by + 0.12;
    auto w = world_with_task(fmt::format("object bucket1 : orange_bucket at ({:.3f}, {:.3f})\nobject cup1 : blue_cup at ({:.3f}, {:.3f})",
                                         bx, by, cx, cy),
                             "put_on_top(main = cup1, primary = table, secondary = bucket1)");
    const TaskResult r = run_task(*w);
    EXPECT_TRUE(r.success) << "bucket at (" << bx << ", " << by << "), cup at (" << cx << ", " << cy << "): " << r.reason;
  }
}

// Push by holding drags the 400 g box, pressed from above, to its goal (thesis Table 2.6 no. 3;
// arm_move(goal) fails unless it ends within 2 cm). With the solver's 30 sweeps a step the box
// crept out from under the pads and ended 8 cm short; while the hand presses it the solver now
// sweeps until friction holds. Without recoveries, at poses and goals drawn across the workspace.
TEST(OdePushing, ABoxPressedFromAboveIsDraggedToItsGoalAcrossTheWorkspace) {
  std::mt19937 rng(29);
  std::uniform_real_distribution<double> x(0.42, 0.60), y(-0.2, 0.2), yaw(-20, 20), turn(-M_PI, M_PI), far(0.12, 0.2);
  for (int trial = 0; trial < 3; ++trial) {
    const double bx = x(rng), by = y(rng), a = turn(rng), d = far(rng);
    const double gx = std::clamp(bx + d * std::cos(a), 0.4, 0.62), gy = std::clamp(by + d * std::sin(a), -0.25, 0.25);
    auto w = world_with_task(fmt::format("object box1 : box at ({:.3f}, {:.3f}) yaw {:.0f} deg", bx, by, yaw(rng)),
                             fmt::format("push_by_holding(main = box1, goal = ({:.3f}, {:.3f}))", gx, gy));
    const TaskResult r = run_task_once(*w);
    EXPECT_TRUE(r.success) << "box at (" << bx << ", " << by << "), goal (" << gx << ", " << gy << "): " << r.reason;
  }
}

// Drop (thesis Tables 3.5–3.6): a ball nearly as wide as the open power grasp (5.2 cm radius) let
// go over the bucket falls into it clear of the fingers. Before, the engine ended hand_release as
// soon as the pads let go, the fingers stopped barely open, and the ball, still between them,
// touched them again as the arm rose: an extra column ("the definition has 5 columns, the
// observation 6"). A release the relations overtake now opens as far as it would have.
TEST(OdeDropping, ABallAsWideAsTheHandFallsClearOfTheFingersAcrossTheWorkspace) {
  std::mt19937 rng(37);
  std::uniform_real_distribution<double> x(0.42, 0.60), y(-0.25, -0.1), bucket_x(0.42, 0.56), bucket_y(0.18, 0.28);
  for (int trial = 0; trial < 3; ++trial) {
    const double bx = x(rng), by = y(rng), cx = bucket_x(rng), cy = bucket_y(rng);
    auto w = world_with_task(fmt::format("object board1 : gray_board at ({:.3f}, {:.3f})\nobject ball1 : big_ball at ({:.3f}, "
                                         "{:.3f})\nobject bucket1 : orange_bucket at ({:.3f}, {:.3f})",
                                         bx, by, bx, by, cx, cy),
                             "drop(main = ball1, primary = board1, secondary = bucket1)",
                             "class big_ball : round_fruit { shape = sphere(radius = 5.2 cm); mass = 412 g }");
    const TaskResult r = run_task_once(*w);
    EXPECT_TRUE(r.success) << "ball at (" << bx << ", " << by << "), bucket at (" << cx << ", " << cy << "): " << r.reason;
  }
}

// Shake (thesis Figure 3.23) of tall vessels unlike the library's, set down on a rimless plate.
// Column 2's lift ends as main leaves the table; before, the ±4 cm sine shook a 15 cm bottle into
// the table from there, and the straight, low move to the plate met its edge, so a cup set down
// half on it fell onto the table ("the end state did not hold"). The shake now rises from where
// the lift left it, and the hand carries main over the plate before setting it down.
TEST(OdeShaking, TallVesselsAreShakenAndSetDownOnThePlateAcrossTheWorkspace) {
  std::mt19937 rng(41);
  std::uniform_real_distribution<double> x(0.45, 0.60), y(-0.2, 0.0), yaw(-90, 90), plate_x(0.36, 0.45), plate_y(0.15, 0.29);
  for (const char* what : {"tall_cup", "tall_bottle"}) {
    for (int trial = 0; trial < 2; ++trial) {
      const double mx = x(rng), my = y(rng), px = plate_x(rng), py = plate_y(rng);
      auto w = world_with_task(fmt::format("object m1 : {} at ({:.3f}, {:.3f}) yaw {:.0f} deg\nobject plate1 : plate_white at "
                                           "({:.3f}, {:.3f})",
                                           what, mx, my, yaw(rng), px, py),
                               "shake(main = m1, primary = table, secondary = plate1)",
                               "class tall_cup : cup { shape = vessel(radius = 4 cm, height = 11 cm, wall = 3 mm); mass = 168 g }\n"
                               "class tall_bottle : bottle { shape = vessel(radius = 3.8 cm, height = 15 cm, wall = 3 mm); mass = 606 g }");
      const TaskResult r = run_task(*w);
      EXPECT_TRUE(r.success) << what << " at (" << mx << ", " << my << "), plate at (" << px << ", " << py << "): " << r.reason;
    }
  }
}

// Punch (thesis Table A.1) with the fist: before, the move aimed the grasp centre, 12 cm out from
// the palm and empty in a fist, 1 cm into the box, so the knuckles, 2.6 cm out from the palm,
// stopped above it and the hand never touched it ("relation 'manipulator, main' is N"). A hand
// shaped to strike now leads with its fingers (HandDriver::finger_reach). Without recoveries,
// across the workspace.
TEST(OdeStriking, APunchMeetsTheBoxWithTheKnucklesAcrossTheWorkspace) {
  std::mt19937 rng(31);
  std::uniform_real_distribution<double> x(0.42, 0.60), y(-0.2, 0.2), yaw(-20, 20);
  for (const char* what : {"box", "small_cube"}) {
    const double bx = x(rng), by = y(rng);
    auto w = world_with_task(fmt::format("object m1 : {} at ({:.3f}, {:.3f}) yaw {:.0f} deg", what, bx, by, yaw(rng)),
                             "punch(main = m1)");
    const TaskResult r = run_task_once(*w);
    EXPECT_TRUE(r.success) << what << " at (" << bx << ", " << by << "): " << r.reason;
  }
}

// Where the fingers cannot fit, narrowed as far as they go (the SDH-2's roots alone stand 3.8 cm
// from the axis; a yellow cup leaves 3.6 cm around an apple), the action fails at once and says so.
TEST(OdeContainment, AHandThatDoesNotFitIntoTheCupSaysSo) {
  auto w = world_with_task("object cup1 : yellow_cup at (0.5, 0.1)\nobject apple1 : green_apple at (0.5, 0.1)",
                           "take_down(main = apple1, primary = cup1, secondary = table, goal = (0.45, -0.15))");
  const TaskResult r = run_task(*w);
  EXPECT_FALSE(r.success);
  EXPECT_THAT(r.reason, ::testing::HasSubstr("hand_preshape(power): the fingers do not fit into cup1 to take apple1"));
  EXPECT_THAT(r.reason, ::testing::HasSubstr("not retried"));
}

}  // namespace
}  // namespace lam
