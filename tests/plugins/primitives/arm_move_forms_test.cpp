// arm_move's frames between two objects and the robot's posture preference (docs/dsl.md, Frames
// and arm_move): axes = line(A, B), from = over(R), prefer = tip — read from the call and the
// robot declaration by the standard primitive, the goal computed by the resolver.

#include <cmath>

#include <gtest/gtest.h>

#include "fake_drivers.hpp"
#include "lam/core/goal_resolver.hpp"
#include "lam/core/robot.hpp"
#include "standard_primitives.hpp"

namespace lam {
namespace {

PerceivedObject box_at(const std::string& name, Eigen::Vector3d at) {
  PerceivedObject o;
  o.name = name;
  o.position = at;
  o.top = at.z() + 0.05;
  o.bottom = at.z() - 0.05;
  o.extent = {0.04, 0.04, 0.05};
  return o;
}

/// main at (0.5, 0.3), primary 20 cm from it towards −y; the hand 20 cm over main, pointing down.
class Context : public test::BareContext {
 public:
  Context() : main_(box_at("box1", {0.5, 0.3, 0.05})), primary_(box_at("cube1", {0.5, 0.1, 0.05})) {
    arm_.command_pose({{0.5, 0.3, 0.2}, Eigen::Quaterniond(Eigen::AngleAxisd(M_PI, Eigen::Vector3d::UnitY()))});
    robot_.name = "toy";
  }
  const PerceivedObject* object(Role role, bool) const override {
    if (role == Role::main) return &main_;
    if (role == Role::primary && primary_seen_) return &primary_;
    return nullptr;
  }
  const RobotDecl* robot() const override { return &robot_; }

  PerceivedObject main_, primary_;
  bool primary_seen_ = true;
  RobotDecl robot_;
};

Value sym(std::string s) { return Value{Symbol{std::move(s)}}; }
Value roles(std::string form, std::vector<std::string> names) {
  Call c{std::move(form), {}};
  for (std::string& n : names) c.args.push_back({"", sym(std::move(n))});
  return Value{CallBox(std::move(c))};
}

PrimitiveStatus run(Context& ctx, std::vector<Argument> args) {
  PrimitiveCall call{"arm_move", {{"target", sym("main")}}};
  call.args.insert(call.args.end(), args.begin(), args.end());
  auto p = primitives::make("arm_move");
  p->start(call, ctx);
  PrimitiveStatus s = PrimitiveStatus::running();
  for (int k = 0; k < 20000 && s.kind == PrimitiveStatus::Kind::running; ++k) s = p->tick(ctx, 0.001);
  return s;
}

Value length3(double x, double y, double z) {
  return Value{Vector{{{x, Dimension::length}, {y, Dimension::length}, {z, Dimension::length}}}};
}

TEST(ArmMoveForms, AnOffsetAlongTheLineFromOneObjectToAnother) {
  Context ctx;
  // 10 cm on from primary past main: +y here, wherever the two stand.
  const PrimitiveStatus s = run(ctx, {{"axes", roles("line", {"primary", "main"})}, {"offset", length3(0.1, 0, 0)}});
  ASSERT_EQ(s.kind, PrimitiveStatus::Kind::done) << s.reason;
  EXPECT_LT((ctx.arm_.pose().position - Eigen::Vector3d(0.5, 0.4, 0.05)).norm(), 1e-3) << ctx.arm_.pose().position.transpose();
  // An end that is not seen fails the move, naming it.
  Context unseen;
  unseen.primary_seen_ = false;
  const PrimitiveStatus f = run(unseen, {{"axes", roles("line", {"primary", "main"})}});
  ASSERT_EQ(f.kind, PrimitiveStatus::Kind::failed);
  EXPECT_EQ(f.reason, "arm_move(main, axes = line(primary, main)): the primary object is not seen");
}

TEST(ArmMoveForms, OverAnotherObjectAtTheTargetsTop) {
  Context ctx;
  const PrimitiveStatus s = run(ctx, {{"from", roles("over", {"primary"})}, {"offset", length3(0, 0, 0.05)}});
  ASSERT_EQ(s.kind, PrimitiveStatus::Kind::done) << s.reason;
  EXPECT_LT((ctx.arm_.pose().position - Eigen::Vector3d(0.5, 0.1, 0.15)).norm(), 1e-3) << ctx.arm_.pose().position.transpose();
  // The older form beside the new one says where twice.
  Context twice;
  const PrimitiveStatus f = run(twice, {{"from", roles("over", {"primary"})}, {"over", sym("primary")}});
  ASSERT_EQ(f.kind, PrimitiveStatus::Kind::failed);
  EXPECT_EQ(f.reason, "arm_move(main): over = primary and from = over(primary) both say where: give one");
}

TEST(ArmMoveForms, PreferTipTurnsTheHandToTheRobotsTipHeadingMeasuredAsAHeadingIs) {
  const double line = std::atan2(0.3, 0.5);  // from the base at the origin to main
  for (const double tip : {M_PI, 0.0, M_PI / 2}) {
    Context ctx;
    ctx.robot_.properties.push_back({"tip_heading", Value{Quantity{tip, Dimension::angle}}});
    const PrimitiveStatus s = run(ctx, {{"prefer", sym("tip")}});
    ASSERT_EQ(s.kind, PrimitiveStatus::Kind::done) << s.reason;
    EXPECT_NEAR(std::remainder(heading_of(ctx.arm_.pose().orientation, Eigen::Vector3d::UnitX()) - tip, 2 * M_PI), 0.0, 1e-3)
        << "tip_heading " << tip;
    // In a line's axes, from that line.
    Context along;
    along.robot_.properties = ctx.robot_.properties;
    ASSERT_EQ(run(along, {{"prefer", sym("tip")}, {"axes", roles("line", {"base", "main"})}}).kind, PrimitiveStatus::Kind::done);
    EXPECT_NEAR(std::remainder(heading_of(along.arm_.pose().orientation, Eigen::Vector3d::UnitX()) - line - tip, 2 * M_PI), 0.0, 1e-3);
  }
  // A robot that does not declare one tips with the hand's x along the world's −x.
  Context plain;
  ASSERT_EQ(run(plain, {{"prefer", sym("tip")}}).kind, PrimitiveStatus::Kind::done);
  EXPECT_NEAR(std::remainder(heading_of(plain.arm_.pose().orientation, Eigen::Vector3d::UnitX()) - M_PI, 2 * M_PI), 0.0, 1e-3);
}

}  // namespace
}  // namespace lam
