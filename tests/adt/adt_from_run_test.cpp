// The ADT of an executed action, from what the engine recorded (thesis 3.3.1): its objects with
// their classes, one chunk per change of column of the pass that ended it, each primitive with
// its goal and its offset in its target's frame.

#include "lam/adt/adt_from_run.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace lam::adt {
namespace {

ColumnEntry entry(int column, double t, bool grasped, double cube_x) {
  ColumnEntry e;
  e.column = column;
  e.t = t;
  e.ee.position = {0.4 + 0.01 * t, 0.0, 0.3};
  e.grasped = grasped;
  e.objects["cube1"] = {{cube_x, 0.0, 0.025}, M_PI / 2};
  e.objects["box1"] = {{0.55, 0.25, 0.04}, 0.0};
  return e;
}

/// put_on_top that lost the cube in column 3 and resumed at column 1: entries 1 2 3, then 1 2 3 4.
ActionResult recovered_put_on_top() {
  ActionResult a;
  a.index = 1;
  a.action = "put_on_top";
  a.bindings = {{"manipulator", "hand"}, {"main", "cube1"}, {"primary", "table"}, {"secondary", "box1"},
                {"secondary_support", "table"}};
  a.outcome = "success";
  a.sec_match = true;
  a.sec_expected = SecMatrix({{{Role::manipulator, Role::main}, {Rel::N, Rel::T, Rel::T, Rel::N}},
                              {{Role::main, Role::secondary}, {Rel::N, Rel::N, Rel::T, Rel::T}},
                              {{Role::main, Role::primary}, {Rel::T, Rel::N, Rel::N, Rel::N}}});
  ActionRecord& r = a.record;
  r.entries = {entry(1, 0, false, 0.5), entry(2, 3, true, 0.5), entry(3, 4, true, 0.5),
               entry(1, 6, false, 0.45), entry(2, 9, true, 0.45), entry(3, 10, true, 0.45), entry(4, 14, false, 0.55)};
  r.end = entry(4, 15, false, 0.55);
  ExecutedPrimitive first_try;  // column 1 of the first pass: not in the ADT
  first_try.column = 1;
  first_try.call.name = "arm_move";
  first_try.t_start = 0.5;
  first_try.t_end = 2.5;
  first_try.ended = "done";
  ExecutedPrimitive reach = first_try;  // column 1 of the pass that succeeded
  reach.call.args = {{"target", Value{Symbol{"main"}}}};
  reach.t_start = 6.5;
  reach.t_end = 8.5;
  reach.target_object = "cube1";
  reach.target_place = ObjectPlace{{0.45, 0.0, 0.025}, M_PI / 2};  // the cube turned a quarter
  reach.ee_end.position = {0.45, -0.02, 0.125};  // 2 cm along -y of the world: its -x
  motion::Pose goal;
  goal.position = {0.45, 0.0, 0.125};
  reach.goal = goal;
  r.primitives = {first_try, reach};
  return a;
}

TEST(AdtFromRun, ObjectsHaveTheirClassesAndWhereTheyWereAsTheActionBegan) {
  Scene scene;
  scene.objects = {{"cube1", "cube", {0.5, 0.0}, {}, {}}, {"box1", "box", {0.55, 0.25}, {}, {}}};
  const ActionDataTable t = adt_of(recovered_put_on_top(), scene, "lwr_sdh", "../trace.csv");
  EXPECT_EQ(t.instruction, "put_on_top(main = cube1, primary = table, secondary = box1)");
  EXPECT_EQ(t.objects.at(Role::main).cls, "cube");
  EXPECT_NEAR(t.objects.at(Role::main).pose.position.x(), 0.5, 1e-12);
  EXPECT_EQ(t.objects.at(Role::primary).cls, "table");  // not declared in the scene: itself
  EXPECT_FALSE(t.objects.count(Role::tool));
  ASSERT_EQ(t.sec.size(), 3u);
  EXPECT_EQ(t.sec[0].entries, (std::vector<std::string>{"N", "T", "T", "N"}));
}

TEST(AdtFromRun, ChunksAreThoseOfThePassThatEndedTheAction) {
  const ActionDataTable t = adt_of(recovered_put_on_top(), Scene{}, "lwr_sdh", "../trace.csv");
  ASSERT_EQ(t.chunks.size(), 3u);
  EXPECT_EQ(t.chunks[0].column, 1);
  EXPECT_DOUBLE_EQ(t.chunks[0].start_time, 6.0);
  EXPECT_DOUBLE_EQ(t.chunks[0].end_time, 9.0);
  EXPECT_EQ(t.chunks[0].grasp_ungrasp, "grasp");
  EXPECT_EQ(t.chunks[0].context, "manipulator, main: N → T; main, primary: T → N");
  EXPECT_DOUBLE_EQ(t.chunks[2].end_time, 14.0);
  EXPECT_EQ(t.chunks[2].grasp_ungrasp, "ungrasp");
  EXPECT_NEAR(t.chunks[2].objects.at(Role::main).end->position.x(), 0.55, 1e-12);
  ASSERT_EQ(t.chunks[0].primitives.size(), 1u);  // the first pass's reach is not this pass's
  EXPECT_EQ(t.chunks[0].primitives[0].arguments, "target = main");
}

TEST(AdtFromRun, AnOffsetIsInTheTargetsFrameAsTheMotionBegan) {
  const ActionDataTable t = adt_of(recovered_put_on_top(), Scene{}, "lwr_sdh", "../trace.csv");
  const AdtPrimitive& reach = t.chunks[0].primitives.at(0);
  ASSERT_TRUE(reach.offset);
  EXPECT_EQ(reach.offset->role, "main");
  EXPECT_EQ(reach.offset->object, "cube1");
  // The cube's x is the world's y: 2 cm along the world's -y is 2 cm along the cube's -x.
  EXPECT_NEAR(reach.offset->pose.position.x(), -0.02, 1e-9);
  EXPECT_NEAR(reach.offset->pose.position.y(), 0.0, 1e-9);
  EXPECT_NEAR(reach.offset->pose.position.z(), 0.1, 1e-9);
  ASSERT_TRUE(reach.goal);
  EXPECT_NEAR(reach.goal->position.z(), 0.125, 1e-12);
}

TEST(AdtFromRun, AFailedActionHasTheChunksItGotThrough) {
  ActionResult a = recovered_put_on_top();
  a.outcome = "failure";
  a.reason = "the box was taken away";
  a.record.entries.resize(5);  // it fell back to column 1 and reached column 2 once more
  a.record.end = entry(2, 9.5, true, 0.45);
  const ActionDataTable t = adt_of(a, Scene{}, "lwr_sdh", "../trace.csv");
  EXPECT_EQ(t.outcome, "failure");
  EXPECT_EQ(t.reason, "the box was taken away");
  ASSERT_EQ(t.chunks.size(), 2u);
  EXPECT_DOUBLE_EQ(t.chunks[1].end_time, 9.5);  // column 2 up to the action's end
}

}  // namespace
}  // namespace lam::adt
