// A person's reach (docs/learning.md, "lamrun demonstrate"): minimum-jerk submovements that add
// up to the way from start to goal, via points off the line, misses corrected, hesitations.

#include <gtest/gtest.h>

#include <cmath>

#include "lam/demonstrator/human_reach.hpp"

namespace lam::demonstrator {
namespace {

TEST(MinimumJerk, StartsAndEndsAtRestAndIsHalfWayAtHalfTime) {
  EXPECT_DOUBLE_EQ(minimum_jerk(0.0), 0.0);
  EXPECT_DOUBLE_EQ(minimum_jerk(1.0), 1.0);
  EXPECT_DOUBLE_EQ(minimum_jerk(0.5), 0.5);
  EXPECT_DOUBLE_EQ(minimum_jerk(-1.0), 0.0);
  EXPECT_DOUBLE_EQ(minimum_jerk(2.0), 1.0);
  const double h = 1e-4;
  EXPECT_NEAR((minimum_jerk(h) - minimum_jerk(0.0)) / h, 0.0, 1e-6);  // no speed at the ends
  EXPECT_NEAR((minimum_jerk(1.0) - minimum_jerk(1.0 - h)) / h, 0.0, 1e-6);
  EXPECT_NEAR((minimum_jerk(0.5 + h) - minimum_jerk(0.5 - h)) / (2 * h), 1.875, 1e-6);  // peak speed 15/8
}

motion::Pose pose(double x, double y, double z, double yaw = 0.0) {
  return {{x, y, z}, Eigen::Quaterniond(Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()))};
}

double off_line(const Eigen::Vector3d& p, const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  const Eigen::Vector3d d = (b - a).normalized();
  const Eigen::Vector3d r = p - a;
  return (r - r.dot(d) * d).norm();
}

// Over many drawn reaches: each starts where the hand is and ends exactly at the goal, pose and
// orientation; it strays from the straight line no farther than the via point may lie; misses
// are never more than the model allows beyond the goal.
TEST(HumanReach, EveryDrawnReachStartsAtTheHandAndEndsAtTheGoal) {
  std::mt19937 rng(7);
  const OperatorModel m = OperatorModel::kinesthetic();
  int curved = 0;
  for (int k = 0; k < 200; ++k) {
    std::uniform_real_distribution<double> u(-0.3, 0.3);
    const motion::Pose from = pose(0.4 + u(rng), u(rng), 0.3 + 0.3 * u(rng), u(rng));
    const motion::Pose to = pose(0.5 + u(rng), u(rng), 0.15 + 0.3 * u(rng), 3 * u(rng));
    const HumanReach reach = HumanReach::plan(from, to, m, rng);
    EXPECT_LT((reach.at(0.0).position - from.position).norm(), 1e-12);
    EXPECT_LT((reach.at(reach.end()).position - to.position).norm(), 1e-9);
    EXPECT_LT(reach.at(reach.end()).orientation.angularDistance(to.orientation), 1e-9);
    double most = 0.0;
    for (double t = 0.0; t <= reach.end(); t += 0.01) {
      const Eigen::Vector3d p = reach.at(t).position;
      most = std::max(most, off_line(p, from.position, to.position));
      // Along the way it never goes past the goal by more than a miss.
      const Eigen::Vector3d d = (to.position - from.position).normalized();
      EXPECT_LE((p - to.position).dot(d), m.miss_max + 1e-9);
    }
    EXPECT_LE(most, m.via_max + 1e-9);
    if (most > 0.005) ++curved;
  }
  // About half the reaches have a via point (via_probability 0.5), and it shows.
  EXPECT_GT(curved, 50);
  EXPECT_LT(curved, 150);
}

// Its duration grows with the distance, and a person is slower than a reflex: a 30 cm reach
// takes over a second at the kinesthetic operator's 20 cm/s, its peak speed under 1 m/s.
TEST(HumanReach, TakesAsLongAsAPersonTakes) {
  std::mt19937 rng(3);
  OperatorModel m = OperatorModel::kinesthetic();
  m.via_probability = 0.0;
  m.miss = 0.0;
  m.reaction_max = 0.0;
  const HumanReach reach = HumanReach::plan(pose(0.4, 0, 0.4), pose(0.4, 0.3, 0.4), m, rng);
  ASSERT_EQ(reach.submovements().size(), 1u);
  EXPECT_NEAR(reach.end(), m.reach_time_base + 0.3 / m.reach_speed, 1e-9);
  double peak = 0.0;
  for (double t = 0.0; t < reach.end(); t += 0.001)
    peak = std::max(peak, (reach.at(t + 0.001).position - reach.at(t).position).norm() / 0.001);
  EXPECT_NEAR(peak, 1.875 * 0.3 / reach.end(), 1e-3);
  EXPECT_LT(peak, 1.0);
}

// A hesitation is a pause: with it certain, the hand stands still a while between the via point
// and the goal.
TEST(HumanReach, AHesitationStopsTheHandBetweenSubmovements) {
  std::mt19937 rng(5);
  OperatorModel m = OperatorModel::kinesthetic();
  m.via_probability = 1.0;
  m.hesitation_probability = 1.0;
  const HumanReach reach = HumanReach::plan(pose(0.3, -0.2, 0.4), pose(0.5, 0.2, 0.2), m, rng);
  ASSERT_GE(reach.submovements().size(), 2u);
  const HumanReach::Submovement& first = reach.submovements()[0];
  const HumanReach::Submovement& second = reach.submovements()[1];
  EXPECT_GE(second.start, first.start + first.duration + 0.1);
  const double pause = 0.5 * (first.start + first.duration + second.start);
  EXPECT_LT((reach.at(pause + 0.01).position - reach.at(pause).position).norm(), 1e-9);
}

}  // namespace
}  // namespace lam::demonstrator
