#include "force_controller.hpp"

#include <gtest/gtest.h>

namespace lam::sim {
namespace {

// A stiff surface under a spring-held hand: the force the hand exerts is k (z* − z) + F_cmd, so
// without the loop the spring eats part of F_des; with it, the exerted force comes to F_des.
TEST(ForceController, IntegralBringsTheExertedForceToTheDesired) {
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

TEST(ForceController, ActsOnlyAlongTheDesiredForce) {
  ForceController loop(0.5, 4.0, 20.0);
  // Friction met sideways is not fought: the command stays along F_des.
  const Eigen::Vector3d cmd = loop.command({0, 0, -8}, {3, 0, -6}, 0.001);
  EXPECT_DOUBLE_EQ(cmd.x(), 0.0);
  EXPECT_DOUBLE_EQ(cmd.y(), 0.0);
  EXPECT_LT(cmd.z(), -8.0);
}

TEST(ForceController, IntegralIsBoundedAndForgottenWhenTheForceChanges) {
  ForceController loop(0.0, 4.0, 20.0);
  Eigen::Vector3d cmd;
  for (int k = 0; k < 100000; ++k) cmd = loop.command({0, 0, -8}, Eigen::Vector3d::Zero(), 0.001);  // pressing on nothing
  EXPECT_NEAR(cmd.z(), -28.0, 1e-9);
  EXPECT_EQ(loop.command(Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero(), 0.001), Eigen::Vector3d::Zero());
  cmd = loop.command({0, 0, -8}, Eigen::Vector3d::Zero(), 0.001);
  EXPECT_NEAR(cmd.z(), -8.0, 0.05);  // one step of integral, not the wound-up 20 N
}

}  // namespace
}  // namespace lam::sim
