#include "lam/core/motion/force_control.hpp"

#include <cmath>

#include <gtest/gtest.h>

namespace lam::motion {
namespace {

/// The end effector under Cartesian impedance (eq. 2.13) pressing down on a surface at z = 0
/// that acts as a spring; returns the force it exerts after `seconds`.
double press(ForceController controller, double desired, double seconds) {
  const double m = 2.0, k_c = 1500.0, d = 2.0 * 0.7 * std::sqrt(k_c * m), k_e = 8000.0, dt = 0.001;
  double z = 0.02, zdot = 0.0, exerted = 0.0;
  const double z_goal = 0.0;  // the position goal on the surface; the force controller does the rest
  for (int k = 0; k < static_cast<int>(seconds / dt); ++k) {
    exerted = z < 0.0 ? -k_e * z : 0.0;  // the spring's reaction: what the end effector exerts
    const Eigen::Vector3d f_cmd = controller.command({0, 0, -desired}, {0, 0, -exerted}, dt);
    const double force = k_c * (z_goal - z) - d * zdot + f_cmd.z() + exerted;
    zdot += force / m * dt;
    z += zdot * dt;
  }
  return exerted;
}

TEST(ForceControl, TracksOneNewtonAlongZWithoutSteadyStateError) {
  // Figure 2.8: F_des = 1 N in z. Feed-forward + PI (eq. 2.14) removes the error the impedance
  // controller's spring would leave.
  EXPECT_NEAR(press(ForceController(0.5, 4.0), 1.0, 5.0), 1.0, 0.01);
  EXPECT_NEAR(press(ForceController(0.5, 4.0), 5.0, 5.0), 5.0, 0.05);
}

TEST(ForceControl, WithoutTheIntegralTermAnErrorRemains) {
  const double exerted = press(ForceController(0.5, 0.0), 1.0, 5.0);
  EXPECT_GT(std::abs(exerted - 1.0), 0.05);
}

TEST(ForceControl, TheCommandIsFeedForwardPlusPI) {
  ForceController c(0.5, 2.0);
  const Eigen::Vector3d f = c.command({0, 0, 1}, {0, 0, 0.4}, 0.1);
  EXPECT_NEAR(f.z(), 1.0 + 0.5 * 0.6 + 2.0 * 0.06, 1e-12);
  c.reset();
  EXPECT_NEAR(c.command({0, 0, 1}, {0, 0, 1}, 0.1).z(), 1.0, 1e-12);
}

}  // namespace
}  // namespace lam::motion
