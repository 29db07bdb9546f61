// arm_move(goal) ends with main at the goal, or fails naming how far off it is; and while main is
// off the goal, the move says it is unfinished, so that relations reached early are an error
// (docs/dsl.md, arm_move; thesis Table 2.6 "pushed to the goal position", Figure 4.3).

#include <gtest/gtest.h>

#include "fake_drivers.hpp"
#include "standard_primitives.hpp"

namespace lam {
namespace {

/// A box pushed 10 cm along y: where it started (the aimed-by picture) and where it is now.
class Context : public PrimitiveContext {
 public:
  Context() {
    start_.name = now_.name = "box1";
    start_.position = now_.position = {0.5, 0.0, 0.05};
    start_.top = now_.top = 0.10;
  }
  ArmDriver& arm() override { return arm_; }
  HandDriver& hand() override { return hand_; }
  const PerceivedObject* object(Role role, bool) const override { return role == Role::main ? &start_ : nullptr; }
  const PerceivedObject* seen(Role role) const override { return role == Role::main ? &now_ : nullptr; }
  std::vector<double> preshape(const std::string&) const override { return {}; }
  std::optional<Eigen::Vector3d> goal() const override { return Eigen::Vector3d(0.5, 0.1, 0.05); }
  std::string default_preshape() const override { return "hold"; }
  bool grasped() const override { return false; }

  test::FollowingArm arm_{{0.5, 0.0, 0.2}};
  test::NoHand hand_;
  PerceivedObject start_, now_;
};

PrimitiveCall move_to_goal() {
  PrimitiveCall c;
  c.name = "arm_move";
  c.args.push_back({"target", Value{Symbol{"goal"}}});
  c.args.push_back({"from", Value{Symbol{"top"}}});
  return c;
}

/// Runs the move; `follows` says how much of the hand's travel the box makes. Returns the end
/// status and what unfinished() said half way.
std::pair<PrimitiveStatus, std::optional<std::string>> push(double follows) {
  Context ctx;
  auto p = primitives::make("arm_move");
  p->start(move_to_goal(), ctx);
  const double y0 = ctx.arm_.pose().position.y();
  std::optional<std::string> half_way;
  bool asked = false;
  PrimitiveStatus s = PrimitiveStatus::running();
  for (int k = 0; k < 20000 && s.kind == PrimitiveStatus::Kind::running; ++k) {
    s = p->tick(ctx, 0.001);
    ctx.now_.position.y() = follows * (ctx.arm_.pose().position.y() - y0);
    if (!asked && ctx.arm_.pose().position.y() > 0.05) {
      half_way = p->unfinished(ctx);
      asked = true;
    }
  }
  return {s, half_way};
}

TEST(ArmMoveGoal, ABoxThatComesWithTheHandIsThere) {
  const auto [status, half_way] = push(1.0);
  EXPECT_EQ(status.kind, PrimitiveStatus::Kind::done) << status.reason;
  ASSERT_TRUE(half_way);  // half way there, it is not there yet
  EXPECT_EQ(*half_way, "box1 is 5.0 cm from the goal, it did not come with the hand");
}

TEST(ArmMoveGoal, ABoxThatStaysBehindTheHandFailsTheMoveSayingHowFar) {
  const auto [status, half_way] = push(0.3);
  ASSERT_EQ(status.kind, PrimitiveStatus::Kind::failed);
  EXPECT_FALSE(status.permanent);  // a retry from the new picture may get it there
  EXPECT_EQ(status.reason, "arm_move(goal): box1 is 7.0 cm from the goal, it did not come with the hand");
}

TEST(ArmMoveGoal, WithinThreeCentimetresIsThere) {
  EXPECT_EQ(push(0.75).first.kind, PrimitiveStatus::Kind::done);  // 2.5 cm short
  EXPECT_EQ(push(0.65).first.kind, PrimitiveStatus::Kind::failed);  // 3.5 cm short
}

}  // namespace
}  // namespace lam
