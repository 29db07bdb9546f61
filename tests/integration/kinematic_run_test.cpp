// Library actions run by the engine on the kinematic backend (issue: engine tests on mock
// hardware): nominal runs end in Success with the SEC they define; faults are recovered from;
// an impossible action fails after the retry bound with its reason.

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "kinematic_backend.hpp"
#include "lam/core/task_runner.hpp"
#include "lam/dsl/load.hpp"
#include "standard_primitives.hpp"
#include "standard_sensors.hpp"

namespace lam {
namespace {

using ::testing::HasSubstr;

struct Run {
  dsl::LoadResult program;
  TaskResult result;
  kinematic::KinematicBackend backend;
};

/// Runs the task `t` of a file made of std.act, a scene with these items, and the task's lines.
std::unique_ptr<Run> run(const std::string& scene_items, const std::string& task_lines) {
  auto r = std::make_unique<Run>();
  dsl::LoadOptions options;
  options.act_path = {"actions", "robots"};
  r->program = dsl::load_source("import \"std.act\"\nscene s {\n  robot lwr_sdh\n  noise = 1 mm\n" + scene_items +
                                    "\n}\ntask t in s {\n" + task_lines + "\n}\n",
                                "run.act", options);
  std::string text;
  for (const auto& d : r->program.diagnostics) text += dsl::format(d);
  if (!r->program.ok()) throw std::runtime_error(text);
  const dsl::Program& p = r->program.program;
  const Scene& scene = p.scenes.at("s");
  r->backend.load({&scene, &p.classes, &p.robots.at("lwr_sdh"), 3});
  RunSettings settings;
  SensorSet sensors{sensors::make("grasped"), sensors::make("contact_z")};
  sensors.grasped->configure(p.robots.at("lwr_sdh"));
  sensors.contact_z->configure(p.robots.at("lwr_sdh"));
  r->result = run_task({&p.tasks.front(), &p.ontology, &p.classes, &scene, &p.robots.at("lwr_sdh")}, r->backend,
                       [](const std::string& name) { return std::shared_ptr<Primitive>(primitives::make(name)); },
                       sensors, settings);
  return r;
}

std::string describe(const TaskResult& t) {
  std::string out = t.reason;
  for (const ActionResult& a : t.actions) out += "\n  " + a.action + ": " + a.outcome + " " + a.reason;
  return out;
}

void expect_success(const Run& r) {
  EXPECT_TRUE(r.result.success) << describe(r.result);
  for (const ActionResult& a : r.result.actions) {
    EXPECT_EQ(a.outcome, "success") << a.action << ": " << a.reason;
    EXPECT_TRUE(a.sec_match) << a.action << " produced\n" << to_string(a.sec_observed) << "instead of\n"
                             << to_string(a.sec_expected);
    for (const Recovery& rec : a.recoveries)
      ADD_FAILURE() << a.action << ": a recovery in column " << rec.column << ": " << rec.cause;
  }
}

// ---- thesis Table 2.6's benchmark actions that need no tool physics

TEST(KinematicRun, PickAndPlace) {
  expect_success(*run("object a : red_apple at (0.5, 0.0)", "pick_and_place(main = a, primary = table, secondary = table, goal = (0.5, 0.2))"));
}
TEST(KinematicRun, PushWithGrasp) { expect_success(*run("object a : orange at (0.5, 0.0)", "push_with_grasp(main = a)")); }
TEST(KinematicRun, PushByHolding) { expect_success(*run("object b : box at (0.5, 0.0)", "push_by_holding(main = b)")); }
TEST(KinematicRun, Poke) { expect_success(*run("object b : box at (0.5, 0.0)", "poke(main = b)")); }
TEST(KinematicRun, PutOnTop) {
  expect_success(*run("object a : red_apple at (0.45, -0.2)\nobject b : box at (0.55, 0.1)",
                      "put_on_top(main = a, primary = table, secondary = b)"));
}
TEST(KinematicRun, TakeDown) {
  expect_success(*run("object b : box at (0.55, 0.1)\nobject a : red_apple at (0.55, 0.1)",
                      "take_down(main = a, primary = b, secondary = table)"));
}
TEST(KinematicRun, PushApart) {
  expect_success(*run("object b : box at (0.5, 0.0)\nobject a : green_apple at (0.5, 0.1)",
                      "push_apart(main = a, primary = b)"));
}
TEST(KinematicRun, PushTogether) {
  expect_success(*run("object b : box at (0.5, 0.0)\nobject a : green_apple at (0.5, 0.2)",
                      "push_together(main = a, secondary = b)"));
}

// ---- the thesis's first chained scenario (Figure 2.22)

TEST(KinematicRun, TheChainedScenarioOfFigure2_22) {
  const auto r = run("object box1 : box at (0.55, 0.10)\nobject red : red_apple at (0.55, 0.10)\n"
                     "object green : green_apple at (0.45, -0.20)",
                     "take_down(main = red, primary = box1, secondary = table, goal = (0.45, 0.25))\n"
                     "push_by_holding(main = box1, goal = (0.60, 0.05))\n"
                     "put_on_top(main = green, primary = table, secondary = box1)");
  expect_success(*r);
  EXPECT_EQ(r->backend.support_of("green"), "box1");
  EXPECT_EQ(r->backend.support_of("red"), "table");
  EXPECT_NEAR(r->backend.body("box1")->position.y(), 0.05, 0.01);
}

// ---- error handling (thesis 4.1, Figures 4.1 and 4.4)

TEST(KinematicRun, AGraspThatMissesIsRecovered) {
  // The apple is moved while the hand approaches it: the grasp closes on nothing.
  const auto r = run("object a : red_apple at (0.5, 0.0)\nobject b : box at (0.55, 0.25)",
                     "put_on_top(main = a, primary = table, secondary = b)\n"
                     "fault when action 1 column 1 : move(a, by = (0, -10 cm, 0))");
  ASSERT_TRUE(r->result.success) << describe(r->result);
  const ActionResult& a = r->result.actions[0];
  ASSERT_GE(a.recoveries.size(), 1u);
  EXPECT_EQ(a.recoveries[0].column, 1);
  EXPECT_EQ(a.recoveries[0].resumed_at, 1);
  EXPECT_THAT(a.recoveries[0].cause, HasSubstr("relation 'manipulator, main' is N, column 2 expects T"))
      << a.recoveries[0].cause;
  EXPECT_EQ(r->backend.support_of("a"), "b");
}

TEST(KinematicRun, AnObjectTakenFromTheHandIsRecovered) {
  const auto r = run("object a : red_apple at (0.5, 0.0)\nobject b : box at (0.55, 0.25)",
                     "put_on_top(main = a, primary = table, secondary = b)\n"
                     "fault when action 1 column 3 : snatch()");
  ASSERT_TRUE(r->result.success) << describe(r->result);
  const ActionResult& a = r->result.actions[0];
  ASSERT_GE(a.recoveries.size(), 1u);
  EXPECT_EQ(a.recoveries[0].column, 3);
  EXPECT_EQ(a.recoveries[0].resumed_at, 1);
  EXPECT_THAT(a.recoveries[0].cause, HasSubstr("relation 'manipulator, main' changed to N in column 3"));
  EXPECT_EQ(r->backend.support_of("a"), "b");
  // The SEC extracted is that of the pass that succeeded: the failed one is in the recoveries.
  EXPECT_TRUE(a.sec_match) << to_string(a.sec_observed);
}

// The apple snatched while carried lands on the box by itself: after the recovery the scene
// matches put_on_top's last column, but the action did not get it there — its SEC skipped the
// column where the hand holds the apple on the box. That is no success.
TEST(KinematicRun, AnEndStateReachedWithoutTheActionsSecIsAFailure) {
  const auto r = run("object a : red_apple at (0.5, 0.0)\nobject b : box at (0.55, 0.25)",
                     "put_on_top(main = a, primary = table, secondary = b)\n"
                     "fault when action 1 column 3 : snatch()\n"
                     "fault when action 1 column 3 : move(a, by = (5 cm, 25 cm, 8 cm))");
  ASSERT_FALSE(r->result.success);
  const ActionResult& a = r->result.actions[0];
  EXPECT_EQ(a.outcome, "failure");
  EXPECT_FALSE(a.sec_match);
  EXPECT_THAT(a.reason, HasSubstr("the relations reached its last column, but not through its SEC"));
  ASSERT_EQ(a.recoveries.size(), 1u);
  EXPECT_EQ(a.recoveries[0].resumed_at, 5);  // the last column, as seen
}

TEST(KinematicRun, AnImpossibleActionFailsAfterTheRetryBoundWithItsReason) {
  // Nothing can be put on top of an object that is not there: the box is removed first.
  const auto r = run("object a : red_apple at (0.5, 0.0)\nobject b : box at (0.55, 0.25)",
                     "put_on_top(main = a, primary = table, secondary = b)\n"
                     "fault when action 1 column 3 : remove(b)");
  ASSERT_FALSE(r->result.success);
  const ActionResult& a = r->result.actions[0];
  EXPECT_EQ(a.outcome, "failure");
  EXPECT_THAT(a.reason, HasSubstr("action put_on_top:"));
  EXPECT_THAT(r->result.reason, HasSubstr("action 1 (put_on_top) failed"));
}

TEST(KinematicRun, AFailedActionStopsTheTask) {
  const auto r = run("object a : red_apple at (0.5, 0.0)\nobject b : box at (0.55, 0.25)",
                     "put_on_top(main = a, primary = table, secondary = b)\npoke(main = b)\n"
                     "fault when action 1 column 3 : remove(b)");
  ASSERT_EQ(r->result.actions.size(), 2u);
  EXPECT_EQ(r->result.actions[0].outcome, "failure");
  EXPECT_EQ(r->result.actions[1].outcome, "not_run");
}

}  // namespace
}  // namespace lam

// ---- the rest of the library, each with objects the kinematic world can show it on.
namespace lam {
namespace {

TEST(KinematicRunLibrary, Punch) { expect_success(*run("object b : box at (0.5, 0.0)", "punch(main = b)")); }
TEST(KinematicRunLibrary, Flick) { expect_success(*run("object b : box at (0.5, 0.0)", "flick(main = b)")); }
TEST(KinematicRunLibrary, Rotate) { expect_success(*run("object b : box at (0.5, 0.0)", "rotate(main = b)")); }
TEST(KinematicRunLibrary, Align) { expect_success(*run("object b : box at (0.5, 0.0)", "align(main = b)")); }
TEST(KinematicRunLibrary, Stir) {
  expect_success(*run("object s : orange_spoon at (0.45, -0.25)\nobject w : white_bowl at (0.55, 0.1)", "stir(tool = s, main = w)"));
}
TEST(KinematicRunLibrary, Cut) {
  expect_success(*run("object k : yellow_knife at (0.45, -0.25)\nobject board : cutting_board at (0.55, 0.1)\n"
                      "object c : cucumber at (0.55, 0.1)", "cut(tool = k, main = c)"));
}
TEST(KinematicRunLibrary, Chop) {
  expect_success(*run("object k : red_knife at (0.45, -0.25)\nobject board : cutting_board at (0.55, 0.1)\n"
                      "object c : carrot at (0.55, 0.1)", "chop(tool = k, main = c)"));
}
TEST(KinematicRunLibrary, PushFromTo) {
  expect_success(*run("object p : box at (0.5, -0.1)\nobject a : green_apple at (0.5, 0.0)\nobject s : small_cube at (0.5, 0.3)",
                      "push_from_to(main = a, primary = p, secondary = s)"));
}
TEST(KinematicRunLibrary, PickApart) {
  expect_success(*run("object p : plate_white at (0.55, 0.1)\nobject a : orange at (0.55, 0.1)",
                      "pick_apart(main = a, primary = p, secondary = table)"));
}
TEST(KinematicRunLibrary, Unload) {
  // A cube on a board, carried over a bowl; tilting the board lets it fall in.
  expect_success(*run("object board : gray_board at (0.45, -0.2)\nobject c : small_cube at (0.53, -0.2)\n"
                      "object w : white_bowl at (0.55, 0.15)", "unload(main = board, load = c, secondary = w)"));
}
TEST(KinematicRunLibrary, Pour) {
  // The bottle's content (a small load inside it) falls out when the bottle is tipped over the bowl.
  expect_success(*run("object b : glass_bottle at (0.45, -0.2)\nobject d : small_cube at (0.45, -0.2)\n"
                      "object w : white_bowl at (0.55, 0.15)", "pour(main = b, load = d, secondary = w)"));
}
TEST(KinematicRunLibrary, PourTakesTheBottleWithTheHandHeadingOneWayWhateverCameBefore) {
  // The cucumber, lying across the scene, turns the hand a quarter turn; pour's `prefer = tip`
  // turns it to the robot's tip_heading (180 deg), so the bottle is held (and put back) with the
  // hand's x axis along -x.
  auto r = run("object c : cucumber at (0.35, 0.25) yaw 90 deg\nobject b : glass_bottle at (0.45, -0.2)\n"
               "object d : small_cube at (0.45, -0.2)\nobject w : white_bowl at (0.55, 0.15)",
               "pick_and_place(main = c, primary = table, secondary = table, goal = (0.3, 0.3))\n"
               "pour(main = b, load = d, secondary = w)");
  expect_success(*r);
  const Eigen::Vector3d x = r->backend.arm().pose().orientation * Eigen::Vector3d::UnitX();
  EXPECT_NEAR(std::abs(std::remainder(std::atan2(x.y(), x.x()) - M_PI, 2 * M_PI)), 0.0, 0.05);
}
TEST(KinematicRunLibrary, BreakOff) {
  // The kinematic world breaks nothing: the part (a cube against the box) only has to be pulled clear.
  expect_success(*run("object p : box at (0.5, 0.0)\nobject a : small_cube at (0.5, 0.085)\nobject s : plate_white at (0.45, -0.25)",
                      "break_off(main = a, primary = p, secondary = s)"));
}
TEST(KinematicRunLibrary, Shake) {
  expect_success(*run("object b : glass_bottle at (0.45, -0.2)\nobject p : plate_white at (0.55, 0.15)",
                      "shake(main = b, primary = table, secondary = p)"));
}
TEST(KinematicRunLibrary, Drop) {
  expect_success(*run("object t : gray_board at (0.45, -0.2)\nobject a : red_apple at (0.45, -0.2)\nobject x : orange_bucket at (0.55, 0.2)",
                      "drop(main = a, primary = t, secondary = x)"));
}
TEST(KinematicRunLibrary, Invert) {
  expect_success(*run("object c : blue_cup at (0.5, 0.0)", "invert(main = c, primary = table, secondary = table)"));
}
TEST(KinematicRunLibrary, Lay) {
  expect_success(*run("object b : banana at (0.45, -0.2)\nobject p : gray_board at (0.55, 0.15)",
                      "lay(main = b, primary = table, secondary = p)"));
}
TEST(KinematicRunLibrary, Insert) {
  expect_success(*run("object k : red_knife at (0.45, -0.2)\nobject c : yellow_cup at (0.55, 0.15)",
                      "insert(main = k, primary = table, secondary = c)"));
}
TEST(KinematicRunLibrary, Screw) {
  // A lid (the small cube) onto a box: the kinematic world has no threads, only contact.
  expect_success(*run("object l : small_cube at (0.45, -0.2)\nobject b : box at (0.55, 0.15)",
                      "screw(main = l, primary = table, secondary = b)"));
}
TEST(KinematicRunLibrary, Unscrew) {
  expect_success(*run("object b : box at (0.55, 0.15)\nobject l : small_cube at (0.55, 0.15)",
                      "unscrew(main = l, primary = b, secondary = table)"));
}

TEST(KinematicRunLibrary, PutOver) {
  // The cup is turned upside down and lowered over the cube, covering it on the table.
  const auto r = run("object c : yellow_cup at (0.45, -0.2)\nobject s : small_cube at (0.55, 0.15)",
                     "put_over(main = c, primary = table, secondary = s)");
  expect_success(*r);
  EXPECT_TRUE(r->backend.body("c")->inverted);
  EXPECT_NEAR(r->backend.body("c")->position.x(), 0.55, 0.01);
  EXPECT_EQ(r->backend.support_of("c"), "table");
}
TEST(KinematicRunLibrary, CutAway) {
  // The knife saws at the end of the cucumber where the banana touches it, until the two are apart.
  const auto r = run("object k : yellow_knife at (0.45, -0.25)\nobject board : cutting_board at (0.55, 0.1)\n"
                     "object p : cucumber at (0.45, 0.1)\nobject m : banana at (0.653, 0.1)",
                     "cut_away(tool = k, main = m, primary = p)");
  expect_success(*r);
  EXPECT_GT(r->backend.body("m")->position.x() - r->backend.body("p")->position.x(), 0.22);
}
TEST(KinematicRunLibrary, Load) {
  // The cup scoops the cube out of the bowl and is put back with it.
  const auto r = run("object c : yellow_cup at (0.45, -0.2)\nobject w : white_bowl at (0.55, 0.15)\n"
                     "object x : small_cube at (0.55, 0.15)",
                     "load(main = c, load = x, primary = w)");
  expect_success(*r);
  EXPECT_EQ(r->backend.support_of("x"), "c");
}
TEST(KinematicRunLibrary, Pipette) {
  const auto r = run("object p : glass_pipette at (0.45, -0.2)\nobject c : yellow_cup at (0.55, 0.15)\n"
                     "object d : water_sample at (0.55, 0.15)",
                     "pipette(main = p, load = d, primary = c)");
  expect_success(*r);
  EXPECT_EQ(r->backend.support_of("d"), "p");
}

// Cutting resistance in the kinematic world: the library's force saws through a cucumber's
// thickness, not through an eggplant's (thesis Table B.9: thin soft fruit cut, thick ones resisted).
TEST(KinematicRunLibrary, AHardObjectResistsCuttingAway) {
  const auto r = run("object k : yellow_knife at (0.45, -0.25)\nobject board : cutting_board at (0.55, 0.1)\n"
                     "object m : eggplant at (0.45, 0.1)\nobject p : banana at (0.653, 0.1)",
                     "cut_away(tool = k, main = m, primary = p)");  // the blade comes down on the eggplant
  ASSERT_FALSE(r->result.success);
  EXPECT_EQ(r->result.actions[0].outcome, "failure");
}

/// A world as a real robot cell is one: hardware and perception, no simulation control.
class Cell : public Backend {
 public:
  void load(const WorldSpec& spec) override { world_.load(spec); }
  void step(double dt) override { world_.step(dt); }
  double time() const override { return world_.time(); }
  ArmDriver& arm() override { return world_.arm(); }
  HandDriver& hand() override { return world_.hand(); }
  Perception& perception() override { return world_.perception(); }

 private:
  kinematic::KinematicBackend world_;
};

// The engine and the primitives need only hardware and perception: a task runs on a cell, with
// its support roles inferred from what vision sees; faults need a simulated world and are refused.
TEST(KinematicRun, ACellWithoutSimulationControlRunsTasksAndRefusesFaults) {
  for (const bool with_fault : {false, true}) {
    dsl::LoadOptions options;
    options.act_path = {"actions", "robots"};
    const auto loaded = dsl::load_source(std::string("import \"std.act\"\nscene s {\n  robot lwr_sdh\n"
                                                     "  object b : box at (0.55, 0.25)\n  object a : red_apple at (0.55, 0.25)\n}\n"
                                                     "task t in s {\n  poke(main = a)\n") +
                                             (with_fault ? "  fault when action 1 column 2 : move(b, by = (0, 5 cm, 0))\n" : "") + "}\n",
                                         "cell.act", options);
    ASSERT_TRUE(loaded.ok());
    const dsl::Program& p = loaded.program;
    Cell cell;
    cell.load({&p.scenes.at("s"), &p.classes, &p.robots.at("lwr_sdh"), 3});
    EXPECT_EQ(cell.simulation(), nullptr);
    SensorSet sensors{sensors::make("grasped"), sensors::make("contact_z")};
    sensors.grasped->configure(p.robots.at("lwr_sdh"));
    sensors.contact_z->configure(p.robots.at("lwr_sdh"));
    const RunInputs in{&p.tasks.front(), &p.ontology, &p.classes, &p.scenes.at("s"), &p.robots.at("lwr_sdh")};
    const PrimitiveFactory make = [](const std::string& name) { return std::shared_ptr<Primitive>(primitives::make(name)); };
    if (with_fault) {
      EXPECT_THROW(run_task(in, cell, make, sensors, RunSettings{}), std::invalid_argument);
      continue;
    }
    const TaskResult r = run_task(in, cell, make, sensors, RunSettings{});
    EXPECT_TRUE(r.success) << describe(r);
    EXPECT_EQ(r.actions[0].bindings.at("main_support"), "b");  // inferred from what vision sees a rest on
  }
}

}  // namespace
}  // namespace lam
