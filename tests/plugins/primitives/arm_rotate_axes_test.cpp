// arm_rotate's axes (docs/dsl.md, arm_rotate): the axis in the world's axes, the hand's own (a
// roll about its approach), or the robot base's towards the hand (x along the horizontal line from
// the base: a quarter turn about it tips the hand to approach across that line, from the side).

#include <cmath>

#include <gtest/gtest.h>

#include "fake_drivers.hpp"
#include "standard_primitives.hpp"

namespace lam {
namespace {

/// A hand pointing down (its z axis, the approach, along −z) at `at`.
struct Context : test::BareContext {
  explicit Context(const Eigen::Vector3d& at) {
    arm_.command_pose({at, Eigen::Quaterniond(Eigen::AngleAxisd(M_PI, Eigen::Vector3d::UnitY()))});
  }
};

PrimitiveCall rotate(Eigen::Vector3d axis, double degrees, const std::string& axes) {
  PrimitiveCall c{"arm_rotate", {}};
  c.args.push_back({"axis", Value{Vector{{{axis.x(), Dimension::none}, {axis.y(), Dimension::none}, {axis.z(), Dimension::none}}}}});
  c.args.push_back({"angle", Value{Quantity{degrees * M_PI / 180, Dimension::angle}}});
  c.args.push_back({"axes", Value{Symbol{axes}}});
  return c;
}

/// The hand's orientation once the turn is done.
Eigen::Quaterniond turned(Context& ctx, const PrimitiveCall& call) {
  auto p = primitives::make("arm_rotate");
  p->start(call, ctx);
  PrimitiveStatus s = PrimitiveStatus::running();
  for (int k = 0; k < 20000 && s.kind == PrimitiveStatus::Kind::running; ++k) s = p->tick(ctx, 0.001);
  EXPECT_EQ(s.kind, PrimitiveStatus::Kind::done);
  return ctx.arm_.pose().orientation;
}

TEST(ArmRotateAxes, AQuarterTurnAboutTheLineFromTheBaseTipsTheHandToApproachAcrossIt) {
  // Wherever the hand is, it ends pointing level and square to the line from the base to it.
  for (const Eigen::Vector3d& at : {Eigen::Vector3d(0.5, 0.0, 0.2), Eigen::Vector3d(0.4, 0.3, 0.2), Eigen::Vector3d(0.45, -0.25, 0.1)}) {
    Context ctx(at);
    const Eigen::Vector3d approach = turned(ctx, rotate({1, 0, 0}, -90, "base")) * Eigen::Vector3d::UnitZ();
    const Eigen::Vector3d radial = Eigen::Vector3d(at.x(), at.y(), 0).normalized();
    EXPECT_NEAR(approach.z(), 0.0, 1e-3) << at.transpose();
    EXPECT_NEAR(approach.dot(radial), 0.0, 1e-3) << at.transpose();
    EXPECT_NEAR((ctx.arm_.pose().position - at).norm(), 0.0, 1e-9) << "it turns in place";
  }
}

TEST(ArmRotateAxes, AnAxisInTheHandsAxesRollsAboutItsApproach) {
  Context ctx({0.5, 0.2, 0.2});
  const Eigen::Quaterniond before = ctx.arm_.pose().orientation;
  const Eigen::Quaterniond after = turned(ctx, rotate({0, 0, 1}, 90, "hand"));
  EXPECT_NEAR((after * Eigen::Vector3d::UnitZ() - before * Eigen::Vector3d::UnitZ()).norm(), 0.0, 1e-3);
  EXPECT_NEAR((after * Eigen::Vector3d::UnitX()).dot(before * Eigen::Vector3d::UnitX()), 0.0, 1e-3);
  // The same axis in the world's axes (up) turns the hand about the vertical the other way round.
  Context world({0.5, 0.2, 0.2});
  const Eigen::Quaterniond w = turned(world, rotate({0, 0, 1}, 90, "world"));
  EXPECT_NEAR((w * Eigen::Vector3d::UnitX() + after * Eigen::Vector3d::UnitX()).norm(), 0.0, 5e-3);
}

}  // namespace
}  // namespace lam
