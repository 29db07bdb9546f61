#include "lam/core/motion/periodic.hpp"

#include <algorithm>
#include <cmath>

#include <gtest/gtest.h>

namespace lam::motion {
namespace {

/// The extent (max − min) of each axis over one period.
Eigen::Vector3d extent(const PeriodicMotion& m) {
  Eigen::Vector3d lo = m.at(0), hi = m.at(0);
  for (int k = 0; k <= 10000; ++k) {
    const Eigen::Vector3d p = m.at(m.period() * k / 10000.0);
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  return hi - lo;
}

TEST(PeriodicMotion, CuttingOfFigure2_7aGoesBackAndForth) {
  const PeriodicMotion cut{{-0.6, 0.7, 0.0}, {0.008, -0.01, 0.0}, {0, 0, 0}, 1.8};
  EXPECT_NEAR(cut.period(), 2 * M_PI / 1.8, 1e-12);
  EXPECT_TRUE(cut.at(0).isApprox(cut.origin));
  for (double t : {0.3, 1.1, 2.9}) EXPECT_TRUE(cut.at(t + cut.period()).isApprox(cut.at(t), 1e-12));
  const Eigen::Vector3d e = extent(cut);
  EXPECT_NEAR(e.x(), 2 * 0.008, 1e-6);  // ±8 mm
  EXPECT_NEAR(e.y(), 2 * 0.010, 1e-6);  // ±10 mm
  EXPECT_NEAR(e.z(), 0.0, 1e-12);
}

TEST(PeriodicMotion, StirringOfFigure2_7bCircles) {
  const PeriodicMotion stir{{0.187, 0.55, 0.0}, {0.0, -0.05, 0.0}, {0.03, 0.0, 0.0}, 1.0};
  EXPECT_NEAR(stir.period(), 2 * M_PI, 1e-12);
  EXPECT_TRUE(stir.at(stir.period()).isApprox(stir.origin, 1e-12));
  const Eigen::Vector3d e = extent(stir);
  EXPECT_NEAR(e.x(), 2 * 0.03, 1e-6);
  EXPECT_NEAR(e.y(), 2 * 0.05, 1e-6);
  // It starts at rest along x (the cosine term) and at full speed along y.
  EXPECT_NEAR(stir.velocity(0).x(), 0.0, 1e-12);
  EXPECT_NEAR(stir.velocity(0).y(), -0.05, 1e-12);
}

}  // namespace
}  // namespace lam::motion
