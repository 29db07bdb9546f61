// The library's actions run by the engine in the ODE simulation (docs/simulation.md), each at
// poses drawn across the workspace where the action allows: stir and unload, taking out of and
// putting into vessels, inserting, pushing by holding, dropping, shaking and punching. Each test
// names the failure it pinned.

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <iterator>
#include <random>

#include <fmt/format.h>

#include "lam/core/task_runner.hpp"
#include "ode_world.hpp"
#include "standard_primitives.hpp"
#include "standard_sensors.hpp"

namespace lam {
namespace {

using sim_test::World;
using sim_test::world_with_task;

/// Runs the world's task with the library's primitives and the standard sensors.
TaskResult run_task(World& w, const RunSettings& settings = {}) {
  const dsl::Program& p = w.program.program;
  const RobotDecl& robot = p.robots.at(p.scenes.at("s").robot.value_or("lwr_sdh"));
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

// Stirring (thesis Table B.10): the library's stir, run by the engine in the simulation. A
// spoon's head goes through a cup's opening that is wider than it and stirs; one wider than the
// opening is held back on the rim, and the action fails for that reason.
struct StirRun {
  TaskResult result;
  double deepest = -1.0;  ///< how far under the cup's rim the spoon's lowest point got (m)
};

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

// Push from A to B: the apple, touching the box on the side away from the cube, is taken, slid
// off the box and brought round it to the cube. Before, the hand pressed it from the top and it
// rolled out of the cage at half the hand's speed (1 of 10 in the library campaign); brought
// straight, it pushed the box into the cube. Without recoveries, across the workspace.
TEST(OdePushing, AnAppleIsBroughtRoundTheBoxToTheCubeAcrossTheWorkspace) {
  std::mt19937 rng(41);
  std::uniform_real_distribution<double> x(0.48, 0.56), y(-0.12, -0.04), side(-0.06, 0.06), yaw(-10, 10);
  for (int trial = 0; trial < 3; ++trial) {
    const double bx = x(rng), by = y(rng), cx = bx + side(rng), cy = by + 0.26, turn = yaw(rng);
    const std::string scene = fmt::format("object box1 : box at ({:.3f}, {:.3f}) yaw {:.0f} deg\nobject apple1 : green_apple at "
                                          "({:.3f}, {:.3f})\nobject cube1 : small_cube at ({:.3f}, {:.3f})",
                                          bx, by, turn, bx, by - 0.105, cx, cy);
    auto w = world_with_task(scene, "push_from_to(main = apple1, primary = box1, secondary = cube1)");
    const TaskResult r = run_task_once(*w);
    EXPECT_TRUE(r.success) << scene << ": " << r.reason;
  }
}

// Put over: the hand takes the 22 cm beaker from the side (rolled a quarter turn, tipped level
// across the line from the base, from the side away from the cube), lifts it, rolls it over and
// lowers it over the cube until its rim stands on the table. Before, put_over took a cup from the
// top, and a hand holding an upturned cup from the top is under it (0 of 10 in the library
// campaign). Without recoveries, across the workspace.
TEST(OdeCovering, ABeakerTakenFromTheSideIsPutOverTheCubeAcrossTheWorkspace) {
  std::mt19937 rng(43);
  std::uniform_real_distribution<double> x(0.42, 0.60), y(-0.22, 0.22), turn(-M_PI, M_PI), far(0.2, 0.3);
  for (int trial = 0; trial < 3; ++trial) {
    const double bx = x(rng), by = y(rng), a = turn(rng), d = far(rng);
    const double cx = std::clamp(bx + d * std::cos(a), 0.4, 0.62), cy = std::clamp(by + d * std::sin(a), -0.25, 0.25);
    const std::string scene = fmt::format("object beaker1 : tall_beaker at ({:.3f}, {:.3f})\nobject cube1 : small_cube at ({:.3f}, {:.3f})",
                                          bx, by, cx, cy);
    auto w = world_with_task(scene, "put_over(main = beaker1, primary = table, secondary = cube1)");
    const TaskResult r = run_task_once(*w);
    EXPECT_TRUE(r.success) << scene << ": " << r.reason;
    const std::optional<motion::Pose> beaker = w->backend.object_pose("beaker1");
    ASSERT_TRUE(beaker.has_value());
    EXPECT_LT((beaker->orientation * Eigen::Vector3d::UnitZ()).z(), -0.95) << scene << ": upside down";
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
// Pipettes (docs/simulation.md): the hand takes the glass pipette standing on the table by its
// upper end with its `pinch`, dips its tip to the floor of the cup and lifts it; the water sample
// comes up in the tube, and stays in it when the pipette is stood back where it was. Before,
// nothing drew liquid, and the SDH-2's precision let the 2 cm tube slip between its fingers.
TEST(OdePipettes, AHeldPipetteDrawsTheWaterItsTipIsInAcrossTheWorkspace) {
  std::mt19937 rng(53);
  std::uniform_real_distribution<double> x(0.40, 0.60), y(-0.25, -0.05), cup_x(0.45, 0.62), cup_y(0.05, 0.25);
  for (int trial = 0; trial < 4; ++trial) {
    const std::string robot = trial % 2 == 0 ? "panda" : "lwr_sdh";
    const double px = x(rng), py = y(rng), cx = cup_x(rng), cy = cup_y(rng);
    auto w = world_with_task(fmt::format("object pipette1 : glass_pipette at ({:.3f}, {:.3f})\nobject cup1 : yellow_cup at "
                                         "({:.3f}, {:.3f})\nobject water1 : water_sample at ({:.3f}, {:.3f})",
                                         px, py, cx, cy, cx, cy),
                             "pipette(main = pipette1, load = water1, primary = cup1)", "", robot);
    const TaskResult r = run_task(*w);
    EXPECT_TRUE(r.success) << robot << ": pipette at (" << px << ", " << py << "), cup at (" << cx << ", " << cy << "): " << r.reason;
    const motion::Pose pipette = *w->backend.object_pose("pipette1"), water = *w->backend.object_pose("water1");
    const Eigen::Vector3d in_tube = pipette.orientation.inverse() * (water.position - pipette.position);
    EXPECT_LT(in_tube.head<2>().norm(), 0.005) << "in the tube";
    EXPECT_LT(in_tube.z(), -0.05) << "at its tip";
  }
}

// Load: the scoop, taken by its handle and tipped on its side, is drawn across the bowl's floor;
// its lip presses the apricot against the bowl's wall until it climbs in, and the scoop, tipped
// up about its own middle, lifts it out and is put back with it. Scoops are drawn where the LWR's
// hand takes the handle level: nearer its base it takes it tipped, and the tipped scoop keeps the
// tilt all through the action (docs/simulation.md, "Scooping").
TEST(OdeLoading, AScoopTakesAnApricotOutOfTheBowlAcrossTheWorkspace) {
  std::mt19937 rng(59);
  std::uniform_real_distribution<double> x(0.52, 0.62), y(-0.25, 0.25), turn(-20, 20), bowl_x(0.42, 0.62);
  for (int trial = 0; trial < 3; ++trial) {
    double sx = 0, sy = 0, bx = 0, by = 0;
    do {
      sx = x(rng), sy = y(rng), bx = bowl_x(rng), by = y(rng);
    } while (std::hypot(sx - bx, sy - by) < 0.25);
    const std::string scene = fmt::format("object scoop1 : red_scoop at ({:.3f}, {:.3f}) yaw {:.0f} deg\nobject bowl1 : white_bowl at "
                                          "({:.3f}, {:.3f})\nobject apricot1 : apricot at ({:.3f}, {:.3f})",
                                          sx, sy, turn(rng), bx, by, bx, by);
    auto w = world_with_task(scene, "load(main = scoop1, load = apricot1, primary = bowl1)");
    const TaskResult r = run_task_once(*w);
    EXPECT_TRUE(r.success) << scene << ": " << r.reason;
    const motion::Pose scoop = *w->backend.object_pose("scoop1"), apricot = *w->backend.object_pose("apricot1");
    const Eigen::Vector3d in_scoop = scoop.orientation.inverse() * (apricot.position - scoop.position);
    EXPECT_LT(in_scoop.head<2>().norm(), 0.01) << scene << ": in the scoop";
    EXPECT_GT((scoop.orientation * Eigen::Vector3d::UnitZ()).z(), 0.95) << scene << ": set down upright";
  }
}

// Insert: the knife is turned across the line from the robot's base over the cup, tipped upright
// about that line, lowered towards the cup's floor and let go standing there, on both robots,
// whichever way it lay. Before, it was tipped about the world's y (upright only when
// it lay along x, and in postures the LWR could not hold near the cup) and let go as its tip
// passed the rim; and a knife standing in a cup, its middle above the rim, was seen touching the
// table through the cup's bottom (docs/simulation.md, "Vessels").
TEST(OdeInsertion, AKnifeIsLeftStandingInTheCupAcrossTheWorkspace) {
  std::mt19937 rng(61);
  std::uniform_real_distribution<double> x(0.40, 0.60), y(-0.25, -0.05), cup_x(0.45, 0.62), cup_y(0.05, 0.25),
      yaw(-0.35, 0.35);
  for (int trial = 0; trial < 4; ++trial) {
    const std::string robot = trial % 2 == 0 ? "lwr_sdh" : "panda";
    const double kx = x(rng), ky = y(rng), kyaw = yaw(rng), cx = cup_x(rng), cy = cup_y(rng);
    auto w = world_with_task(fmt::format("object knife1 : red_knife at ({:.3f}, {:.3f}) yaw {:.3f} rad\nobject cup1 : "
                                         "yellow_cup at ({:.3f}, {:.3f})",
                                         kx, ky, kyaw, cx, cy),
                             "insert(main = knife1, primary = table, secondary = cup1)", "", robot);
    const TaskResult r = run_task(*w);
    const std::string where = fmt::format("{}: knife at ({:.3f}, {:.3f}) yaw {:.2f}, cup at ({:.3f}, {:.3f})", robot, kx, ky,
                                          kyaw, cx, cy);
    EXPECT_TRUE(r.success) << where << ": " << r.reason;
    const motion::Pose knife = *w->backend.object_pose("knife1");
    const Eigen::Vector3d along = knife.orientation * Eigen::Vector3d::UnitX();
    EXPECT_GT(std::abs(along.z()), std::cos(0.8)) << where << ": the knife lies at a slant";
    EXPECT_LT((knife.position - Eigen::Vector3d(cx, cy, knife.position.z())).head<2>().norm(), 0.06) << where;
  }
}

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

// Screw and unscrew on a thread (thread_pitch, thread_turns; docs/simulation.md, "Threads"): the
// lid comes off the jar only once it is turned out, and a lid screwed on holds the jar when it is
// lifted, across the workspace.
TEST(OdeThreads, ALidIsUnscrewedFromAJarAndScrewedOnAgainAcrossTheWorkspace) {
  std::mt19937 rng(51);
  std::uniform_real_distribution<double> x(0.45, 0.60), y(-0.2, 0.2), lid_x(0.38, 0.45), lid_y(-0.3, -0.2);
  for (int trial = 0; trial < 2; ++trial) {
    const double jx = x(rng), jy = y(rng), lx = lid_x(rng), ly = lid_y(rng);
    auto off = world_with_task(fmt::format("object jar1 : jar at ({0:.3f}, {1:.3f})\nobject lid1 : jar_lid at ({0:.3f}, {1:.3f})", jx, jy),
                               "unscrew(main = lid1, primary = jar1, secondary = table)");
    const TaskResult unscrewed = run_task(*off);
    EXPECT_TRUE(unscrewed.success) << "unscrew, jar at (" << jx << ", " << jy << "): " << unscrewed.reason;
    EXPECT_EQ(off->backend.support_of("jar1"), "table");
    auto on = world_with_task(fmt::format("object lid1 : jar_lid at ({:.3f}, {:.3f})\nobject jar1 : jar at ({:.3f}, {:.3f})", lx, ly, jx, jy),
                              "screw(main = lid1, primary = table, secondary = jar1)");
    const TaskResult screwed = run_task(*on);
    EXPECT_TRUE(screwed.success) << "screw, jar at (" << jx << ", " << jy << "): " << screwed.reason;
    const double jar_at = on->backend.object_pose("jar1")->position.z();
    sim_test::grasp_and_lift(*on, "lid1", "precision", 0.10, 0.2);
    EXPECT_GT(on->backend.object_pose("jar1")->position.z() - jar_at, 0.08) << "screwed on, the jar comes with its lid";
  }
  // The same thread on a bottle's cap and a mug's lid (7.4 and 8.4 cm across).
  for (const auto& [vessel, lid] : {std::pair{"capped_bottle", "bottle_cap"}, std::pair{"travel_mug", "mug_lid"}}) {
    const double vx = x(rng), vy = y(rng);
    auto off = world_with_task(fmt::format("object v1 : {0} at ({2:.3f}, {3:.3f})\nobject lid1 : {1} at ({2:.3f}, {3:.3f})",
                                           vessel, lid, vx, vy),
                               "unscrew(main = lid1, primary = v1, secondary = table)");
    const TaskResult unscrewed = run_task(*off);
    EXPECT_TRUE(unscrewed.success) << lid << " off " << vessel << " at (" << vx << ", " << vy << "): " << unscrewed.reason;
    EXPECT_EQ(off->backend.support_of("v1"), "table");
  }
}

// Break off (docs/simulation.md, "Breaking off"): a part glued on a box is twisted off and laid on
// the plate across the workspace; one too strong for the bend and the pull stays on its box, and
// the action fails for that reason.
TEST(OdeBonds, APartIsBrokenOffAndLaidOnThePlateAcrossTheWorkspace) {
  std::mt19937 rng(61);
  std::uniform_real_distribution<double> x(0.45, 0.60), y(-0.05, 0.2), yaw(-30, 30);
  for (int trial = 0; trial < 3; ++trial) {
    const double bx = x(rng), by = y(rng);
    const bool strong = trial == 2;
    auto w = world_with_task(fmt::format("object box1 : box at ({0:.3f}, {1:.3f}) yaw {2:.0f} deg\n"
                                         "object part1 : glued_cube at ({0:.3f}, {1:.3f}) yaw {2:.0f} deg {3}\n"
                                         "object plate1 : plate_white at (0.42, -0.25)",
                                         bx, by, yaw(rng), strong ? "{ break_force = 60 N; break_torque = 5 Nm }" : ""),
                             "break_off(main = part1, primary = box1, secondary = plate1)");
    const TaskResult r = run_task(*w);
    if (strong) {
      EXPECT_FALSE(r.success) << "a part that holds at 60 N";
      EXPECT_NE(w->backend.support_of("part1"), "plate1");
    } else {
      EXPECT_TRUE(r.success) << "box at (" << bx << ", " << by << "): " << r.reason;
      EXPECT_EQ(w->backend.support_of("part1"), "plate1");
    }
  }
}

// Pick apart (docs/simulation.md, "Breaking off"): the slow pull breaks a cube lightly glued on a
// box (2 N, less than the box weighs) and sets it on the table; glued at 60 N and 5 N m, the box
// comes along and the action fails.
TEST(OdeBonds, APartLightlyGluedIsPickedApartAcrossTheWorkspace) {
  std::mt19937 rng(71);
  std::uniform_real_distribution<double> x(0.45, 0.60), y(-0.15, 0.2), yaw(-30, 30);
  for (const double glue : {2.0, 2.0, 60.0}) {
    const double bx = x(rng), by = y(rng);
    auto w = world_with_task(fmt::format("object box1 : box at ({0:.3f}, {1:.3f}) yaw {2:.0f} deg\n"
                                         "object part1 : glued_cube at ({0:.3f}, {1:.3f}) yaw {2:.0f} deg {{ break_force = {3} N; break_torque = {4} Nm }}",
                                         bx, by, yaw(rng), glue, glue / 12),
                             "pick_apart(main = part1, primary = box1, secondary = table)");
    const TaskResult r = run_task(*w);
    if (glue > 3.92) {
      EXPECT_FALSE(r.success) << "glued at " << glue << " N, box at (" << bx << ", " << by << ")";
    } else {
      EXPECT_TRUE(r.success) << "box at (" << bx << ", " << by << "): " << r.reason;
      EXPECT_EQ(w->backend.support_of("part1"), "table");
    }
  }
}

// Cut away saws along the blade, as cut does, wherever the fruit lies: before, its stroke was a
// fixed one in the world's axes, across the blade when the banana lay turned, and it sawed the
// knife loose in the pinch (docs/results.md).
TEST(OdeCutting, CutAwaySawsAlongTheBladeWhereverTheFruitLies) {
  std::mt19937 rng(67);
  std::uniform_real_distribution<double> x(0.42, 0.55), y(-0.05, 0.15), yaw(-0.35, 0.35), knife_x(0.40, 0.55),
      knife_y(-0.25, -0.15);
  for (int trial = 0; trial < 2; ++trial) {
    const std::string robot = trial % 2 == 0 ? "lwr_sdh" : "panda";
    const double cx = x(rng), cy = y(rng), a = yaw(rng), kx = knife_x(rng), ky = knife_y(rng);
    const double apart = 0.02 + 0.018;  // side by side, touching: the cucumber's radius and the banana's
    auto w = world_with_task(
        fmt::format("object knife1 : yellow_knife at ({:.3f}, {:.3f})\nobject cucumber1 : cucumber at ({:.3f}, {:.3f}) yaw "
                    "{:.3f} rad\nobject banana1 : banana at ({:.3f}, {:.3f}) yaw {:.3f} rad",
                    kx, ky, cx, cy, a, cx - apart * std::sin(a), cy + apart * std::cos(a), a),
        "cut_away(tool = knife1, main = banana1, primary = cucumber1)", "", robot);
    // The knife's place and its axis once a simulated second while it saws (column 3).
    std::vector<Eigen::Vector3d> at;
    Eigen::Vector3d blade = Eigen::Vector3d::Zero();
    RunSettings settings;
    settings.engine.max_retries = 0;
    settings.on_progress = [&](const Progress& p) {
      if (p.column != 3 || p.primitive != "arm_move_periodic") return;
      const motion::Pose knife = *w->backend.object_pose("knife1");
      at.push_back(knife.position);
      blade = knife.orientation * Eigen::Vector3d::UnitX();
    };
    run_task(*w, settings);
    ASSERT_GE(at.size(), 4u) << robot << ": the saw ran " << at.size() << " samples";
    // Where it went between samples, against the blade's own axis, horizontally.
    for (std::size_t k = 1; k < at.size(); ++k) {
      const Eigen::Vector2d moved = (at[k] - at[k - 1]).head<2>();
      if (moved.norm() < 0.004) continue;
      EXPECT_GT(std::abs(moved.normalized().dot(blade.head<2>().normalized())), 0.9)
          << robot << ": cucumber at (" << cx << ", " << cy << ") yaw " << a << ", sample " << k;
    }
  }
}

// A simulation that blows up says so and ends there (docs/simulation.md, "When the simulation
// diverges"). A robot declared with a Cartesian stiffness of 10^7 N/m, far beyond what the
// explicit impedance law holds at a 1 ms step, shakes its fingers apart within seconds; what
// follows is not physics, so the action fails with that sentence and is not retried.
TEST(OdeDivergence, ASolverThatBlowsUpEndsTheRunAndSaysSo) {
  std::ifstream in(std::string(LAM_SOURCE_DIR) + "/robots/lwr_sdh.act");
  std::string robot((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  auto replace = [&](const std::string& from, const std::string& to) {
    for (std::size_t at = robot.find(from); at != std::string::npos; at = robot.find(from, at + to.size()))
      robot.replace(at, from.size(), to);
  };
  replace("robot lwr_sdh {", "robot stiff {");
  replace("urdf = \"", "urdf = \"" + std::string(LAM_SOURCE_DIR) + "/robots/");
  replace("stiffness = (1500, 1500, 1500) N/m", "stiffness = (1e7, 1e7, 1e7) N/m");
  ASSERT_NE(robot.find("1e7"), std::string::npos);
  auto w = world_with_task("object b : box at (0.5, 0.1)", "poke(main = b)", robot, "stiff");
  const TaskResult r = run_task(*w);
  ASSERT_EQ(r.actions.size(), 1u);
  EXPECT_EQ(r.actions[0].outcome, "failure");
  EXPECT_THAT(r.actions[0].reason, ::testing::HasSubstr("the simulation diverged at t = "));
  EXPECT_THAT(r.actions[0].reason, ::testing::HasSubstr("nothing after this is physics"));
  EXPECT_TRUE(r.actions[0].recoveries.empty());
  EXPECT_LT(r.sim_time, 10.0);
  // The same robot, stiff as the LWR is declared, pokes the box.
  auto fine = world_with_task("object b : box at (0.5, 0.1)", "poke(main = b)");
  EXPECT_TRUE(run_task(*fine).success);
}

}  // namespace
}  // namespace lam
