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

// A stiff surface under a spring-held hand: the force the hand exerts is k (z* − z) + F_cmd, so
// without the loop the spring eats part of F_des; with it, the exerted force comes to F_des.
TEST(ForceControl, IntegralBringsTheExertedForceToTheDesired) {
  ForceController loop(0.5, 4.0, 20.0);
  const Eigen::Vector3d desired(0, 0, -8);
  const double spring = 3.0;  // N the position spring pulls up, away from the surface
  Eigen::Vector3d exerted = Eigen::Vector3d::Zero();
  for (int k = 0; k < 5000; ++k) {
    const Eigen::Vector3d cmd = loop.command(desired, exerted, 0.001);
    exerted = Eigen::Vector3d(0, 0, cmd.z() + spring);
    exerted.z() = std::min(exerted.z(), 0.0);  // the surface only pushes back
  }
  EXPECT_NEAR(exerted.z(), -8.0, 0.05);
}

TEST(ForceControl, ActsOnlyAlongTheDesiredForce) {
  ForceController loop(0.5, 4.0, 20.0);
  // Friction met sideways is not fought: the command stays along F_des.
  const Eigen::Vector3d cmd = loop.command({0, 0, -8}, {3, 0, -6}, 0.001);
  EXPECT_DOUBLE_EQ(cmd.x(), 0.0);
  EXPECT_DOUBLE_EQ(cmd.y(), 0.0);
  EXPECT_LT(cmd.z(), -8.0);
}

TEST(ForceControl, IntegralIsBoundedAndForgottenWhenTheForceChanges) {
  ForceController loop(0.0, 4.0, 20.0);
  Eigen::Vector3d cmd;
  for (int k = 0; k < 100000; ++k) cmd = loop.command({0, 0, -8}, Eigen::Vector3d::Zero(), 0.001);  // pressing on nothing
  EXPECT_NEAR(cmd.z(), -28.0, 1e-9);
  EXPECT_EQ(loop.command(Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero(), 0.001), Eigen::Vector3d::Zero());
  cmd = loop.command({0, 0, -8}, Eigen::Vector3d::Zero(), 0.001);
  EXPECT_NEAR(cmd.z(), -8.0, 0.05);  // one step of integral, not the wound-up 20 N
}

}  // namespace
}  // namespace lam::motion
