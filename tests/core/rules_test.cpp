#include "lam/core/rules.hpp"

#include <vector>

#include <gtest/gtest.h>

namespace lam {
namespace {

const RuleThresholds kD{};

RelationInput hand_near(double distance, bool grasped, bool contact) {
  RelationInput in;
  in.manip_distance_b = distance;
  in.flags = {grasped, contact};
  return in;
}

TEST(Rules, Rule1TheHandGraspsANearObject) {
  const std::vector<int> r{1, 3};
  EXPECT_EQ(apply_rules(Rel::N, r, hand_near(0.03, true, false), kD), Rel::T);
  EXPECT_EQ(apply_rules(Rel::N, r, hand_near(0.30, true, false), kD), Rel::N);  // grasped, but far away
  EXPECT_EQ(apply_rules(Rel::N, r, hand_near(0.03, false, false), kD), Rel::N);
}

TEST(Rules, Rule3TheHandLetsGo) {
  const std::vector<int> r{1, 3};
  EXPECT_EQ(apply_rules(Rel::T, r, hand_near(0.03, false, false), kD), Rel::N);
  EXPECT_EQ(apply_rules(Rel::T, r, hand_near(0.03, true, false), kD), Rel::T);
}

TEST(Rules, Rules2And4TouchingByContactAlongZ) {
  const std::vector<int> r{2, 4};
  EXPECT_EQ(apply_rules(Rel::N, r, hand_near(0.05, false, true), kD), Rel::T);
  EXPECT_EQ(apply_rules(Rel::N, r, hand_near(0.50, false, true), kD), Rel::N);  // a contact elsewhere
  EXPECT_EQ(apply_rules(Rel::T, r, hand_near(0.05, false, true), kD), Rel::T);
  EXPECT_EQ(apply_rules(Rel::T, r, hand_near(0.05, false, false), kD), Rel::N);
}

RelationInput held_object(double object_distance, double hand_to_other, bool grasped, bool contact) {
  RelationInput in;
  in.manip_a = Rel::T;  // the hand holds O_a
  in.manip_distance_b = hand_to_other;
  in.object_distance = object_distance;
  in.flags = {grasped, contact};
  return in;
}

TEST(Rules, Rule5PlacingAHeldObjectIsFeltAsAContact) {
  const std::vector<int> r{5};
  EXPECT_EQ(apply_rules(Rel::N, r, held_object(0.005, 0.12, true, true), kD), Rel::T);
  EXPECT_EQ(apply_rules(Rel::N, r, held_object(0.005, 0.12, true, false), kD), Rel::N);  // no contact yet
  EXPECT_EQ(apply_rules(Rel::N, r, held_object(0.005, 0.30, true, true), kD), Rel::N);   // hand too far
  RelationInput not_held = held_object(0.005, 0.12, true, true);
  not_held.manip_a = Rel::N;
  EXPECT_EQ(apply_rules(Rel::N, r, not_held, kD), Rel::N);
}

TEST(Rules, Rule6AHeldObjectReachesAnotherWithoutAContact) {
  const std::vector<int> r{6};
  EXPECT_EQ(apply_rules(Rel::N, r, held_object(0.008, 0.15, true, false), kD), Rel::T);
  EXPECT_EQ(apply_rules(Rel::N, r, held_object(0.05, 0.15, true, false), kD), Rel::N);
}

TEST(Rules, Rule7AHeldObjectIsLiftedAway) {
  const std::vector<int> r{7};
  EXPECT_EQ(apply_rules(Rel::T, r, held_object(0.05, 0.15, true, false), kD), Rel::N);
  EXPECT_EQ(apply_rules(Rel::T, r, held_object(0.01, 0.15, true, false), kD), Rel::T);   // still close
  EXPECT_EQ(apply_rules(Rel::T, r, held_object(0.05, 0.05, true, false), kD), Rel::T);   // hand near the other
  EXPECT_EQ(apply_rules(Rel::T, r, held_object(0.05, 0.15, false, false), kD), Rel::T);  // not grasped
}

TEST(Rules, Rules8And9AreVisionAloneWithHysteresis) {
  const std::vector<int> r{8, 9};
  RelationInput in;
  in.object_distance = 0.005;
  EXPECT_EQ(apply_rules(Rel::N, r, in, kD), Rel::T);
  in.object_distance = 0.012;  // between D81 and D91: no change either way
  EXPECT_EQ(apply_rules(Rel::N, r, in, kD), Rel::N);
  EXPECT_EQ(apply_rules(Rel::T, r, in, kD), Rel::T);
  in.object_distance = 0.03;
  EXPECT_EQ(apply_rules(Rel::T, r, in, kD), Rel::N);
}

TEST(Rules, RowsWithoutRulesFallBackToVision) {
  RelationInput in;
  in.object_distance = 0.005;
  EXPECT_EQ(apply_rules(Rel::N, {}, in, kD), Rel::T);
  in.object_distance = 0.1;
  EXPECT_EQ(apply_rules(Rel::T, {}, in, kD), Rel::N);
}

TEST(Rules, ARuleOnlyMovesARelationInItsOwnDirection) {
  // Rule 3 (T→N) never turns N into T, rule 1 (N→T) never turns T into N.
  EXPECT_EQ(apply_rules(Rel::N, std::vector<int>{3}, hand_near(0.03, false, false), kD), Rel::N);
  EXPECT_EQ(apply_rules(Rel::T, std::vector<int>{1}, hand_near(0.03, true, false), kD), Rel::T);
  EXPECT_EQ(apply_rules(Rel::A, std::vector<int>{8}, RelationInput{}, kD), Rel::A);
}

TEST(Rules, RecordedFlagsOfAGraspAndReleaseGiveNTN) {
  // A recorded sequence (thesis Figure 2.5): approach, tactile rises, hold, tactile falls.
  struct Sample { double distance; bool grasped; };
  const std::vector<Sample> recording = {{0.30, false}, {0.12, false}, {0.04, false}, {0.03, true},
                                         {0.03, true},  {0.03, true},  {0.03, false}, {0.10, false}};
  Rel r = Rel::N;
  std::string seen;
  for (const Sample& s : recording) {
    const Rel next = apply_rules(r, std::vector<int>{1, 3}, hand_near(s.distance, s.grasped, false), kD);
    if (next != r || seen.empty()) seen += to_char(next);
    r = next;
  }
  EXPECT_EQ(seen, "NTN");
}

}  // namespace
}  // namespace lam
