// The planner over touching relations (thesis 4.2): Figure 4.5's two plans, shortest plans,
// goals that cannot be reached, and typing that keeps the table where it is.

#include "lam/core/planner.hpp"

#include <algorithm>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "fixtures.hpp"

namespace lam {
namespace {

using ::testing::Contains;
using ::testing::ElementsAre;

Literal t(std::string a, std::string b) { return {true, std::move(a), std::move(b)}; }
Literal n(std::string a, std::string b) { return {false, std::move(a), std::move(b)}; }

std::vector<std::string> printed(const std::vector<PlanStep>& plan) {
  std::vector<std::string> out;
  for (const PlanStep& s : plan) out.push_back(to_string(s));
  return out;
}

TEST(Planner, ARoleDeclaredTheSameAsAnotherIsThatOne) {
  const PlannerAction put = planner_action(test::put_on_top());
  EXPECT_EQ(put.parameters, (std::vector<std::string>{"main", "primary", "secondary"}));
  // main–secondary_support is main–primary: one literal, not two.
  EXPECT_EQ(std::count(put.preconditions.begin(), put.preconditions.end(), t("main", "primary")), 1);
  EXPECT_EQ(std::count(put.effects.begin(), put.effects.end(), n("main", "primary")), 1);
  const PlannerAction take = planner_action(test::take_down());
  EXPECT_THAT(take.effects, Contains(t("main", "secondary")));
}

TEST(Planner, FindsBothPlansOfFigure4_5) {
  const std::vector<std::vector<PlanStep>> plans = shortest_plans(test::apples_and_box(), 4, 100);
  ASSERT_FALSE(plans.empty());
  for (const auto& plan : plans) EXPECT_EQ(plan.size(), 2u) << "the shortest plans take two actions";
  std::vector<std::vector<std::string>> all;
  for (const auto& plan : plans) all.push_back(printed(plan));
  // Both are valid by the SEC's preconditions; the first fails on the robot, the box being
  // occupied (what the teacher's preconditions are for, thesis 4.2).
  EXPECT_THAT(all, Contains(ElementsAre("put_on_top(main = apple_green, primary = table, secondary = box)",
                                        "take_down(main = apple_red, primary = box, secondary = table)")));
  EXPECT_THAT(all, Contains(ElementsAre("take_down(main = apple_red, primary = box, secondary = table)",
                                        "put_on_top(main = apple_green, primary = table, secondary = box)")));
}

TEST(Planner, AStepWhosePreconditionsDoNotHoldDoesNotApply) {
  const PlanningProblem p = test::apples_and_box();
  // The green apple does not lie on the box, so it cannot be taken down from it.
  const PlanStep step{"take_down", {{"main", "apple_green"}, {"primary", "box"}, {"secondary", "table"}}};
  EXPECT_FALSE(apply(p, p.initial, p.actions[1], step).has_value());
  const PlanStep red{"take_down", {{"main", "apple_red"}, {"primary", "box"}, {"secondary", "table"}}};
  const std::optional<RelationalState> after = apply(p, p.initial, p.actions[1], red);
  ASSERT_TRUE(after.has_value());
  EXPECT_TRUE(after->touching("apple_red", "table"));
  EXPECT_FALSE(after->touching("apple_red", "box"));
  EXPECT_TRUE(after->touching("box", "table")) << "what the step does not say stays";
}

TEST(Planner, PlansAreShortestAndAGoalThatHoldsNeedsNone) {
  // A tower: the cube on the box and the apple on the cube, all from the table.
  PlanningProblem p;
  p.actions = {planner_action(test::put_on_top())};
  p.objects = {"apple", "box", "cube", "table"};
  for (const char* o : {"apple", "box", "cube"}) p.initial.set(o, "table", true);
  p.fixed = {"table"};
  p.goal = {t("cube", "box"), t("apple", "cube"), n("apple", "table")};
  const auto plans = shortest_plans(p, 5, 100);
  ASSERT_FALSE(plans.empty());
  for (const auto& plan : plans) {
    ASSERT_EQ(plan.size(), 2u) << "one step cannot, two can";
    // Each reaches the goal, step by step (touching is symmetric: the box on the cube will do).
    RelationalState state = p.initial;
    for (const PlanStep& s : plan) {
      const std::optional<RelationalState> after = apply(p, state, p.actions[0], s);
      ASSERT_TRUE(after.has_value()) << to_string(s);
      state = *after;
    }
    for (const Literal& l : p.goal) EXPECT_TRUE(state.holds(l)) << to_string(l);
  }
  EXPECT_THAT(plans, Contains(::testing::ResultOf(printed, ElementsAre("put_on_top(main = apple, primary = table, secondary = cube)",
                                                                      "put_on_top(main = cube, primary = table, secondary = box)"))));
  p.goal = {t("box", "table")};
  const auto none_needed = shortest_plans(p, 5);
  ASSERT_EQ(none_needed.size(), 1u);
  EXPECT_TRUE(none_needed[0].empty());
}

TEST(Planner, AGoalNoPlanReachesGivesNoPlan) {
  PlanningProblem p = test::apples_and_box();
  p.goal = {t("box", "apple_green"), n("box", "table")};  // the box moves only as main, and it may not
  p.fixed = {"table", "box"};
  EXPECT_TRUE(shortest_plans(p, 4).empty());
}

TEST(Planner, TypingKeepsTheTableWhereItIs) {
  // The red apple touching the table and the table free of the box: untyped, the shortest plan
  // puts the table on the red apple; typed, the apple comes down and the box goes elsewhere.
  PlanningProblem p = test::apples_and_box();
  p.goal = {t("table", "apple_red"), n("table", "box")};
  p.fixed.clear();
  const auto untyped = shortest_plans(p, 3);
  ASSERT_EQ(untyped.size(), 1u);
  EXPECT_THAT(printed(untyped[0]), ElementsAre("put_on_top(main = table, primary = box, secondary = apple_red)"));
  p.fixed = {"table"};
  const auto typed = shortest_plans(p, 3, 100);
  ASSERT_FALSE(typed.empty());
  for (const auto& plan : typed) {
    EXPECT_EQ(plan.size(), 2u);
    for (const PlanStep& s : plan) EXPECT_NE(s.bindings.at(0).second, "table") << to_string(s);
  }
}

TEST(Planner, OtherRangesOverTheMovableObjectsTheStepDoesNotBind) {
  // Thesis 4.2's learned precondition: nothing else on the secondary.
  PlanningProblem p = test::apples_and_box();
  p.actions[0].preconditions.push_back(n(kOtherObject, "secondary"));
  const PlanStep onto_box{"put_on_top", {{"main", "apple_green"}, {"primary", "table"}, {"secondary", "box"}}};
  EXPECT_FALSE(apply(p, p.initial, p.actions[0], onto_box)) << "the red apple lies on the box";
  // The green apple lies on the table, which has room for more: the red apple may go there too.
  const PlanStep onto_table{"put_on_top", {{"main", "apple_red"}, {"primary", "box"}, {"secondary", "table"}}};
  EXPECT_TRUE(apply(p, p.initial, p.actions[0], onto_table)) << "`other` says nothing of a fixed object";
  // No plan puts the green apple on the box first any more.
  const auto plans = shortest_plans(p, 4, 100);
  ASSERT_FALSE(plans.empty());
  for (const auto& plan : plans) {
    ASSERT_EQ(plan.size(), 2u);
    EXPECT_NE(to_string(plan[0]), to_string(onto_box));
  }
}

TEST(Planner, ATransitionThatFailedIsNotPlannedAgainByAnyAction) {
  PlanningProblem p = test::apples_and_box();
  const PlanStep put{"put_on_top", {{"main", "apple_green"}, {"primary", "table"}, {"secondary", "box"}}};
  const RelationalState onto_box = *apply(p, p.initial, p.actions[0], put);
  p.failed.insert({p.initial, onto_box});
  // take_down binds the green apple "down" from the table onto the box, to the same end.
  const auto plans = shortest_plans(p, 4, 100);
  ASSERT_FALSE(plans.empty());
  for (const auto& plan : plans)
    EXPECT_NE(apply(p, p.initial, *find_action(p, plan[0].action), plan[0])->pairs(), onto_box.pairs())
        << to_string(plan[0]) << " leads where the failed step was to lead";
  // From another state the same step may be planned again.
  RelationalState elsewhere = p.initial;
  elsewhere.set("apple_red", "box", false);
  elsewhere.set("apple_red", "table", true);
  p.initial = elsewhere;
  p.goal = {t("apple_green", "box")};
  const auto again = shortest_plans(p, 4, 100);
  ASSERT_FALSE(again.empty());
  std::vector<std::string> first;
  for (const auto& plan : again) first.push_back(to_string(plan[0]));
  EXPECT_THAT(first, Contains(to_string(put)));
}

TEST(Planner, WhatRestsOnSomethingIsNeverTheTable) {
  // take_down's primary_support = secondary: the primary rests on the secondary, so the table,
  // which rests on nothing, is no primary; put_on_top's secondary_support = primary likewise
  // keeps the table from being the secondary. Without that, the green apple would be "taken
  // down" from the table onto the box.
  const PlanningProblem p = test::apples_and_box();
  EXPECT_EQ(p.actions[0].supported, (std::vector<std::string>{"secondary"}));
  EXPECT_EQ(p.actions[1].supported, (std::vector<std::string>{"primary"}));
  const auto plans = shortest_plans(p, 4, 100);
  ASSERT_EQ(plans.size(), 2u) << "only thesis Figure 4.5's two plans are left";
  for (const auto& plan : plans)
    for (const PlanStep& s : plan) {
      const std::string& primary = s.bindings.at(1).second;
      const std::string& secondary = s.bindings.at(2).second;
      EXPECT_NE(s.action == "take_down" ? primary : secondary, "table") << to_string(s);
    }
}

TEST(Planner, ApplicableStepsAreThoseWhosePreconditionsHold) {
  const PlanningProblem p = test::apples_and_box();
  std::vector<std::string> steps;
  for (const PlanStep& s : applicable_steps(p, p.initial)) steps.push_back(to_string(s));
  EXPECT_THAT(steps, Contains("take_down(main = apple_red, primary = box, secondary = table)"));
  EXPECT_THAT(steps, Contains("put_on_top(main = apple_green, primary = table, secondary = box)"));
  EXPECT_THAT(steps, ::testing::Not(Contains("take_down(main = apple_green, primary = box, secondary = table)")));
}

}  // namespace
}  // namespace lam
