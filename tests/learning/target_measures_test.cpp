// The target of an arm motion (thesis 3.2.3.2, eqs. 3.3–3.9).

#include "lam/learning/target_measures.hpp"

#include <gtest/gtest.h>

namespace lam::learning {
namespace {

TEST(TargetMeasures, TheMeasuresOfEquations3_3To3_9OnAConstructedScene) {
  // From the origin 30 cm along x; objects straight ahead at 40 cm, to the side at (0.3, 0.3),
  // and behind at -20 cm.
  const std::vector<Eigen::Vector3d> objects = {{0.4, 0, 0}, {0.3, 0.3, 0}, {-0.2, 0, 0}};
  const TargetMeasures m = target_measures({0, 0, 0}, {0.3, 0, 0}, objects, 0.5);
  ASSERT_EQ(m.combined.size(), 3u);
  EXPECT_NEAR(m.direction[0], 0.0, 1e-12);                      // straight towards it
  EXPECT_NEAR(m.direction[1], 1.0 - 1.0 / std::sqrt(2.0), 1e-12);  // 45° off
  EXPECT_NEAR(m.direction[2], 0.0, 1e-12);                      // straight away counts as well
  EXPECT_NEAR(m.distance[0], 0.1, 1e-12);
  EXPECT_NEAR(m.distance[1], 0.3, 1e-12);
  EXPECT_NEAR(m.distance[2], 0.5, 1e-12);
  EXPECT_NEAR(m.combined[1], 0.5 * 0.3 + 0.5 * m.direction[1], 1e-12);
  EXPECT_EQ(m.best, 0);
}

TEST(TargetMeasures, TheDistanceDecidesBetweenObjectsInTheSameDirection) {
  const TargetMeasures m = target_measures({0, 0, 0}, {0.3, 0, 0}, {{0.6, 0, 0}, {0.32, 0, 0}});
  EXPECT_EQ(m.best, 1);
}

TEST(TargetMeasures, AMotionStraightAwayFromWhereItStartsIsAwayFromThatObject) {
  // A lift: the hand starts at the object and rises 15 cm; the other object is 25 cm to the side.
  const TargetMeasures m = target_measures({0, 0, 0.05}, {0, 0, 0.2}, {{0, 0, 0.05}, {0.25, 0, 0.05}});
  EXPECT_NEAR(m.direction[0], 0.0, 1e-12);
  EXPECT_EQ(m.best, 0);
}

TEST(TargetMeasures, ALongObjectLiftedByItsEndIsWhatTheMotionLeaves) {
  // A spoon held by its handle, 7 cm from its centre, lifted 15 cm: from the handle the centre
  // lies to the side, but the spoon went the way the hand went.
  const Eigen::Vector3d handle(0.07, 0, 0.02), over(0.07, 0, 0.17);
  const std::vector<Eigen::Vector3d> objects = {{0, 0, 0.01}, {0.3, 0.1, 0.05}};
  EXPECT_GT(target_measures(handle, over, objects).direction[0], 0.5);
  const TargetMeasures held =
      target_measures(handle, over, objects, kDefaultAlpha, 0.02, {Eigen::Vector3d(0, 0, 0.15), std::nullopt});
  EXPECT_LT(held.direction[0], 0.1);
  EXPECT_EQ(held.best, 0);
}

TEST(TargetMeasures, AnObjectPushedAlongIsWhatTheMotionMoves) {
  // The hand on top of an apple, 6 cm over its centre, pushes it 4 cm away from a box 10 cm
  // behind it: from the hand the apple lies below, across the push, and the box behind, along
  // it; the apple went the way of the push.
  const Eigen::Vector3d start(0.5, 0.1, 0.1), end(0.5, 0.14, 0.1);
  const std::vector<Eigen::Vector3d> objects = {{0.5, 0.09, 0.04}, {0.5, 0.0, 0.04}};
  EXPECT_EQ(target_measures(start, end, objects).best, 1);
  const TargetMeasures pushed =
      target_measures(start, end, objects, kDefaultAlpha, 0.02, {Eigen::Vector3d(0, 0.025, 0), std::nullopt});
  EXPECT_NEAR(pushed.direction[0], 0.0, 1e-12);
  EXPECT_EQ(pushed.best, 0);
}

TEST(TargetMeasures, AMotionTooShortToGoAnyWayIsNamedByDistance) {
  // The hand turns over a spoon, moving 2 cm across: the spoon 15 cm below, a bowl 30 cm along.
  const std::vector<Eigen::Vector3d> objects = {{0.5, 0, 0.02}, {0.5, 0.32, 0.05}};
  const Eigen::Vector3d start(0.5, 0, 0.17), end(0.5, 0.02, 0.17);
  EXPECT_EQ(target_measures(start, end, objects).best, 1);  // along the motion lies the bowl
  const TargetMeasures m = target_measures(start, end, objects, kDefaultAlpha, 0.02, {}, 0.05);
  EXPECT_EQ(m.direction, (std::vector<double>{0.0, 0.0}));
  EXPECT_EQ(m.best, 0);
}

TEST(TargetMeasures, NoObjectNoTarget) { EXPECT_EQ(target_measures({0, 0, 0}, {1, 0, 0}, {}).best, -1); }

}  // namespace
}  // namespace lam::learning
