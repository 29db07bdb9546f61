#include "lam/core/motion/dmp.hpp"

#include <algorithm>
#include <cmath>

#include <gtest/gtest.h>

#include "lam/core/motion/cartesian_dmp.hpp"

namespace lam::motion {
namespace {

constexpr double kDt = 0.001;

/// Distance of p from the line through a and b.
double off_line(const Eigen::Vector3d& p, const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  const Eigen::Vector3d d = (b - a).normalized();
  return ((p - a) - (p - a).dot(d) * d).norm();
}

TEST(Dmp, ZeroWeightsGiveAStraightLineFromStartToGoal) {
  // Figure 2.6, S1–S4: different starts, all ending at the origin.
  for (const Eigen::Vector3d& s : {Eigen::Vector3d(0.5, 0.2, 0.3), Eigen::Vector3d(-0.4, 0.3, 0.1),
                                  Eigen::Vector3d(0.1, -0.5, 0.4), Eigen::Vector3d(-0.3, -0.3, -0.2)}) {
    CartesianDmp dmp({s, {}}, {Eigen::Vector3d::Zero(), {}}, 2.0);
    double worst = 0.0;
    for (int k = 0; k < 2600; ++k) {
      const Eigen::Vector3d p = dmp.step(kDt).position;
      worst = std::max(worst, off_line(p, s, Eigen::Vector3d::Zero()));
      EXPECT_LE(p.norm(), s.norm() + 1e-12);  // never beyond the start, never past the goal
    }
    EXPECT_LT(worst, 1e-12);
    EXPECT_LT(dmp.pose().position.norm(), 1e-3);  // within 1 mm of the goal at the end
  }
}

TEST(Dmp, HalfSineWeightsBulgeTheMiddleOfThePath) {
  // Figure 2.6, S5–S8: the same starts with half-sine weights in z.
  const Eigen::Vector3d s(0.4, 0.3, 0.3);
  CartesianDmp straight({s, {}}, {Eigen::Vector3d::Zero(), {}}, 2.0);
  CartesianDmp bulged({s, {}}, {Eigen::Vector3d::Zero(), {}}, 2.0, {{{}, {}, half_sine_weights(10, -60.0)}});
  double biggest = 0.0, when = 0.0;
  for (int k = 0; k < 2600; ++k) {
    const double dz = bulged.step(kDt).position.z() - straight.step(kDt).position.z();
    if (std::abs(dz) > biggest) {
      biggest = std::abs(dz);
      when = bulged.time();
    }
  }
  EXPECT_GT(biggest, 0.02);  // a bulge of centimetres…
  EXPECT_GT(when, 0.5);      // …around the middle of the 2 s movement
  EXPECT_LT(when, 1.6);
  EXPECT_LT(bulged.pose().position.norm(), 1e-3);  // and still the goal at the end
}

TEST(Dmp, TheGoalIsReachedWithinAMillimetre) {
  Dmp dmp(0.1, 0.7, 1.5);
  for (int k = 0; k < 2500; ++k) dmp.step(kDt);  // T and one second to settle
  EXPECT_NEAR(dmp.position(), 0.7, 1e-3);
  EXPECT_NEAR(dmp.velocity(), 0.0, 1e-3);
}

TEST(Dmp, WeightScaleFollowsEquation2_8) {
  EXPECT_DOUBLE_EQ(weight_scale(0.0, 0.2, 0.0, 0.1), 2.0);
  EXPECT_DOUBLE_EQ(weight_scale(0.5, 0.4, 0.0, 0.2), 0.5);
  EXPECT_DOUBLE_EQ(weight_scale(0.0, 0.3, 0.1, 0.1), 1.0);  // nothing learned: no scaling
  // At the start (same state), the forcing term is proportional to α_ω.
  const auto w = half_sine_weights(8, 5.0);
  Dmp one(0.0, 0.3, 1.0, w, 1.0), two(0.0, 0.3, 1.0, w, 2.0);
  one.step(kDt);
  two.step(kDt);
  EXPECT_NEAR(two.forcing(), 2.0 * one.forcing(), 1e-12);
  EXPECT_NE(one.forcing(), 0.0);
}

TEST(Dmp, ThereIsNoJumpInVelocityAtTheStart) {
  CartesianDmp dmp({Eigen::Vector3d(0.5, 0.0, 0.3), {}}, {Eigen::Vector3d(0.2, 0.3, 0.1), {}}, 2.0);
  EXPECT_EQ(dmp.velocity().norm(), 0.0);
  dmp.step(kDt);
  EXPECT_LT(dmp.velocity().norm(), 1e-3);  // far below the mean speed of about 0.2 m/s
}

TEST(Dmp, JoiningKeepsTheVelocityContinuous) {
  const Pose a{Eigen::Vector3d(0.5, 0.0, 0.3), {}}, b{Eigen::Vector3d(0.3, 0.2, 0.2), {}},
      c{Eigen::Vector3d(0.1, 0.4, 0.3), {}};
  CartesianDmp first(a, b, 1.0);
  for (int k = 0; k < 800; ++k) first.step(kDt);  // hand over while still moving
  const Eigen::Vector3d v_before = first.velocity();
  ASSERT_GT(v_before.norm(), 0.05);

  CartesianDmp joined(first.pose(), c, 1.0);
  joined.join(first.pose().position, v_before);
  joined.step(kDt);
  // One millisecond later the velocity has changed by a fraction of a percent per step: no jump.
  EXPECT_LT((joined.velocity() - v_before).norm(), 0.05 * v_before.norm());

  CartesianDmp unjoined(first.pose(), c, 1.0);  // without joining it would stop dead
  unjoined.step(kDt);
  EXPECT_GT((unjoined.velocity() - v_before).norm(), 0.5 * v_before.norm());
}

TEST(Dmp, OrientationTurnsAboutOneFixedAxisFromZeroToTheFullAngle) {
  const Eigen::Quaterniond q0 = Eigen::Quaterniond::Identity();
  const Eigen::Quaterniond q1(Eigen::AngleAxisd(1.2, Eigen::Vector3d(1, 1, 0).normalized()));
  CartesianDmp dmp({Eigen::Vector3d::Zero(), q0}, {Eigen::Vector3d::Zero(), q1}, 1.0);
  for (int k = 0; k < 1600; ++k) {
    const Eigen::AngleAxisd step(dmp.step(kDt).orientation * q0.conjugate());
    if (step.angle() > 1e-6) {
      EXPECT_NEAR(std::abs(step.axis().dot(Eigen::Vector3d(1, 1, 0).normalized())), 1.0, 1e-9);
    }
  }
  EXPECT_LT(dmp.pose().orientation.angularDistance(q1), 2e-3);
}

// A turn given as an angle goes the whole way, past a half turn too: three quarters of a turn
// about z passes through a half turn, though the pose it ends in is a quarter turn back.
TEST(Dmp, ATurnOfThreeQuartersGoesTheWholeWayRound) {
  const Pose start{Eigen::Vector3d(0.5, 0.0, 0.3), Eigen::Quaterniond::Identity()};
  CartesianDmp dmp(start, Eigen::AngleAxisd(1.5 * M_PI, Eigen::Vector3d::UnitZ()), 2.0);
  double widest = 0.0;
  for (int k = 0; k < 4000; ++k) {
    const Pose p = dmp.step(0.001);
    widest = std::max(widest, p.orientation.angularDistance(start.orientation));
    EXPECT_LT((p.position - start.position).norm(), 1e-9);
  }
  EXPECT_NEAR(widest, M_PI, 1e-2);  // it passed the half turn
  const Eigen::Quaterniond end(Eigen::AngleAxisd(-0.5 * M_PI, Eigen::Vector3d::UnitZ()));
  EXPECT_LT(dmp.pose().orientation.angularDistance(end), 2e-3);
}

// A turn about a pivot: the position stays on the circle about it, turned as the orientation is,
// and moves along the circle (the velocity across the radius), ending where the turn takes it.
TEST(Dmp, ATurnAboutAPivotKeepsThePositionOnTheCircleAboutIt) {
  const Pose start{Eigen::Vector3d(0.5, 0.0, 0.3), Eigen::Quaterniond::Identity()};
  const Eigen::Vector3d pivot(0.5, 0.0, 0.2);
  const Eigen::AngleAxisd turn(M_PI / 4, Eigen::Vector3d::UnitY());
  CartesianDmp dmp(start, turn, pivot, 2.0);
  for (int k = 0; k < 4000; ++k) {
    const Pose p = dmp.step(0.001);
    EXPECT_NEAR((p.position - pivot).norm(), 0.1, 1e-9);
    const Eigen::Quaterniond turned = p.orientation * start.orientation.conjugate();
    EXPECT_LT((p.position - (pivot + turned * (start.position - pivot))).norm(), 1e-9);
    EXPECT_NEAR(dmp.velocity().dot(p.position - pivot), 0.0, 1e-9);
  }
  EXPECT_LT((dmp.pose().position - (pivot + turn * (start.position - pivot))).norm(), 1e-3);
  EXPECT_TRUE(dmp.reached(1e-3));
}

}  // namespace
}  // namespace lam::motion
