// The hand's primitives found from its joints and touch (thesis 3.2.3.3).

#include "lam/learning/hand_primitives.hpp"

#include <gtest/gtest.h>

#include "synthetic_recording.hpp"

namespace lam::learning {
namespace {

using testing::Phase;
using testing::SyntheticRecording;

Phase fingers(double q, double tactile, bool grasped) {
  Phase p;
  p.duration = 0.8;
  p.to = {0.5, 0, 0.3};
  p.q = Eigen::VectorXd::Constant(3, q);
  p.tactile = tactile;
  p.grasped = grasped;
  return p;
}

TEST(HandPrimitives, ClosingToATouchIsAGraspOpeningFromOneARelease) {
  SyntheticRecording s({0.5, 0, 0.3}, 3);
  s.wait(0.3)
      .then(fingers(-0.4, 0, false))  // preshape: no touch comes
      .wait(0.5)
      .then(fingers(0.6, 3.0, true))  // grasp: the pads come to touch
      .wait(0.5)
      .then(fingers(-0.4, 0, false))  // release
      .wait(0.5);
  const auto p = find_hand_primitives(s.build());
  ASSERT_EQ(p.size(), 3u);
  EXPECT_EQ(p[0].type, PrimitiveType::hand_preshape);
  EXPECT_EQ(p[1].type, PrimitiveType::hand_grasp);
  EXPECT_EQ(p[2].type, PrimitiveType::hand_release);
  EXPECT_LT(p[0].t_end, p[1].t_start);
}

// Fingers that give a little while they hold (the load swinging as the arm carries it) make no
// primitive: the hand neither takes nor lets go, and a holding hand is not shaped anew.
TEST(HandPrimitives, FingersThatGiveWhileTheyHoldAreNoPrimitive) {
  SyntheticRecording s({0.5, 0, 0.3}, 3);
  Phase give = fingers(0.45, 3.0, true);
  s.wait(0.3).then(fingers(0.6, 3.0, true)).wait(0.5).then(give).wait(0.5).then(fingers(-0.4, 0, false)).wait(0.5);
  const auto p = find_hand_primitives(s.build());
  ASSERT_EQ(p.size(), 2u);
  EXPECT_EQ(p[0].type, PrimitiveType::hand_grasp);
  EXPECT_EQ(p[1].type, PrimitiveType::hand_release);
}

TEST(HandPrimitives, WithoutAGraspFlagThePadsTell) {
  SyntheticRecording s({0.5, 0, 0.3}, 3);
  s.wait(0.3).then(fingers(0.6, 3.0, false)).wait(0.5);
  const auto p = find_hand_primitives(s.build());
  ASSERT_EQ(p.size(), 1u);
  EXPECT_EQ(p[0].type, PrimitiveType::hand_grasp);
}

TEST(HandPrimitives, AStillHandHasNone) {
  SyntheticRecording s({0.5, 0, 0.3}, 3);
  s.wait(2.0);
  EXPECT_TRUE(find_hand_primitives(s.build()).empty());
}

TEST(HandPrimitives, ATwitchOfTheFingersIsNoise) {
  SyntheticRecording s({0.5, 0, 0.3}, 3);
  s.wait(0.3).then(fingers(1.0, 0, false)).wait(0.3).then(fingers(1.05, 0, false)).wait(0.3);
  EXPECT_EQ(find_hand_primitives(s.build()).size(), 1u);
}

}  // namespace
}  // namespace lam::learning
