// The simulated operator performs the robot's primitives its own way (docs/learning.md, "lamrun
// demonstrate"): it reaches for the goal the primitive resolves, not along the primitive's path;
// it passes on why a primitive cannot run; it moves the fingers at its own pace and now and then
// into another preshape first.

#include <gtest/gtest.h>

#include "../plugins/primitives/fake_drivers.hpp"
#include "lam/demonstrator/human_operator.hpp"
#include "lam/dsl/load.hpp"
#include "standard_primitives.hpp"

namespace lam::demonstrator {
namespace {

/// A hand whose joints are where they are told at once, and that remembers what it was told.
class RecordingHand : public HandDriver {
 public:
  std::vector<HandJoint> joints() const override {
    return std::vector<HandJoint>(q_.size(), HandJoint{"j", HandJoint::Kind::revolute, -2.0, 2.0, 1.0});
  }
  std::vector<double> positions() const override { return q_; }
  void command_positions(const std::vector<double>& q, double) override {
    q_ = q;
    postures.push_back(q);
  }
  void command_velocities(const std::vector<double>& qdot, Motion) override { velocities.push_back(qdot); }
  void stop_fingers() override {}
  std::vector<double> efforts() const override { return {}; }
  std::vector<double> tactile() const override { return {}; }
  std::vector<int> pad_fingers() const override { return {}; }

  std::vector<std::vector<double>> postures, velocities;

 private:
  std::vector<double> q_ = std::vector<double>(7, 0.0);
};

class Context : public PrimitiveContext {
 public:
  explicit Context(const RobotDecl* robot = nullptr) : robot_(robot) {}
  ArmDriver& arm() override { return arm_; }
  HandDriver& hand() override { return hand_; }
  const PerceivedObject* object(Role, bool) const override { return nullptr; }
  std::vector<double> preshape(const std::string& name) const override {
    return robot_ ? robot_->preshape(name) : std::vector<double>{};
  }
  std::optional<Eigen::Vector3d> goal() const override { return std::nullopt; }
  std::string default_preshape() const override { return "power"; }
  bool grasped() const override { return false; }
  const RobotDecl* robot() const override { return robot_; }
  std::string preshape_in_use() const override { return shape_; }
  void use_preshape(const std::string& name, double) override { shape_ = name; }

  test::FollowingArm arm_;
  RecordingHand hand_;

 private:
  const RobotDecl* robot_;
  std::string shape_;
};

PrimitiveCall call(std::string name, std::vector<Argument> args) { return {std::move(name), std::move(args)}; }

PrimitiveFactory robot_primitives() {
  return [](const std::string& name) { return std::shared_ptr<Primitive>(primitives::make(name)); };
}

/// Ticks until the primitive ends: its status, and the hand's positions on the way.
PrimitiveStatus run(Primitive& p, Context& ctx, std::vector<Eigen::Vector3d>* path = nullptr, int limit = 20000) {
  for (int k = 0; k < limit; ++k) {
    const PrimitiveStatus s = p.tick(ctx, 0.001);
    if (path) path->push_back(ctx.arm_.pose().position);
    if (s.kind != PrimitiveStatus::Kind::running) return s;
  }
  return PrimitiveStatus::failed("did not end");
}

// arm_move(free) resolves to the hand's start above the workspace; the operator gets there, on
// its own path: off the straight line (a via point), trembling, in about a person's time.
TEST(HumanOperator, ReachesTheGoalThePrimitiveResolvesOnItsOwnPath) {
  OperatorModel m = OperatorModel::kinesthetic();
  m.via_probability = 1.0;
  HumanOperator human(m, 11, robot_primitives());
  Context ctx;
  ctx.arm_.command_pose({{0.6, 0.3, 0.15}, Eigen::Quaterniond::Identity()});
  const auto move = human.primitive("arm_move");
  ASSERT_TRUE(move);
  move->start(call("arm_move", {{"target", Value{Symbol{"free"}}}}), ctx);
  ASSERT_TRUE(move->goal_pose());
  const Eigen::Vector3d goal = move->goal_pose()->position, from(0.6, 0.3, 0.15);
  std::vector<Eigen::Vector3d> path;
  const PrimitiveStatus s = run(*move, ctx, &path);
  EXPECT_EQ(s.kind, PrimitiveStatus::Kind::done) << s.reason;
  EXPECT_LT((ctx.arm_.pose().position - goal).norm(), 0.01);
  double aside = 0.0;
  const Eigen::Vector3d d = (goal - from).normalized();
  for (const Eigen::Vector3d& p : path) aside = std::max(aside, ((p - from) - (p - from).dot(d) * d).norm());
  EXPECT_GT(aside, 0.005);
  EXPECT_LE(aside, m.via_max + m.tremor + 1e-6);
  const double seconds = path.size() * 0.001, distance = (goal - from).norm();
  EXPECT_GT(seconds, distance / m.reach_speed);
  EXPECT_LT(seconds, m.reaction_max + 3.0 * (m.reach_time_base + distance / m.reach_speed) + 1.0);
}

TEST(HumanOperator, SaysWhyThePrimitiveCannotRun) {
  HumanOperator human(OperatorModel::kinesthetic(), 1, robot_primitives());
  Context ctx;
  const auto move = human.primitive("arm_move");
  move->start(call("arm_move", {{"target", Value{Symbol{"main"}}}}), ctx);
  const PrimitiveStatus s = run(*move, ctx);
  EXPECT_EQ(s.kind, PrimitiveStatus::Kind::failed);
  EXPECT_NE(s.reason.find("not seen"), std::string::npos) << s.reason;
  EXPECT_FALSE(human.primitive("no_such_primitive"));
}

// The fingers close at the operator's pace: no faster than the primitive's speed, not slower
// than the model's share of it; and the hand starts only after a moment's reaction.
TEST(HumanOperator, ClosesTheFingersAtItsOwnPace) {
  const OperatorModel m = OperatorModel::kinesthetic();
  for (unsigned seed = 1; seed <= 5; ++seed) {
    HumanOperator human(m, seed, robot_primitives());
    Context ctx;
    const auto grasp = human.primitive("hand_grasp");
    grasp->start(call("hand_grasp", {}), ctx);
    EXPECT_TRUE(ctx.hand_.velocities.empty());
    int ticks = 0;
    while (ctx.hand_.velocities.empty() && ticks < 2000) {
      grasp->tick(ctx, 0.001);
      ++ticks;
    }
    ASSERT_FALSE(ctx.hand_.velocities.empty());
    EXPECT_LE(ticks * 0.001, m.reaction_max + 0.002);
    const double speed = ctx.hand_.velocities.front().front();
    EXPECT_LE(speed, 0.5 + 1e-12);  // hand_grasp's own 0.5 rad/s
    EXPECT_GE(speed, 0.5 * m.finger_speed_min - 1e-12);
  }
}

TEST(HumanOperator, NowAndThenPutsTheHandInAnotherPreshapeFirst) {
  dsl::LoadOptions options;
  options.act_path = {std::string(LAM_SOURCE_DIR) + "/actions", std::string(LAM_SOURCE_DIR) + "/robots"};
  const dsl::LoadResult loaded = dsl::load_source("import \"std.act\"\n", "t.act", options);
  ASSERT_TRUE(loaded.ok());
  const RobotDecl& robot = loaded.program.robots.at("lwr_sdh");
  OperatorModel m = OperatorModel::kinesthetic();
  m.preshape_change_probability = 1.0;
  HumanOperator human(m, 2, robot_primitives());
  Context ctx(&robot);
  const auto preshape = human.primitive("hand_preshape");
  preshape->start(call("hand_preshape", {{"shape", Value{Symbol{"precision"}}}}), ctx);
  EXPECT_EQ(run(*preshape, ctx).kind, PrimitiveStatus::Kind::done);
  ASSERT_GE(ctx.hand_.postures.size(), 2u);
  EXPECT_NE(ctx.hand_.postures.front(), robot.preshape("precision"));  // another one first
  EXPECT_EQ(ctx.hand_.postures.back(), robot.preshape("precision"));  // then the one meant
  EXPECT_EQ(ctx.preshape_in_use(), "precision");

  m.preshape_change_probability = 0.0;
  HumanOperator steady(m, 2, robot_primitives());
  Context ctx2(&robot);
  const auto straight = steady.primitive("hand_preshape");
  straight->start(call("hand_preshape", {{"shape", Value{Symbol{"precision"}}}}), ctx2);
  EXPECT_EQ(run(*straight, ctx2).kind, PrimitiveStatus::Kind::done);
  EXPECT_EQ(ctx2.hand_.postures.front(), robot.preshape("precision"));
}

}  // namespace
}  // namespace lam::demonstrator
