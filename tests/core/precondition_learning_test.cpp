// Preconditions learned by comparing where an action failed with where it later succeeded
// (thesis 4.2): Figure 4.5's "no other object on top of the secondary object".

#include "lam/core/precondition_learning.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "fixtures.hpp"

namespace lam {
namespace {

using ::testing::ElementsAre;
using ::testing::UnorderedElementsAre;

const PlanStep kGreenOntoBox{"put_on_top", {{"main", "apple_green"}, {"primary", "table"}, {"secondary", "box"}}};

TEST(PreconditionLearning, TheRedAppleOnTheBoxIsWhatMadePutOnTopFail) {
  const PlanningProblem p = test::apples_and_box();
  RelationalState cleared = p.initial;  // the teacher took the red apple down
  cleared.set("apple_red", "box", false);
  cleared.set("apple_red", "table", true);
  const std::vector<Literal> learned =
      learned_preconditions(p, p.actions[0], {p.initial, kGreenOntoBox}, {cleared, kGreenOntoBox});
  // Not "some other object must touch the table": one success shows what suffices, not what is needed.
  EXPECT_THAT(learned, ElementsAre(Literal{false, kOtherObject, "secondary"}));
}

TEST(PreconditionLearning, StatesAreComparedOverTheRolesNotTheObjects) {
  // It failed putting the green apple on the occupied box, and succeeded putting it on another,
  // empty box of the same scene: the objects differ, the roles say the same.
  PlanningProblem p = test::apples_and_box();
  p.objects.push_back("box2");
  RelationalState other = p.initial;
  other.set("box2", "table", true);
  RelationalState failed_in = other;
  const PlanStep red_onto_box2{"put_on_top", {{"main", "apple_green"}, {"primary", "table"}, {"secondary", "box2"}}};
  const std::vector<Literal> learned =
      learned_preconditions(p, p.actions[0], {failed_in, kGreenOntoBox}, {other, red_onto_box2});
  EXPECT_THAT(learned, ElementsAre(Literal{false, kOtherObject, "secondary"}));
}

TEST(PreconditionLearning, PairsOfRolesAreLearnedBothWaysAndWhatTheActionSaysIsNot) {
  const PlanningProblem p = test::apples_and_box();
  // Failed with the green apple touching the box already and the box off the table; succeeded
  // in the scene as it was, the red apple taken down.
  RelationalState failed_in = p.initial;
  failed_in.set("apple_green", "box", true);
  failed_in.set("box", "table", false);
  RelationalState succeeded_in = p.initial;
  succeeded_in.set("apple_red", "box", false);
  // put_on_top's SEC says both already (main, secondary: N; primary, secondary: T).
  EXPECT_THAT(learned_preconditions(p, p.actions[0], {failed_in, kGreenOntoBox}, {succeeded_in, kGreenOntoBox}),
              ElementsAre(Literal{false, kOtherObject, "secondary"}));
  PlannerAction without = p.actions[0];
  std::erase(without.preconditions, Literal{false, "main", "secondary"});
  std::erase(without.preconditions, Literal{true, "primary", "secondary"});
  EXPECT_THAT(learned_preconditions(p, without, {failed_in, kGreenOntoBox}, {succeeded_in, kGreenOntoBox}),
              UnorderedElementsAre(Literal{false, "main", "secondary"}, Literal{false, kOtherObject, "secondary"},
                                   Literal{true, "primary", "secondary"}));
}

TEST(PreconditionLearning, TheSameStateTeachesNothing) {
  const PlanningProblem p = test::apples_and_box();
  EXPECT_TRUE(learned_preconditions(p, p.actions[0], {p.initial, kGreenOntoBox}, {p.initial, kGreenOntoBox}).empty());
}

}  // namespace
}  // namespace lam
