// hand_preshape fits the open hand into a vessel that holds what it is to take, and hand_release
// in a vessel opens no wider than it (docs/dsl.md, docs/robots.md "Its footprint"): here on a
// fake gripper whose fingers reach 1 cm beyond its width and follow every command at once.

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "standard_primitives.hpp"

namespace lam {
namespace {

class Arm : public ArmDriver {
 public:
  motion::Pose pose() const override { return {}; }
  Eigen::Vector3d velocity() const override { return Eigen::Vector3d::Zero(); }
  void command_pose(const motion::Pose&) override {}
  void command_force(const Eigen::Vector3d&) override {}
  Eigen::Vector3d external_force() const override { return Eigen::Vector3d::Zero(); }
};

/// One sliding joint: the fingers' half opening, 0–10 cm.
class Gripper : public HandDriver {
 public:
  std::vector<HandJoint> joints() const override { return {{"width", HandJoint::Kind::prismatic, 0.0, 0.1, 0.1}}; }
  std::vector<double> positions() const override { return {q}; }
  void command_positions(const std::vector<double>& to, double) override { q = to.at(0); }
  void command_velocities(const std::vector<double>& qdot, Motion) override { speed = qdot.at(0); }
  void stop_fingers() override { speed = 0.0; }
  std::vector<double> efforts() const override { return {0.0}; }
  std::vector<double> tactile() const override { return {}; }
  std::vector<int> pad_fingers() const override { return {}; }
  std::optional<FingerReach> finger_reach() const override {
    return FingerReach{q + 0.01, Eigen::Vector3d(q + 0.01, 0.0, 0.02 - q / 5)};
  }
  double q = 0.0, speed = 0.0;
};

PerceivedObject perceived(std::string name, Eigen::Vector3d at, double top) {
  PerceivedObject o;
  o.name = std::move(name);
  o.position = at;
  o.top = top;
  o.bottom = 2 * at.z() - top;
  return o;
}

class Context : public PrimitiveContext {
 public:
  Context() {
    robot_.name = "gripper";
    Call wide{"wide", {{"q", Value{Vector{{Quantity{0.08, Dimension::length}}}}}, {"close", Value{Vector{{Quantity{-1}}}}}}};
    robot_.properties.emplace_back("preshape", Value{CallBox(wide)});
    Call fist{"fist", {{"q", Value{Vector{{Quantity{0.0, Dimension::length}}}}}, {"close", Value{Vector{{Quantity{-1}}}}}}};
    robot_.properties.emplace_back("preshape", Value{CallBox(fist)});
  }
  ArmDriver& arm() override { return arm_; }
  HandDriver& hand() override { return hand_; }
  const PerceivedObject* object(Role role, bool) const override {
    if (role == Role::main) return &main_;
    if (role == Role::primary && vessel_) return &*vessel_;
    return nullptr;
  }
  std::vector<double> preshape(const std::string& name) const override { return robot_.preshape(name); }
  std::optional<Eigen::Vector3d> goal() const override { return std::nullopt; }
  std::string default_preshape() const override { return "wide"; }
  bool grasped() const override { return false; }
  const RobotDecl* robot() const override { return &robot_; }
  std::string preshape_in_use() const override { return preshape_; }
  void use_preshape(const std::string& name, double deeper) override {
    preshape_ = name;
    deeper_ = deeper;
  }
  double preshape_deeper() const override { return deeper_; }
  void lead_with(std::optional<Eigen::Vector3d> point) override { lead_ = point; }

  Arm arm_;
  Gripper hand_;
  RobotDecl robot_;
  PerceivedObject main_ = perceived("cube1", {0.5, 0.0, 0.03}, 0.055);
  std::optional<PerceivedObject> vessel_;
  std::string preshape_;
  double deeper_ = 0.0;
  std::optional<Eigen::Vector3d> lead_;
};

PrimitiveStatus run(Primitive& p, Context& ctx) {
  PrimitiveStatus s = PrimitiveStatus::running();
  for (int k = 0; k < 20000 && s.kind == PrimitiveStatus::Kind::running; ++k) s = p.tick(ctx, 0.001);
  return s;
}

PerceivedObject bucket(double opening) {
  PerceivedObject v = perceived("bucket1", {0.5, 0.0, 0.06}, 0.12);
  v.floor = 0.005;
  v.opening = opening;
  return v;
}

TEST(HandPreshape, OnTheTableTheHandOpensAsTheRobotSays) {
  Context ctx;
  auto p = primitives::make("hand_preshape");
  p->start(PrimitiveCall{"hand_preshape", {}}, ctx);
  EXPECT_EQ(run(*p, ctx).kind, PrimitiveStatus::Kind::done);
  EXPECT_DOUBLE_EQ(ctx.hand_.q, 0.08);
  EXPECT_EQ(ctx.deeper_, 0.0);
  EXPECT_FALSE(ctx.lead_) << "a hand shaped to take aims its grasp centre";
}

TEST(HandPreshape, AHandShapedToStrikeSaysHowFarItsFingersLeadPastTheGraspCentre) {
  Context ctx;
  auto p = primitives::make("hand_preshape");
  p->start(PrimitiveCall{"hand_preshape", {{"shape", Value{Symbol{"fist"}}}}}, ctx);
  EXPECT_EQ(run(*p, ctx).kind, PrimitiveStatus::Kind::done);
  EXPECT_EQ(ctx.preshape_, "fist");
  ASSERT_TRUE(ctx.lead_);
  EXPECT_TRUE(ctx.lead_->isApprox(Eigen::Vector3d(0.01, 0.0, 0.02))) << "closed, the fake's fingers reach 2 cm past the "
                                                                      "grasp centre, 1 cm off its axis";
  EXPECT_EQ(ctx.deeper_, 0.0);
}

TEST(HandPreshape, InAVesselTheHandNarrowsUntilItFitsAndSaysHowMuchDeeperItReaches) {
  Context ctx;
  ctx.vessel_ = bucket(0.06);  // room: 6 cm less 0.5 cm clearance
  auto p = primitives::make("hand_preshape");
  p->start(PrimitiveCall{"hand_preshape", {}}, ctx);
  EXPECT_EQ(run(*p, ctx).kind, PrimitiveStatus::Kind::done);
  EXPECT_NEAR(ctx.hand_.q + 0.01, 0.055, 0.001) << "the reach just fits the room";
  EXPECT_NEAR(ctx.deeper_, (0.08 - ctx.hand_.q) / 5, 1e-6) << "the narrowed fingers reach deeper";
}

TEST(HandPreshape, AHandThatCannotFitFailsAtOnceNamingTheVesselAndTheObject) {
  Context ctx;
  ctx.vessel_ = bucket(0.008);  // narrower than the closed fingers' 1 cm
  auto p = primitives::make("hand_preshape");
  p->start(PrimitiveCall{"hand_preshape", {}}, ctx);
  const PrimitiveStatus s = run(*p, ctx);
  EXPECT_EQ(s.kind, PrimitiveStatus::Kind::failed);
  EXPECT_TRUE(s.permanent);
  EXPECT_THAT(s.reason, ::testing::HasSubstr("the fingers do not fit into bucket1 to take cube1"));
}

TEST(HandRelease, InAVesselTheFingersOpenNoWiderThanItsOpening) {
  Context ctx;
  ctx.vessel_ = bucket(0.06);
  ctx.use_preshape("wide", 0.0);
  ctx.hand_.q = 0.04;
  auto p = primitives::make("hand_release");
  p->start(PrimitiveCall{"hand_release", {}}, ctx);
  ASSERT_GT(ctx.hand_.speed, 0.0) << "opening";
  for (int k = 0; k < 5000 && p->tick(ctx, 0.001).kind == PrimitiveStatus::Kind::running; ++k) ctx.hand_.q += ctx.hand_.speed * 0.001;
  EXPECT_LE(ctx.hand_.q + 0.01, 0.0555) << "stopped where the fingers fill the opening";
  EXPECT_LT(ctx.hand_.q, 0.049) << "before the 1 cm a release opens on a table";
}

}  // namespace
}  // namespace lam
