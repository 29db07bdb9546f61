// The fast search (shortest_plan, plan_search.cpp) against the breadth-first one: the same length
// on problems drawn at random, plans that apply step by step and reach the goal, and what the
// planner's rules say (typing, `other`, failed transitions) kept.

#include <random>

#include <gtest/gtest.h>

#include "fixtures.hpp"
#include "lam/core/planner.hpp"

namespace lam {
namespace {

/// Whether the plan applies step by step from the initial state and ends where the goal holds.
bool reaches(const PlanningProblem& p, const std::vector<PlanStep>& plan) {
  RelationalState s = p.initial;
  for (const PlanStep& step : plan) {
    const PlannerAction* a = find_action(p, step.action);
    if (!a) return false;
    std::optional<RelationalState> next = apply(p, s, *a, step);
    if (!next) return false;
    s = *next;
  }
  return holds_all(s, p.goal);
}

TEST(PlanSearch, FindsAShortestPlanOfFigure4_5) {
  const PlanningProblem p = test::apples_and_box();
  SearchStats stats;
  const auto plan = shortest_plan(p, 6, &stats);
  ASSERT_TRUE(plan.has_value());
  EXPECT_EQ(plan->size(), 2u);
  EXPECT_TRUE(reaches(p, *plan));
  EXPECT_GT(stats.steps, 0u);
  PlanningProblem none = p;
  none.goal = {{true, "box", "apple_green"}, {false, "box", "table"}};
  none.fixed = {"table", "box"};
  EXPECT_FALSE(shortest_plan(none, 4).has_value());
  PlanningProblem done = p;
  done.goal = {{true, "apple_red", "box"}};
  ASSERT_TRUE(shortest_plan(done, 4).has_value());
  EXPECT_TRUE(shortest_plan(done, 4)->empty());
}

TEST(PlanSearch, KeepsThePlannersRules) {
  PlanningProblem p = test::apples_and_box();
  p.actions[0].preconditions.push_back({false, kOtherObject, "secondary"});
  const auto plan = shortest_plan(p, 6);
  ASSERT_TRUE(plan.has_value());
  EXPECT_EQ(plan->front().action, "take_down") << "the box is occupied: the red apple comes down first";
  PlanningProblem q = test::apples_and_box();
  const PlanStep put{"put_on_top", {{"main", "apple_green"}, {"primary", "table"}, {"secondary", "box"}}};
  q.failed.insert({q.initial, *apply(q, q.initial, q.actions[0], put)});
  const auto around = shortest_plan(q, 6);
  ASSERT_TRUE(around.has_value());
  EXPECT_NE(to_string(around->front()), to_string(put));
  EXPECT_TRUE(reaches(q, *around));
}

TEST(PlanSearch, HasTheBreadthFirstLengthOnProblemsDrawnAtRandom) {
  std::mt19937 rng(20261224);
  int planned = 0, longer = 0;  // the draws are not all trivial
  for (int trial = 0; trial < 200; ++trial) {
    PlanningProblem p;
    p.actions = {planner_action(test::put_on_top()), planner_action(test::take_down())};
    const int movables = 3 + trial % 3;
    for (int i = 0; i < movables; ++i) p.objects.push_back("o" + std::to_string(i));
    p.objects.push_back("table");
    p.fixed = {"table"};
    // Each object rests on the table or on one before it: stacks, as a scene has them.
    for (int i = 0; i < movables; ++i) {
      const int under = std::uniform_int_distribution<int>(-1, i - 1)(rng);
      p.initial.set(p.objects[i], under < 0 ? "table" : p.objects[under], true);
    }
    // A goal of one to three literals over random pairs.
    const int literals = 1 + trial % 3;
    for (int k = 0; k < literals; ++k) {
      const std::string a = p.objects[std::uniform_int_distribution<int>(0, movables - 1)(rng)];
      const std::string b = p.objects[std::uniform_int_distribution<int>(0, movables)(rng)];
      if (a != b) p.goal.push_back({std::bernoulli_distribution(0.7)(rng), a, b});
    }
    const auto all = shortest_plans(p, 4, 1);
    const auto one = shortest_plan(p, 4);
    ASSERT_EQ(all.empty(), !one.has_value()) << "trial " << trial;
    if (!one) continue;
    EXPECT_EQ(one->size(), all.front().size()) << "trial " << trial;
    EXPECT_TRUE(reaches(p, *one)) << "trial " << trial;
    ++planned;
    if (one->size() >= 2) ++longer;
  }
  EXPECT_GT(planned, 100);
  EXPECT_GT(longer, 20);
}

}  // namespace
}  // namespace lam
