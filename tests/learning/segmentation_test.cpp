// Segmentation of trajectories (thesis 3.2.3.1, Figure 3.9, eqs. 3.1–3.2).

#include "lam/learning/segmentation.hpp"

#include <cmath>

#include <gtest/gtest.h>

namespace lam::learning {
namespace {

struct Path {
  std::vector<double> t;
  std::vector<Eigen::VectorXd> x;
};

/// Figure 3.9's kind of 2-D trajectory: right, then up, then back down-left, at 100 Hz, each
/// leg 1 s, the speed varying within a leg.
Path three_legs() {
  Path p;
  Eigen::Vector2d at(0, 0);
  const std::array<Eigen::Vector2d, 3> legs = {Eigen::Vector2d(1, 0), Eigen::Vector2d(0.2, 1), Eigen::Vector2d(-1, -0.6)};
  double t = 0;
  for (const Eigen::Vector2d& dir : legs) {
    for (int i = 0; i < 100; ++i, t += 0.01) {
      p.t.push_back(t);
      p.x.push_back(at);
      at += dir * 0.01 * (0.5 + std::sin(M_PI * i / 100.0));
    }
  }
  return p;
}

TEST(Segmentation, ADirectionTurnedAwayFromTheSegmentsAverageStartsANewSegment) {
  const Path p = three_legs();
  const auto v = differentiate(p.t, p.x);
  // The corners' samples, half one way and half the other, make segments of their own; the
  // thesis removes such small ones (Figure 3.11).
  const auto parts = keep_if(split_by_direction(v, {0, p.t.size() - 1}, 0.8, 1e-6),
                             [](const Segment& s) { return s.end - s.begin >= 5; });
  ASSERT_EQ(parts.size(), 3u);
  EXPECT_NEAR(static_cast<double>(parts[1].begin), 100, 2);
  EXPECT_NEAR(static_cast<double>(parts[2].begin), 200, 2);
  EXPECT_EQ(parts.back().end, p.t.size() - 1);
}

TEST(Segmentation, AMotionWidenedOverItsSlowStartAndEnd) {
  const std::vector<bool> creeping = {false, true, true, true, true, false, true, true, true};
  const std::vector<Segment> found = {{2, 3}, {7, 7}};
  const std::vector<Segment> expected = {{1, 4}, {6, 8}};
  EXPECT_EQ(widen(found, creeping), expected);
}

TEST(Segmentation, AHighThresholdCutsAGentleCurveAndALowOneDoesNot) {
  // A quarter circle: the direction turns steadily by 90°.
  Path p;
  for (int i = 0; i <= 100; ++i) {
    const double a = M_PI / 2 * i / 100.0;
    p.t.push_back(i * 0.01);
    p.x.push_back(Eigen::Vector2d(std::cos(a), std::sin(a)));
  }
  const auto v = differentiate(p.t, p.x);
  EXPECT_EQ(split_by_direction(v, {0, 100}, 0.3, 1e-6).size(), 1u);  // never 73° from its average
  EXPECT_GT(split_by_direction(v, {0, 100}, 0.95, 1e-6).size(), 2u);
}

TEST(Segmentation, SamplesTooSlowToHaveADirectionStayInTheSegment) {
  std::vector<Eigen::VectorXd> v;
  for (int i = 0; i < 10; ++i) v.push_back(Eigen::Vector2d(1, 0));
  v.push_back(Eigen::Vector2d(0, -0.001));  // at rest for a moment, noise pointing anywhere
  for (int i = 0; i < 10; ++i) v.push_back(Eigen::Vector2d(1, 0.1));
  EXPECT_EQ(split_by_direction(v, {0, 20}, 0.8, 0.01).size(), 1u);
}

TEST(Segmentation, MovingRunsBecomeSegments) {
  const std::vector<bool> moving = {false, true, true, false, false, true, false, true};
  const std::vector<Segment> expected = {{1, 2}, {5, 5}, {7, 7}};
  EXPECT_EQ(moving_segments(moving), expected);
}

TEST(Segmentation, TheLowPassTakesOutATremorOf10HzAndKeepsTheReach) {
  Path p;
  for (int i = 0; i <= 200; ++i) {
    const double t = i * 0.01;
    p.t.push_back(t);
    Eigen::VectorXd x(1);
    x[0] = 0.1 * t + 0.003 * std::sin(2 * M_PI * 10 * t);  // 10 cm/s with 3 mm of tremor
    p.x.push_back(x);
  }
  const auto smooth = low_pass(p.t, p.x, 0.1);
  for (int i = 20; i <= 180; ++i) EXPECT_NEAR(smooth[i][0], 0.1 * p.t[i], 0.001) << "at " << p.t[i];  // 3 mm to under 1
}

}  // namespace
}  // namespace lam::learning
