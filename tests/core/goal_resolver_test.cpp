// The goal resolver behind arm_move (thesis eq. 2.1, P_goal = P_obj · T_off; docs/dsl.md): the
// target's frame plus the offset, what the hand holds put there by the point asked for, and the
// hand's turns about the vertical.

#include "lam/core/goal_resolver.hpp"

#include <cmath>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

namespace lam {
namespace {

constexpr double kEps = 1e-9;

PerceivedObject box_at(const std::string& name, Eigen::Vector3d at, double half_height) {
  PerceivedObject o;
  o.name = name;
  o.position = at;
  o.top = at.z() + half_height;
  o.bottom = at.z() - half_height;
  o.extent = Eigen::Vector3d(0.05, 0.05, half_height);
  return o;
}

/// The hand 40 cm over the origin, pointing down, its x axis along the world's −x.
motion::Pose hand_down() {
  return {Eigen::Vector3d(0.4, 0.0, 0.4), Eigen::Quaterniond(Eigen::AngleAxisd(M_PI, Eigen::Vector3d::UnitY()))};
}

GoalRequest at_object(const PerceivedObject& o) {
  GoalRequest r;
  r.target = GoalRequest::Target::object;
  r.target_name = "main";
  r.object = o;
  r.object_now = o;
  r.hand = hand_down();
  return r;
}

TEST(GoalResolver, TheFramePlusTheOffsetInWorldOrOwnAxes) {
  PerceivedObject knife = box_at("knife1", {0.5, 0.1, 0.006}, 0.006);
  knife.yaw = M_PI / 2;  // lying along y
  GoalRequest r = at_object(knife);
  r.from = "top";
  r.offset = {0.02, 0.0, 0.05};
  EXPECT_TRUE(r.offset.isApprox(resolve_goal(r).pose.position - Eigen::Vector3d(0.5, 0.1, 0.012), kEps));
  r.axes = GoalRequest::Axes::own;  // 2 cm along the knife is +y
  EXPECT_TRUE(resolve_goal(r).pose.position.isApprox(Eigen::Vector3d(0.5, 0.12, 0.062), kEps));
  // The class's frame: 7 cm behind the middle, along the knife.
  r.declared = DeclaredFrame{"grip", {-0.07, 0.0, 0.0}};
  r.from = "grip";
  r.axes = GoalRequest::Axes::world;
  r.offset = {0.0, 0.0, 0.08};
  EXPECT_TRUE(resolve_goal(r).pose.position.isApprox(Eigen::Vector3d(0.5, 0.03, 0.086), kEps));
}

TEST(GoalResolver, AnOffsetInTheHandsAxesGoesAlongItsApproachAsItWillBeAtTheGoal) {
  // The hand tipped to approach level along +y (a grasp from the side), 14 cm back along it.
  GoalRequest r = at_object(box_at("cup1", {0.5, 0.0, 0.045}, 0.045));
  r.hand.orientation = Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitX()) * hand_down().orientation;
  ASSERT_TRUE((r.hand.orientation * Eigen::Vector3d::UnitZ()).isApprox(Eigen::Vector3d::UnitY(), 1e-12));
  r.axes = GoalRequest::Axes::hand;
  r.offset = {0.0, 0.0, -0.14};
  EXPECT_TRUE(resolve_goal(r).pose.position.isApprox(Eigen::Vector3d(0.5, -0.14, 0.045), kEps)) << resolve_goal(r).pose.position.transpose();
  // Turned by a heading first, the offset follows the turned hand.
  r.heading = M_PI / 2;
  const motion::Pose turned = resolve_goal(r).pose;
  EXPECT_TRUE(turned.position.isApprox(Eigen::Vector3d(0.5, 0.0, 0.045) + turned.orientation * r.offset, kEps));
  EXPECT_FALSE(turned.position.isApprox(Eigen::Vector3d(0.5, -0.14, 0.045), 1e-3)) << "the heading moved it";
  // Along a line to another object too, it would be said twice which way the offset goes.
  r.toward = box_at("bowl1", {0.6, 0.2, 0.035}, 0.035);
  EXPECT_EQ(resolve_goal(r).error, "arm_move(main): axes = hand and toward both say which way the offset goes: give one");
}

TEST(GoalResolver, APreshapeWhoseFingersMeetOffTheHandsAxisPutsWhereTheyMeetOnTheTarget) {
  GoalRequest r = at_object(box_at("pipette1", {0.5, 0.0, 0.07}, 0.07));
  const Eigen::Vector3d tcp_goal = resolve_goal(r).pose.position;
  // The fingers meet 1.9 cm along the hand's −y (the world's y, the hand pointing down).
  r.grasp_centre = Eigen::Vector3d(0.0, -0.019, 0.0);
  const motion::Pose goal = resolve_goal(r).pose;
  EXPECT_TRUE(goal.position.isApprox(tcp_goal + Eigen::Vector3d(0.0, 0.019, 0.0), kEps)) << goal.position.transpose();
  EXPECT_TRUE((goal.position + goal.orientation * *r.grasp_centre).isApprox(tcp_goal, kEps)) << "where they meet is there";
}

TEST(GoalResolver, AHandShapedToStrikePutsItsLeadingPointWhereTheGraspCentreWouldGo) {
  GoalRequest r = at_object(box_at("box1", {0.5, 0.0, 0.05}, 0.05));
  r.from = "top";
  r.offset = {0.0, 0.0, 0.08};
  const Eigen::Vector3d centre_goal = resolve_goal(r).pose.position;
  // A fingertip 3.5 cm past the grasp centre and 4 cm off its axis along the hand's x, which
  // points along the world's −x: the grasp centre goes 3.5 cm higher and 4 cm towards +x.
  r.fingers_lead = Eigen::Vector3d(0.04, 0.0, 0.035);
  const motion::Pose goal = resolve_goal(r).pose;
  EXPECT_TRUE(goal.position.isApprox(centre_goal + Eigen::Vector3d(0.04, 0.0, 0.035), kEps)) << goal.position.transpose();
  EXPECT_TRUE((goal.position + goal.orientation * *r.fingers_lead).isApprox(centre_goal, kEps)) << "the fingertip is there";
}

TEST(GoalResolver, ATallObjectTakenFromAboveGoesInBetweenTheFingersUntilItMeetsThePalm) {
  // A 22 cm bottle, a palm 4.5 cm behind the grasp centre: the centre goes 4 cm under its top,
  // and the pre-grasp point 10 cm over that, clear of it.
  GoalRequest r = at_object(box_at("bottle1", {0.5, 0.0, 0.11}, 0.11));
  r.palm_depth = 0.045;
  EXPECT_NEAR(resolve_goal(r).pose.position.z(), 0.22 - 0.045 + 0.005, kEps);
  r.offset = {0.0, 0.0, 0.10};
  EXPECT_NEAR(resolve_goal(r).pose.position.z(), 0.28, kEps);
  // A cube lower than twice that is taken at its middle as before.
  r = at_object(box_at("cube1", {0.5, 0.0, 0.03}, 0.03));
  r.palm_depth = 0.045;
  EXPECT_NEAR(resolve_goal(r).pose.position.z(), 0.03, kEps);
  // From the side the palm does not meet the top.
  r = at_object(box_at("bottle1", {0.5, 0.0, 0.11}, 0.11));
  r.palm_depth = 0.045;
  r.hand.orientation = Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitX()) * hand_down().orientation;
  EXPECT_NEAR(resolve_goal(r).pose.position.z(), 0.11, kEps);
}

TEST(GoalResolver, AimingTheToolCentrePointPutsItExactlyAtTheOffsetWhateverTheHand) {
  GoalRequest r = at_object(box_at("box1", {0.5, 0.0, 0.02}, 0.02));
  r.offset = {0.0, 0.0, 0.016};
  r.grasp_height = 0.035;                             // would lift the grasp centre to 3.5 cm
  r.fingers_lead = Eigen::Vector3d(0.04, 0.0, 0.035);  // would put a fingertip there instead
  r.fingers_deeper = 0.01;
  r.aim_tcp = true;
  EXPECT_TRUE(resolve_goal(r).pose.position.isApprox(Eigen::Vector3d(0.5, 0.0, 0.036), kEps))
      << resolve_goal(r).pose.position.transpose();
  r.aim_tcp = false;
  EXPECT_FALSE(resolve_goal(r).pose.position.isApprox(Eigen::Vector3d(0.5, 0.0, 0.036), 1e-3));
  // Holding a cup 3 cm below the hand, the hand's point still goes there, not the cup's centre.
  r.fingers_lead.reset();
  PerceivedObject cup = box_at("cup1", r.hand.position - Eigen::Vector3d(0, 0, 0.03), 0.04);
  r.in_hand = PrimitiveContext::Held{Role::secondary, cup, r.hand.orientation};
  r.aim_tcp = true;
  EXPECT_TRUE(resolve_goal(r).pose.position.isApprox(Eigen::Vector3d(0.5, 0.0, 0.036), kEps));
}

TEST(GoalResolver, AFrameTheTargetLacksIsAnErrorNamingItsFrames) {
  GoalRequest r = at_object(box_at("box1", {0.5, 0.0, 0.05}, 0.05));
  r.from = "grip";
  EXPECT_THAT(resolve_goal(r).error, ::testing::HasSubstr("arm_move(main): box1 has no frame 'grip'; its frames are center, top, bottom, rest"));
  r.from = "handle";  // the older meaning: no handle, its centre
  EXPECT_TRUE(resolve_goal(r).error.empty());
  EXPECT_TRUE(resolve_goal(r).pose.position.isApprox(Eigen::Vector3d(0.5, 0.0, 0.05), kEps));
}

TEST(GoalResolver, WhatTheHandHoldsGoesThereByThePointAsked) {
  // A cup held 3 cm below the hand; its centre is 4 cm over its bottom.
  GoalRequest r = at_object(box_at("board1", {0.6, 0.2, 0.01}, 0.01));
  PerceivedObject cup = box_at("cup1", r.hand.position - Eigen::Vector3d(0, 0, 0.03), 0.04);
  r.in_hand = PrimitiveContext::Held{Role::main, cup, r.hand.orientation};
  r.from = "top";  // its bottom onto the board's top: its centre 4 cm over it, the hand 3 cm more
  EXPECT_TRUE(resolve_goal(r).pose.position.isApprox(Eigen::Vector3d(0.6, 0.2, 0.02 + 0.04 + 0.03), kEps));
  r.held_point = "center";  // its centre onto the board's top instead
  EXPECT_TRUE(resolve_goal(r).pose.position.isApprox(Eigen::Vector3d(0.6, 0.2, 0.02 + 0.03), kEps));
}

TEST(GoalResolver, WhatFitsThroughAVesselsOpeningRestsOnItsFloor) {
  // A bucket 12 cm tall, its floor 5 mm up, its opening 8.5 cm across from the middle.
  PerceivedObject bucket = box_at("bucket1", {0.5, 0.1, 0.06}, 0.06);
  bucket.extent = {0.09, 0.09, 0.06};
  bucket.floor = 0.005;
  bucket.opening = 0.085;
  GoalRequest r = at_object(bucket);
  PerceivedObject orange = box_at("orange1", r.hand.position - Eigen::Vector3d(0, 0, 0.03), 0.04);
  orange.extent = {0.04, 0.04, 0.04};
  r.in_hand = PrimitiveContext::Held{Role::main, orange, r.hand.orientation};
  r.from = "rest";  // the orange's bottom onto the floor: its centre 4 cm over it, the hand 3 cm more
  EXPECT_TRUE(resolve_goal(r).pose.position.isApprox(Eigen::Vector3d(0.5, 0.1, 0.005 + 0.04 + 0.03), kEps));
  r.from = "top";  // the rim
  EXPECT_TRUE(resolve_goal(r).pose.position.isApprox(Eigen::Vector3d(0.5, 0.1, 0.12 + 0.04 + 0.03), kEps));
  // What does not fit through the opening rests on the rim; so does anything on a flat object.
  r.from = "rest";
  r.in_hand->now.extent = {0.07, 0.07, 0.04};
  EXPECT_TRUE(resolve_goal(r).pose.position.isApprox(Eigen::Vector3d(0.5, 0.1, 0.12 + 0.04 + 0.03), kEps));
  GoalRequest flat = at_object(box_at("board1", {0.6, 0.2, 0.01}, 0.01));
  flat.in_hand = r.in_hand;
  flat.from = "rest";
  EXPECT_TRUE(resolve_goal(flat).pose.position.isApprox(Eigen::Vector3d(0.6, 0.2, 0.02 + 0.04 + 0.03), kEps));
}

TEST(GoalResolver, OverAndAwayFromPlaceTheGoalByTwoObjects) {
  GoalRequest r = at_object(box_at("box1", {0.5, 0.0, 0.05}, 0.05));
  r.over = box_at("apple1", {0.4, 0.2, 0.04}, 0.04);  // x, y from it, z from box1's top
  r.offset = {0.0, 0.0, 0.15};
  EXPECT_TRUE(resolve_goal(r).pose.position.isApprox(Eigen::Vector3d(0.4, 0.2, 0.25), kEps));
  // Over another object onto the target's top, what the hand holds goes there by its bottom, as
  // without `over`: a cup held 3 cm below the hand, its centre 4 cm over its bottom.
  PerceivedObject cup = box_at("cup1", r.hand.position - Eigen::Vector3d(0, 0, 0.03), 0.04);
  r.in_hand = PrimitiveContext::Held{Role::main, cup, r.hand.orientation};
  r.from = "top";
  r.offset = {0.0, 0.0, -0.01};
  EXPECT_TRUE(resolve_goal(r).pose.position.isApprox(Eigen::Vector3d(0.4, 0.2, 0.10 - 0.01 + 0.04 + 0.03), kEps));
  GoalRequest push = at_object(box_at("apple1", {0.5, 0.1, 0.04}, 0.04));
  push.away_from = box_at("box1", {0.5, 0.0, 0.05}, 0.05);  // x from box1 to the apple: +y
  push.offset = {0.1, 0.0, 0.0};
  EXPECT_TRUE(resolve_goal(push).pose.position.isApprox(Eigen::Vector3d(0.5, 0.2, 0.04), kEps));
}

TEST(GoalResolver, ALineBetweenTwoObjectsGivesTheOffsetsAndTheHeadingsAxes) {
  // axes = line(primary, main): x from box1 to the apple (+y), y to its left (−x), z up — the
  // older away_from = primary gives the same place.
  const PerceivedObject box = box_at("box1", {0.5, 0.0, 0.05}, 0.05);
  GoalRequest r = at_object(box_at("apple1", {0.5, 0.1, 0.04}, 0.04));
  r.axes = GoalRequest::Axes::line;
  r.line = GoalRequest::Line{box.position, r.object->position, "line(primary, main)"};
  r.offset = {0.1, 0.02, 0.03};
  EXPECT_TRUE(resolve_goal(r).pose.position.isApprox(Eigen::Vector3d(0.48, 0.2, 0.07), kEps));
  GoalRequest older = at_object(*r.object);
  older.away_from = box;
  older.offset = r.offset;
  EXPECT_TRUE(resolve_goal(older).pose.position.isApprox(resolve_goal(r).pose.position, kEps));
  // A heading is from the line's x: 0 points the hand's x axis from box1 to the apple.
  r.heading = 0.0;
  EXPECT_NEAR(heading_of(resolve_goal(r).pose.orientation, Eigen::Vector3d::UnitX()), M_PI / 2, 1e-9);
  // From the robot's base, as the older bearing: the same heading.
  GoalRequest bearing = at_object(*r.object);
  bearing.heading = 0.0;
  bearing.bearing = box_at("bowl1", {0.0, 0.5, 0.04}, 0.04);
  r.line = GoalRequest::Line{Eigen::Vector3d::Zero(), bearing.bearing->position, "line(base, secondary)"};
  EXPECT_NEAR(heading_of(resolve_goal(r).pose.orientation, Eigen::Vector3d::UnitX()),
              heading_of(resolve_goal(bearing).pose.orientation, Eigen::Vector3d::UnitX()), 1e-12);
  // A line of no length has no direction; with toward beside it, the offset's way is said twice.
  r.line = GoalRequest::Line{box.position, box.position + Eigen::Vector3d(0, 0, 0.1), "line(primary, main)"};
  EXPECT_EQ(resolve_goal(r).error, "arm_move(main): axes = line(primary, main) has no direction: the two are at the same place");
  r.line->to = r.object->position;
  r.toward = box;
  EXPECT_EQ(resolve_goal(r).error, "arm_move(main): axes = line(primary, main) and toward both say which way the offset goes: give one");
}

TEST(GoalResolver, AHeadingGivenWinsOverTheTurnToAnElongatedTarget) {
  PerceivedObject cucumber = box_at("cucumber1", {0.5, 0.0, 0.02}, 0.02);
  cucumber.yaw = 0.4;
  GoalRequest r = at_object(cucumber);
  r.heading = 1.2;
  EXPECT_NEAR(heading_of(resolve_goal(r).pose.orientation, Eigen::Vector3d::UnitX()), 1.2, 1e-9);
  // In the target's own axes, from the cucumber's major axis.
  r.axes = GoalRequest::Axes::own;
  EXPECT_NEAR(heading_of(resolve_goal(r).pose.orientation, Eigen::Vector3d::UnitX()), 1.6, 1e-9);
}

TEST(GoalResolver, BringGoesRoundAnObjectInTheWay) {
  // An apple brought along +y to a cube 30 cm away, a 12 cm box halfway: the apple's centre goes
  // beside the box with 3 cm between them (4 + 6 + 3 cm from the box's centre), the shorter way
  // round (the side the apple is on) — first level with the box's near side before the apple reaches it (y 0.05),
  // then until the apple is past its far side (y 0.25) — and then on to the cube until they meet.
  GoalRequest r = at_object(box_at("cube1", {0.52, 0.3, 0.025}, 0.025));
  r.object->extent = {0.025, 0.025, 0.025};
  r.target_name = "secondary";
  r.bring = box_at("apple1", {0.52, 0.0, 0.04}, 0.04);
  r.bring->extent = {0.04, 0.04, 0.04};
  PerceivedObject box = box_at("box1", {0.5, 0.15, 0.05}, 0.05);
  box.extent = {0.06, 0.06, 0.05};
  r.in_the_way = {box};
  const ResolvedGoal g = resolve_goal(r);
  ASSERT_EQ(g.error, "");
  ASSERT_EQ(g.via.size(), 2u);
  EXPECT_TRUE(g.via[0].isApprox(Eigen::Vector3d(0.5 + 0.13, 0.05, 0.04), kEps)) << g.via[0].transpose();
  EXPECT_TRUE(g.via[1].isApprox(Eigen::Vector3d(0.5 + 0.13, 0.25, 0.04), kEps)) << g.via[1].transpose();
  const Eigen::Vector3d to_cube = Eigen::Vector3d(0.52, 0.3, 0.0) - Eigen::Vector3d(0.63, 0.25, 0.0);
  const Eigen::Vector3d dir = to_cube.normalized();
  const double reach = std::abs(dir.x()) + std::abs(dir.y());  // a box's half widths along dir, per metre of them
  const Eigen::Vector3d meet = Eigen::Vector3d(0.63, 0.25, 0.04) + dir * (to_cube.norm() - 0.04 * reach - 0.025 * reach);
  EXPECT_TRUE(g.pose.position.isApprox(meet, kEps)) << g.pose.position.transpose();
  // Not through the ring round the robot's base where the arm does not reach down to the table:
  // a base 37 cm from the shorter way (at x 1.0) and 40 cm of ring send it round the other side.
  r.base = {1.0, 0.15, 0.0};
  r.inner_reach = 0.4;
  EXPECT_NEAR(resolve_goal(r).via.at(0).x(), 0.5 - 0.13, kEps);
  r.base = Eigen::Vector3d::Zero();
  r.inner_reach = 0.0;
  // A palm 10 cm out from the grasp axis, 4.5 cm over the grasp centre: at 8.5 cm it passes
  // lower than the 10 cm box's top, so the apple goes 10 + 6 + 3 cm from the box's centre; over a
  // box lower than that, by the apple's width as before.
  r.palm_depth = 0.045;
  r.palm_out = 0.10;
  EXPECT_NEAR(resolve_goal(r).via.at(0).x(), 0.5 + 0.19, kEps);
  r.in_the_way.front().top = 0.08;
  EXPECT_NEAR(resolve_goal(r).via.at(0).x(), 0.5 + 0.13, kEps);
  r.in_the_way.front().top = 0.10;
  r.palm_depth.reset();
  r.palm_out = 0.0;
  // The box on the other side of the line: round the other side.
  r.in_the_way.front().position.x() = 0.54;
  EXPECT_NEAR(resolve_goal(r).via.at(0).x(), 0.54 - 0.13, kEps);
  // Beside the way with room to pass, behind the apple, beside it (its near side not ahead), or
  // beyond the cube: the straight way.
  for (const Eigen::Vector3d& at : {Eigen::Vector3d(0.66, 0.15, 0.05), Eigen::Vector3d(0.52, -0.15, 0.05),
                                   Eigen::Vector3d(0.38, 0.05, 0.05), Eigen::Vector3d(0.52, 0.45, 0.05)}) {
    r.in_the_way.front().position = at;
    EXPECT_TRUE(resolve_goal(r).via.empty()) << at.transpose();
  }
}

TEST(GoalResolver, BringMovesTheHandUntilWhatItBringsMeetsTheTarget) {
  // An apple (a 4 cm box to vision) pushed to a cube 30 cm away along +y: their boxes meet after
  // 30 − 4 − 5 = 21 cm; the hand aims at the apple's frame (`from`: its centre, or its top) moved
  // that far, wherever the hand was.
  GoalRequest r = at_object(box_at("cube1", {0.5, 0.3, 0.05}, 0.05));
  r.target_name = "secondary";
  r.hand.position = {0.5, -0.03, 0.10};
  r.bring = box_at("apple1", {0.5, 0.0, 0.04}, 0.04);
  r.bring->extent = {0.04, 0.04, 0.04};
  r.object->yaw = 0.7;  // an elongated target does not turn the hand that brings something to it
  const ResolvedGoal g = resolve_goal(r);
  ASSERT_EQ(g.error, "");
  EXPECT_TRUE(g.pose.position.isApprox(Eigen::Vector3d(0.5, 0.21, 0.04), kEps));
  EXPECT_TRUE(g.pose.orientation.isApprox(r.hand.orientation, kEps));
  r.from = "top";
  EXPECT_TRUE(resolve_goal(r).pose.position.isApprox(Eigen::Vector3d(0.5, 0.21, 0.08), kEps));
  // The offset is in the line's axes: x along it, y to its left, z up.
  r.offset = {0.02, 0.01, -0.005};
  EXPECT_TRUE(resolve_goal(r).pose.position.isApprox(Eigen::Vector3d(0.5 - 0.01, 0.23, 0.075), kEps));
  // `facing` turns the hand from where it goes: the open side between the fingers towards an
  // object beside that place (+x of it), not beside the target.
  r.facing = box_at("box1", {0.7, 0.23, 0.05}, 0.05);
  const Eigen::Vector3d open_side = resolve_goal(r).pose.orientation * -Eigen::Vector3d::UnitY();
  EXPECT_NEAR(std::atan2(open_side.y(), open_side.x()), 0.0, 1e-6);
  r.facing.reset();
  // Held by a hand 2 cm off the apple's top and turned a quarter turn on the way (facing), the
  // apple's top, not the hand, goes there.
  r.in_hand = PrimitiveContext::Held{Role::main, *r.bring};
  r.hand.position = Eigen::Vector3d(0.5, 0.0, 0.08) + Eigen::Vector3d(0.02, 0.0, 0.0);
  r.facing = box_at("box1", {1.0, 0.23, 0.05}, 0.05);  // the open side (−y) to +x: a quarter turn
  const ResolvedGoal held = resolve_goal(r);
  const Eigen::Vector3d grip = held.pose.orientation * (r.hand.orientation.inverse() * Eigen::Vector3d(0.02, 0.0, 0.0));
  EXPECT_GT(std::abs(grip.y()), 0.019);  // turned: the hand is 2 cm off along y now
  EXPECT_TRUE((held.pose.position - grip).isApprox(Eigen::Vector3d(0.5 - 0.01, 0.23, 0.075), kEps))
      << held.pose.position.transpose();
  r.in_hand.reset();
  r.facing.reset();
  r.hand.position = {0.5, -0.03, 0.10};
  // Already touching: the frame stays where it is, but for the offset.
  r.bring->position = {0.5, 0.21, 0.04};
  r.bring->top = 0.08;
  r.offset = Eigen::Vector3d::Zero();
  EXPECT_TRUE(resolve_goal(r).pose.position.isApprox(Eigen::Vector3d(0.5, 0.21, 0.08), kEps));
  // A frame it lacks, brought to where it already is, or to no object.
  r.from = "handle";
  EXPECT_EQ(resolve_goal(r).error.rfind("arm_move(secondary, bring = apple1): apple1 has no frame 'handle'", 0), 0u);
  r.from = "top";
  r.bring->position = r.object->position;
  EXPECT_EQ(resolve_goal(r).error, "arm_move(secondary, bring = apple1): apple1 is where cube1 is");
  r.target = GoalRequest::Target::free;
  EXPECT_EQ(resolve_goal(r).error, "arm_move(secondary, bring = apple1): bring needs an object to bring it to");
}

TEST(GoalResolver, TheHandTurnsAlongAnElongatedTargetOrToAHeading) {
  PerceivedObject cucumber = box_at("cucumber1", {0.5, 0.0, 0.02}, 0.02);
  cucumber.yaw = 0.4;
  GoalRequest r = at_object(cucumber);
  const double along = heading_of(resolve_goal(r).pose.orientation, Eigen::Vector3d::UnitX());
  EXPECT_NEAR(std::remainder(along - 0.4, M_PI), 0.0, 1e-9);  // either way along it
  r.object->yaw.reset();
  r.heading = M_PI / 2;  // the hand's x axis to +y whatever it was
  EXPECT_NEAR(heading_of(resolve_goal(r).pose.orientation, Eigen::Vector3d::UnitX()), M_PI / 2, 1e-9);
  r.bearing = box_at("bowl1", {0.0, 0.5, 0.04}, 0.04);  // measured from the line base → bowl (+y)
  r.heading = 0.0;
  EXPECT_NEAR(heading_of(resolve_goal(r).pose.orientation, Eigen::Vector3d::UnitX()), M_PI / 2, 1e-9);
  r.heading.reset();
  r.bearing.reset();
  r.facing = box_at("box1", {0.5, -0.3, 0.05}, 0.05);  // the open side (−y of the hand) towards −y
  EXPECT_NEAR(heading_of(resolve_goal(r).pose.orientation, -Eigen::Vector3d::UnitY()), -M_PI / 2, 1e-9);
  // A preshape open along the hand's x (a parallel gripper's fingers at ±y): that side faces it.
  r.open_side = Eigen::Vector3d::UnitX();
  EXPECT_NEAR(heading_of(resolve_goal(r).pose.orientation, Eigen::Vector3d::UnitX()), -M_PI / 2, 1e-9);
}

// A heading with a knife in the hand turns the knife's own x (towards its tip), not the hand's:
// the hand holds it along its x one way or the other, and insert tips it tip down by its own axes.
TEST(GoalResolver, AHeadingTurnsWhatTheHandHoldsAlongItsOwnAxis) {
  const PerceivedObject cup = box_at("cup1", {0.5, 0.2, 0.045}, 0.045);
  GoalRequest r = at_object(cup);
  r.from = "top";
  PerceivedObject knife = box_at("knife1", {0.4, 0.0, 0.35}, 0.006);
  for (const double held_at : {0.0, M_PI}) {  // the knife's tip along the hand's +x, then its −x
    knife.yaw = heading_of(r.hand.orientation, Eigen::Vector3d::UnitX()) + held_at;
    r.in_hand = PrimitiveContext::Held{Role::main, knife, r.hand.orientation};
    r.heading = -M_PI / 2;
    const double hand = heading_of(resolve_goal(r).pose.orientation, Eigen::Vector3d::UnitX());
    EXPECT_NEAR(std::remainder(hand + held_at - (-M_PI / 2), 2 * M_PI), 0.0, 1e-9) << "held at " << held_at;
  }
}

// Taken back where it was (`pose = initial`), what the hand holds goes there as the hand took it:
// the hand turns back to its grip, and the object's place in the hand turns with it. A scoop held
// 10 cm off its middle, the hand since turned a quarter turn about the vertical, lands on its own
// place, not 14 cm from it.
TEST(GoalResolver, WhatIsTakenBackTurnsBackWithTheHand) {
  const PerceivedObject was = box_at("scoop1", {0.55, -0.2, 0.0225}, 0.0225);
  GoalRequest r = at_object(was);
  r.initial = true;
  r.target_in_hand = true;
  const Eigen::Quaterniond grip = hand_down().orientation;
  const Eigen::Vector3d in_hand = grip * Eigen::Vector3d(-0.10, 0.0, 0.05);  // the scoop's middle from the hand
  r.hand.orientation = Eigen::Quaterniond(Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitZ())) * grip;
  r.hand.position = Eigen::Vector3d(0.5, 0.1, 0.3);
  PerceivedObject now = was;
  now.position = r.hand.position + r.hand.orientation * (grip.inverse() * in_hand);
  r.in_hand = PrimitiveContext::Held{Role::main, now, grip};
  const motion::Pose goal = resolve_goal(r).pose;
  EXPECT_LT(goal.orientation.angularDistance(grip), 1e-9);
  EXPECT_LT((goal.position + in_hand - was.position).norm(), 1e-9);
}

TEST(GoalResolver, AFlatObjectIsTakenAtThePreshapesHeight) {
  GoalRequest r = at_object(box_at("spoon1", {0.5, 0.0, 0.006}, 0.006));
  r.grasp_height = 0.035;  // the grasp centre 3.5 cm over its bottom, so the fingertips clear the table
  EXPECT_NEAR(resolve_goal(r).pose.position.z(), 0.035, kEps);
  r.initial = true;  // not when the move goes back where the object was
  EXPECT_NEAR(resolve_goal(r).pose.position.z(), 0.006, kEps);
}

}  // namespace
}  // namespace lam
