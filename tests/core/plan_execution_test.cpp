// Planning and acting (thesis 4.2, Figure 4.6) against a world that knows what the operators do
// not: put on top fails on an occupied secondary. The plan that puts the green apple on the box
// first fails there; lam plans again, or the teacher helps, and the precondition is learned.

#include "lam/core/plan_execution.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "fixtures.hpp"

namespace lam {
namespace {

using ::testing::ElementsAre;

/// The apples and the box, where a step does what its operator says unless it sets main on a
/// secondary that something else lies on; then nothing changes (the hand put the apple back).
struct ApplesWorld {
  PlanningProblem truth = test::apples_and_box();
  RelationalState state = truth.initial;
  std::vector<std::string> executed;

  ApplesWorld() {
    for (PlannerAction& a : truth.actions) a.preconditions.push_back({false, kOtherObject, "secondary"});
  }

  PlanExecutionHooks hooks() {
    PlanExecutionHooks h;
    h.perceive = [this] { return state; };
    h.execute = [this](const PlanStep& step, bool teacher) {
      executed.push_back((teacher ? "teacher: " : "") + to_string(step));
      const std::optional<RelationalState> after = apply(truth, state, *find_action(truth, step.action), step);
      if (!after) return StepOutcome{false, "main, secondary is N, column 4 expects T"};
      state = *after;
      return StepOutcome{true, {}};
    };
    return h;
  }
};

/// put_on_top is the problem's first action: the plan that fails is the one met first.
PlanningProblem put_first() { return test::apples_and_box(); }

TEST(PlanExecution, AFailedStepIsPlannedAroundAndItsPreconditionLearned) {
  ApplesWorld world;
  const PlanExecution run = execute_plans(put_first(), world.hooks(), {});
  EXPECT_TRUE(run.reached) << run.reason;
  // Then the red apple off the box (put on the table or taken down: the same state), and the
  // green one onto it.
  ASSERT_EQ(world.executed.size(), 3u);
  EXPECT_EQ(world.executed[0], "put_on_top(main = apple_green, primary = table, secondary = box)");
  EXPECT_THAT(world.executed[1], ::testing::HasSubstr("(main = apple_red, primary = box, secondary = table)"));
  EXPECT_EQ(world.executed[2], "put_on_top(main = apple_green, primary = table, secondary = box)");
  ASSERT_EQ(run.plans.size(), 2u);
  EXPECT_EQ(run.plans[1].size(), 2u) << "from the same state, not by the same transition";
  ASSERT_EQ(run.learned.size(), 1u);
  EXPECT_EQ(run.learned[0].action, "put_on_top");
  EXPECT_EQ(run.learned[0].literal, (Literal{false, kOtherObject, "secondary"}));
  // Learned from the next success of put_on_top, whichever objects it bound.
  EXPECT_THAT(run.learned[0].from,
              ::testing::StartsWith("put_on_top(main = apple_green, primary = table, secondary = box) failed, "));
}

TEST(PlanExecution, TheTeachersStepIsExecutedAndTheRestPlanned) {
  ApplesWorld world;
  PlanExecutionHooks hooks = world.hooks();
  std::vector<std::string> asked;
  hooks.teacher = [&](const RelationalState&, const std::vector<PlanStep>& applicable, const std::string& why) {
    asked.push_back(why);
    EXPECT_FALSE(applicable.empty());
    return std::optional<PlanStep>(PlanStep{"take_down", {{"main", "apple_red"}, {"primary", "box"}, {"secondary", "table"}}});
  };
  const PlanExecution run = execute_plans(put_first(), hooks, {});
  EXPECT_TRUE(run.reached) << run.reason;
  EXPECT_THAT(asked, ElementsAre("put_on_top(main = apple_green, primary = table, secondary = box) failed"));
  EXPECT_THAT(world.executed, ElementsAre("put_on_top(main = apple_green, primary = table, secondary = box)",
                                          "teacher: take_down(main = apple_red, primary = box, secondary = table)",
                                          "put_on_top(main = apple_green, primary = table, secondary = box)"));
  ASSERT_EQ(run.learned.size(), 1u);
  EXPECT_EQ(run.learned[0].literal, (Literal{false, kOtherObject, "secondary"}));
}

TEST(PlanExecution, WithThePreconditionLearnedThePlanIsRightAtTheFirstTry) {
  ApplesWorld world;
  PlanningProblem p = put_first();
  for (PlannerAction& a : p.actions) a.preconditions.push_back({false, kOtherObject, "secondary"});
  const PlanExecution run = execute_plans(p, world.hooks(), {});
  EXPECT_TRUE(run.reached);
  EXPECT_EQ(world.executed.size(), 2u);
  EXPECT_EQ(run.plans.size(), 1u);
  EXPECT_TRUE(run.learned.empty());
}

TEST(PlanExecution, ItGivesUpAfterTooManyFailuresOrWithoutAPlan) {
  ApplesWorld world;
  PlanExecutionHooks hooks = world.hooks();
  hooks.execute = [](const PlanStep&, bool) { return StepOutcome{false, "the gripper is broken"}; };
  const PlanExecution broken = execute_plans(put_first(), hooks, {6, 2, 20});
  EXPECT_FALSE(broken.reached);
  EXPECT_EQ(broken.steps.size(), 2u);
  EXPECT_EQ(broken.reason, "2 steps failed (at most 2)");

  PlanningProblem unreachable = put_first();
  unreachable.goal = {{true, "box", "apple_green"}, {false, "box", "table"}};
  unreachable.fixed = {"table", "box"};
  const PlanExecution none = execute_plans(unreachable, world.hooks(), {3, 3, 20});
  EXPECT_FALSE(none.reached);
  EXPECT_EQ(none.reason, "no plan of at most 3 actions reaches the goal");
  EXPECT_TRUE(none.steps.empty());
}

TEST(PlanExecution, AGoalThatHoldsNeedsNoStep) {
  ApplesWorld world;
  PlanningProblem p = put_first();
  p.goal = {{true, "apple_red", "box"}};
  const PlanExecution run = execute_plans(p, world.hooks(), {});
  EXPECT_TRUE(run.reached);
  EXPECT_TRUE(world.executed.empty());
}

}  // namespace
}  // namespace lam
