// The arm's primitives found in a recording (thesis 3.2.3.2).

#include "lam/learning/arm_primitives.hpp"

#include <gtest/gtest.h>

#include "synthetic_recording.hpp"

namespace lam::learning {
namespace {

using testing::Phase;
using testing::SyntheticRecording;

std::vector<LearnedPrimitive> found(SyntheticRecording& s, const std::vector<std::string>& roles = {}) {
  static Recording r;  // the targets point into it
  r = s.build();
  std::vector<TargetObject> targets;
  for (const std::string& name : roles) targets.push_back({name, r.object(name)});
  return find_arm_primitives(r, targets);
}

/// One motion of `translation` metres along x turning `angle` about z, between two rests.
std::vector<LearnedPrimitive> one_motion(double translation, double angle_deg) {
  SyntheticRecording s({0.5, 0, 0.3}, 1);
  Phase p;
  p.to = {0.5 + translation, 0, 0.3};
  p.turn = angle_deg * M_PI / 180;
  s.wait(0.5).then(p).wait(0.5);
  return found(s);
}

TEST(ArmPrimitives, ARotationIsUnder5cmAndOver15Degrees) {
  const auto turn = one_motion(0.049, 16);
  ASSERT_EQ(turn.size(), 1u);
  EXPECT_EQ(turn[0].type, PrimitiveType::arm_rotate);
  EXPECT_NEAR(turn[0].angle, 16 * M_PI / 180, 1e-3);
  EXPECT_NEAR(turn[0].axis.z(), 1.0, 1e-6);

  const auto far = one_motion(0.052, 16);
  ASSERT_EQ(far.size(), 1u);
  EXPECT_EQ(far[0].type, PrimitiveType::arm_move);
  const auto little = one_motion(0.03, 14);
  ASSERT_EQ(little.size(), 1u);
  EXPECT_EQ(little[0].type, PrimitiveType::arm_move);
}

TEST(ArmPrimitives, SmallMotionsAreNoise) { EXPECT_TRUE(one_motion(0.01, 5).empty()); }

TEST(ArmPrimitives, AReachAboveAnObjectAndDownToItAreTwoMovesToItWithTheirOffsets) {
  SyntheticRecording s({0.4, 0.2, 0.4}, 1);
  s.object("main", {0.6, -0.1, 0.05});
  s.object("secondary", {0.3, -0.3, 0.05});
  Phase above;
  above.to = {0.6, -0.1, 0.15};
  above.duration = 1.5;
  Phase down;
  down.to = {0.6, -0.1, 0.06};
  s.wait(0.3).then(above).then(down).wait(0.5);
  const auto p = found(s, {"main", "secondary"});
  ASSERT_EQ(p.size(), 2u);
  EXPECT_EQ(p[0].kind(), "arm_move(main)");
  EXPECT_EQ(p[1].kind(), "arm_move(main)");
  EXPECT_NEAR(p[0].offset.z(), 0.10, 0.01);
  EXPECT_NEAR(p[1].offset.z(), 0.01, 0.01);
  EXPECT_NEAR(p[0].offset.head<2>().norm(), 0.0, 0.005);
}

TEST(ArmPrimitives, WhatTheHandCarriesIsATargetWhereItWasAndTheOffsetIsTheToolCentrePoints) {
  SyntheticRecording s({0.6, -0.1, 0.06}, 1);
  s.object("main", {0.6, -0.1, 0.05});
  s.object("secondary", {0.3, -0.3, 0.02});
  s.relation("hand", "main", Rel::T);
  Phase lift;
  lift.to = {0.6, -0.1, 0.21};
  lift.carried = {"main"};
  Phase over;
  over.to = {0.3, -0.3, 0.21};
  over.duration = 2;
  over.carried = {"main"};
  s.wait(0.3).then(lift).then(over).wait(0.5);
  const auto p = found(s, {"main", "secondary"});
  ASSERT_EQ(p.size(), 2u);
  EXPECT_EQ(p[0].kind(), "arm_move(main)");
  EXPECT_TRUE(p[0].initial);
  EXPECT_NEAR(p[0].offset.z(), 0.16, 0.005);  // the hand, 1 cm over main's centre, rose 15 cm
  EXPECT_EQ(p[1].kind(), "arm_move(secondary)");
  EXPECT_FALSE(p[1].initial);
  EXPECT_NEAR(p[1].offset.z(), 0.19, 0.005);  // the hand 19 cm over the secondary's centre
}

/// Main, 10 cm tall, taken off the table, carried over a place on a large board whose centre is
/// 55 cm from it, put down there and let go.
SyntheticRecording taken_to_the_board(bool tops) {
  SyntheticRecording s({0.6, -0.1, 0.06}, 1);
  s.object("main", {0.6, -0.1, 0.05});
  s.object("primary", {0.5, 0.0, -0.02});
  s.object("secondary", {0.2, 0.2, 0.01});
  if (tops) {
    s.top("main", 0.05);
    s.top("primary", 0.02);
    s.top("secondary", 0.01);
  }
  s.relation("hand", "main", Rel::T);
  s.relation("main", "primary", Rel::T);
  s.relation("main", "secondary", Rel::N);
  Phase hold;  // the fingers close where the hand is
  hold.to = {0.6, -0.1, 0.06};
  hold.duration = 0.3;
  hold.grasped = true;
  hold.touch_at = 0.0;
  Phase lift;
  lift.to = {0.6, -0.1, 0.21};
  lift.carried = {"main"};
  lift.grasped = true;
  lift.touch_at = 0.0;
  lift.relations = {{"main|primary", Rel::N}};
  Phase over = lift;
  over.to = {0.4, -0.3, 0.21};
  over.duration = 2;
  over.relations = {};
  Phase down = over;
  down.to = {0.4, -0.3, 0.07};
  down.relations = {{"main|secondary", Rel::T}};
  Phase release;
  release.to = down.to;
  release.duration = 0.5;
  release.relations = {{"hand|main", Rel::N}};
  s.wait(0.3).then(hold).then(lift).then(over).then(down).then(release).wait(0.5);
  return s;
}

TEST(ArmPrimitives, ALiftOffATargetIsThatTargetsOverWhereTheLiftedOneWas) {
  SyntheticRecording s = taken_to_the_board(true);
  const auto p = found(s, {"main", "primary", "secondary"});
  ASSERT_EQ(p.size(), 3u);
  EXPECT_EQ(p[0].kind(), "arm_move(primary)");
  EXPECT_EQ(p[0].over, "main");
  EXPECT_FALSE(p[0].initial);
  EXPECT_NEAR(p[0].offset.z(), 0.21, 0.005);  // from the primary's top, at 0, under main
  EXPECT_NEAR(p[0].offset.head<2>().norm(), 0.0, 0.005);
  EXPECT_EQ(p[0].call().find("arm_move(primary, from = over(main), aim = tcp"), 0u) << p[0].call();
  // Over the place it is put down at: the board's, though its centre is far.
  EXPECT_EQ(p[1].kind(), "arm_move(secondary)");
  EXPECT_NEAR((p[1].offset - Eigen::Vector3d(0.2, -0.5, 0.2)).norm(), 0.0, 0.005);  // still from its centre
  EXPECT_EQ(p[2].kind(), "arm_move(secondary)");
}

TEST(ArmPrimitives, WithoutTheObjectsTopsALiftIsOfWhatItLifts) {
  SyntheticRecording s = taken_to_the_board(false);
  const auto p = found(s, {"main", "primary", "secondary"});
  ASSERT_EQ(p.size(), 3u);
  EXPECT_EQ(p[0].kind(), "arm_move(main)");
  EXPECT_TRUE(p[0].initial);
  EXPECT_TRUE(p[0].over.empty());
}

TEST(ArmPrimitives, AKnifeLiftedOutOfItsCutIsAMoveOfWhatItCut) {
  // The knife, taken up from the table before, stands in the cucumber's cut, its centre under
  // the cucumber's top, and is lifted 10 cm out of it.
  SyntheticRecording s({0.58, 0.17, 0.07}, 1);
  s.object("tool", {0.3, -0.3, 0.01});  // seen first where it lay, far from here
  s.wait(0.1);
  s.object("tool", {0.58, 0.1, 0.04});
  s.object("main", {0.51, 0.09, 0.04});
  s.top("tool", 0.01);
  s.top("main", 0.02);
  s.relation("hand", "tool", Rel::T);
  s.relation("tool", "main", Rel::T);
  Phase lift;
  lift.to = {0.58, 0.17, 0.17};
  lift.carried = {"tool"};
  lift.grasped = true;
  lift.touch_at = 0.0;
  lift.relations = {{"tool|main", Rel::N}};
  Phase holding;  // the grasp felt from the start
  holding.to = {0.58, 0.17, 0.07};
  holding.grasped = true;
  holding.touch_at = 0.0;
  holding.duration = 0.3;
  s.then(holding).then(lift).wait(0.5);
  const auto p = found(s, {"tool", "main"});
  ASSERT_EQ(p.size(), 1u);
  EXPECT_EQ(p[0].kind(), "arm_move(main)");
  // From the cucumber's centre: an action aims by where things were at its start, and the knife
  // was not here then.
  EXPECT_TRUE(p[0].over.empty());
  EXPECT_NEAR((p[0].offset - Eigen::Vector3d(0.07, 0.08, 0.13)).norm(), 0.0, 0.005);
}

TEST(ArmPrimitives, APushIsAMoveOfWhatItPushesFromWhereItWas) {
  // The hand on top of an apple, 6 cm over its centre, pushes it 5 cm away from the box behind.
  SyntheticRecording s({0.5, 0.1, 0.1}, 1);
  s.object("main", {0.5, 0.09, 0.04});
  s.object("primary", {0.5, 0.0, 0.04});
  s.relation("hand", "main", Rel::T);
  Phase push;
  push.to = {0.5, 0.15, 0.1};
  push.carried = {"main"};
  s.wait(0.3).then(push).wait(0.5);
  const auto p = found(s, {"main", "primary"});
  ASSERT_EQ(p.size(), 1u);
  EXPECT_EQ(p[0].kind(), "arm_move(main)");
  EXPECT_TRUE(p[0].initial);
  EXPECT_NEAR((p[0].offset - Eigen::Vector3d(0, 0.06, 0.06)).norm(), 0.0, 0.005);
}

TEST(ArmPrimitives, AMotionThatEndsNearNoObjectIsFree) {
  SyntheticRecording s({0.4, 0.2, 0.2}, 1);
  s.object("main", {0.6, -0.3, 0.05});
  Phase away;
  away.to = {0.1, 0.5, 0.6};
  s.wait(0.3).then(away).wait(0.3);
  const auto p = found(s, {"main"});
  ASSERT_EQ(p.size(), 1u);
  EXPECT_EQ(p[0].kind(), "arm_move(free)");
}

TEST(ArmPrimitives, GoingBackAndForthIsOnePeriodicMotionWithItsAmplitudeAndFrequency) {
  SyntheticRecording s({0.5, 0, 0.3}, 1);
  s.wait(0.5).oscillate({0, 0, 0.04}, 12.0, 3.0).wait(0.5);
  const auto p = found(s);
  ASSERT_EQ(p.size(), 1u);
  EXPECT_EQ(p[0].type, PrimitiveType::arm_move_periodic);
  EXPECT_NEAR(p[0].omega, 12.0, 1.0);
  EXPECT_NEAR(p[0].amplitude.z(), 0.04, 0.008);
  EXPECT_NEAR(p[0].t_end - p[0].t_start, 3.0, 0.4);
}

TEST(ArmPrimitives, GoingRoundIsOnePeriodicMotionWithBothAmplitudes) {
  // A stir: a 5 cm by 3 cm ellipse at 1 rad/s, twice round (the library's stir, thesis eq. 2.10).
  SyntheticRecording s({0.5, 0, 0.3}, 1);
  s.wait(0.5).oscillate({0, -0.05, 0}, 1.0, 12.6, {0.03, 0, 0}).wait(0.5);
  const auto p = found(s);
  ASSERT_EQ(p.size(), 1u);
  EXPECT_EQ(p[0].type, PrimitiveType::arm_move_periodic);
  EXPECT_NEAR(p[0].omega, 1.0, 0.05);
  EXPECT_NEAR(p[0].amplitude.y(), -0.05, 0.005);
  EXPECT_NEAR(p[0].cosine.x(), 0.03, 0.005);
  EXPECT_NEAR(p[0].t_end - p[0].t_start, 12.6, 1.0);
}

TEST(ArmPrimitives, AReachAndTheCorrectionOfItsOvershootAreNoPeriodicMotion) {
  SyntheticRecording s({0.5, 0, 0.3}, 1);
  Phase reach, back;
  reach.to = {0.5, 0.3, 0.3};  // 4 cm past the goal at 0.26 m …
  back.to = {0.5, 0.26, 0.3};  // … and back
  back.duration = 0.4;
  s.wait(0.5).then(reach).then(back).wait(0.5);
  const auto p = found(s);
  ASSERT_EQ(p.size(), 2u);
  EXPECT_EQ(p[0].type, PrimitiveType::arm_move);
  EXPECT_EQ(p[1].type, PrimitiveType::arm_move);
}

// A knife pressed through a cucumber meets the board after two or three strokes: two strokes,
// each pressed down into what the hand touches, are a saw (an arm_exert, then the strokes). A
// push pressed along the table and the hand's withdrawal from it are not.
TEST(ArmPrimitives, TwoStrokesEachPressedAreASawAPushAndItsWithdrawalAreNot) {
  auto two_strokes = [](bool back_pressed) {
    SyntheticRecording s({0.5, 0, 0.1}, 1);
    s.object("main", {0.5, 0.0, 0.05});
    s.relation("hand", "main", Rel::T);
    Phase forward, back;
    forward.to = {0.5, 0.03, 0.1};
    forward.force = {0, 0, 8};  // the table pushes back up
    back.to = {0.5, 0.0, 0.1};
    back.force = back_pressed ? Eigen::Vector3d(0, 0, 8) : Eigen::Vector3d::Zero();
    s.wait(0.5).then(forward);
    if (!back_pressed) s.relation("hand", "main", Rel::N);  // the hand leaves what it pushed
    s.then(back).wait(0.5);
    return found(s, {"main"});
  };
  const auto saw = two_strokes(true);
  ASSERT_EQ(saw.size(), 2u);
  EXPECT_EQ(saw[0].type, PrimitiveType::arm_exert);
  EXPECT_NEAR(saw[0].force.z(), -8.0, 1e-9);
  EXPECT_EQ(saw[1].type, PrimitiveType::arm_move_periodic);
  const auto push = two_strokes(false);
  for (const LearnedPrimitive& p : push) EXPECT_NE(p.type, PrimitiveType::arm_move_periodic);
  EXPECT_EQ(push.back().type, PrimitiveType::arm_move);
}

TEST(ArmPrimitives, ACornerOrTwoIsNoPeriodicMotion) {
  // Up, across, down, back: each stroke turned from the last, but not once round and a half.
  SyntheticRecording s({0.5, 0, 0.3}, 1);
  Phase up, across, down, back;
  up.to = {0.5, 0, 0.45};
  across.to = {0.5, 0.2, 0.45};
  down.to = {0.5, 0.2, 0.3};
  back.to = {0.5, 0, 0.3};
  s.wait(0.5).then(up).then(across).then(down).then(back).wait(0.5);
  const auto p = found(s);
  ASSERT_EQ(p.size(), 4u);
  for (const LearnedPrimitive& m : p) EXPECT_EQ(m.type, PrimitiveType::arm_move);
}

}  // namespace
}  // namespace lam::learning
