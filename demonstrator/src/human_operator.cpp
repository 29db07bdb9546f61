#include "lam/demonstrator/human_operator.hpp"

#include <algorithm>
#include <cmath>
#include <optional>

#include "lam/demonstrator/human_reach.hpp"
#include "lam/demonstrator/tremor.hpp"

namespace lam::demonstrator {

struct HumanOperator::State {
  OperatorModel model;
  std::mt19937 rng;
  Tremor tremor;
  PrimitiveFactory robot;
  double clock = 0.0;                     ///< s, advanced by every tick of the operator's primitives
  std::optional<motion::Pose> intended;   ///< where the operator means the hand to be, tremor aside
  Eigen::Vector3d aside = Eigen::Vector3d::Zero();  ///< an unnecessary motion, added to the intention

  State(OperatorModel m, unsigned seed, PrimitiveFactory f) : model(std::move(m)), rng(seed), robot(std::move(f)) {
    tremor = Tremor(model.tremor, rng);
  }
  double uniform(double a, double b) { return std::uniform_real_distribution<double>(a, b)(rng); }
  bool chance(double p) { return uniform(0.0, 1.0) < p; }
  /// Commands the hand to where the operator means it, with the tremor and any wandering aside.
  void command(ArmDriver& arm, const motion::Pose& meant) {
    intended = meant;
    motion::Pose p = meant;
    p.position += tremor.at(clock) + aside;
    arm.command_pose(p);
  }
  /// Holds the hand where the operator last meant it (where it is, the first time).
  void hold(ArmDriver& arm) { command(arm, intended.value_or(arm.pose())); }
};

namespace {

using State = HumanOperator::State;

/// The robot's arm as the operator's hand moves it: every set point a primitive commands is the
/// operator's intention, and the hand trembles about it.
class OperatorArm : public ArmDriver {
 public:
  OperatorArm(ArmDriver& arm, State& state) : arm_(arm), state_(state) {}
  motion::Pose pose() const override { return arm_.pose(); }
  Eigen::Vector3d velocity() const override { return arm_.velocity(); }
  void command_pose(const motion::Pose& desired) override { state_.command(arm_, desired); }
  void command_force(const Eigen::Vector3d& force) override { arm_.command_force(force); }
  Eigen::Vector3d external_force() const override { return arm_.external_force(); }

 private:
  ArmDriver& arm_;
  State& state_;
};

/// The primitive's context with the operator's arm in place of the robot's.
class OperatorContext : public PrimitiveContext {
 public:
  OperatorContext(PrimitiveContext& c, State& state) : c_(c), arm_(c.arm(), state) {}
  ArmDriver& arm() override { return arm_; }
  HandDriver& hand() override { return c_.hand(); }
  const PerceivedObject* object(Role role, bool at_start) const override { return c_.object(role, at_start); }
  const PerceivedObject* seen(Role role) const override { return c_.seen(role); }
  std::vector<double> preshape(const std::string& name) const override { return c_.preshape(name); }
  std::optional<Eigen::Vector3d> goal() const override { return c_.goal(); }
  std::string default_preshape() const override { return c_.default_preshape(); }
  Role handled() const override { return c_.handled(); }
  bool grasped() const override { return c_.grasped(); }
  bool grasp_felt() const override { return c_.grasp_felt(); }
  std::optional<Held> held() const override { return c_.held(); }
  std::optional<DeclaredFrame> declared_frame(Role role) const override { return c_.declared_frame(role); }
  const RobotDecl* robot() const override { return c_.robot(); }
  std::string preshape_in_use() const override { return c_.preshape_in_use(); }
  void use_preshape(const std::string& name, double deeper) override { c_.use_preshape(name, deeper); }
  double preshape_deeper() const override { return c_.preshape_deeper(); }
  void lead_with(std::optional<Eigen::Vector3d> point) override { c_.lead_with(point); }
  std::optional<Eigen::Vector3d> fingers_lead() const override { return c_.fingers_lead(); }

 private:
  PrimitiveContext& c_;
  OperatorArm arm_;
};

/// An unnecessary motion: the hand drifts a little aside and comes back, on two minimum-jerk
/// halves.
class Wander {
 public:
  void draw(State& s, double start) {
    offset_ = Eigen::Vector3d::Zero();
    if (!s.chance(s.model.wander_probability)) return;
    const double a = s.uniform(0.0, 2.0 * M_PI), size = s.model.wander * s.uniform(0.5, 1.0);
    offset_ = size * Eigen::Vector3d(std::cos(a), std::sin(a), s.uniform(-0.3, 0.3)).normalized();
    start_ = start;
    duration_ = s.uniform(0.8, 1.6);
  }
  Eigen::Vector3d at(double t) const {
    const double u = (t - start_) / duration_;
    if (u <= 0.0 || u >= 1.0) return Eigen::Vector3d::Zero();
    return offset_ * (u < 0.5 ? minimum_jerk(2.0 * u) : 1.0 - minimum_jerk(2.0 * u - 1.0));
  }

 private:
  Eigen::Vector3d offset_ = Eigen::Vector3d::Zero();
  double start_ = 0.0, duration_ = 1.0;
};

/// The call with one argument set to a number or a symbol.
PrimitiveCall with_arg(PrimitiveCall call, const std::string& name, Value value) {
  std::erase_if(call.args, [&](const Argument& a) { return a.name == name; });
  call.args.push_back({name, std::move(value)});
  return call;
}

/// The operator's primitives share the operator and ask a robot primitive of the same name what
/// the primitive is for.
class OperatorPrimitive : public Primitive {
 public:
  OperatorPrimitive(std::shared_ptr<State> s, std::shared_ptr<Primitive> robot) : s_(std::move(s)), robot_(std::move(robot)) {}
  std::optional<Eigen::Vector3d> goal() const override { return robot_->goal(); }
  std::optional<motion::Pose> goal_pose() const override { return robot_->goal_pose(); }
  std::optional<std::string> unfinished(const PrimitiveContext& ctx) const override { return robot_->unfinished(ctx); }

 protected:
  std::shared_ptr<State> s_;
  std::shared_ptr<Primitive> robot_;
};

/// arm_move and arm_rotate: the operator reaches for the primitive's goal its own way.
class Reach : public OperatorPrimitive {
 public:
  using OperatorPrimitive::OperatorPrimitive;
  void start(const PrimitiveCall& call, PrimitiveContext& ctx) override {
    OperatorContext octx(ctx, *s_);
    robot_->start(call, octx);  // resolves the goal; it moves nothing yet
    goal_ = robot_->goal_pose();
    t_ = 0.0;
    max_force_ = call.number("max_force", 0.0);
    if (!goal_) return;
    const motion::Pose from = s_->intended.value_or(ctx.arm().pose());
    reach_ = HumanReach::plan(from, *goal_, s_->model, s_->rng);
    s_->aside.setZero();
  }
  PrimitiveStatus tick(PrimitiveContext& ctx, double dt) override {
    OperatorContext octx(ctx, *s_);
    if (!goal_) return robot_->tick(octx, dt);  // it says why there is no goal
    s_->clock += dt;
    t_ += dt;
    if (max_force_ > 0.0 && ctx.arm().external_force().norm() > max_force_) {
      // Something pushes back: a person stops where they feel it.
      s_->command(ctx.arm(), ctx.arm().pose());
      return PrimitiveStatus::done();
    }
    s_->command(ctx.arm(), reach_.at(t_));
    if (t_ < reach_.end()) return PrimitiveStatus::running();
    const bool there = (ctx.arm().pose().position - goal_->position).norm() < 0.01;
    return there || t_ > reach_.end() + 1.0 ? PrimitiveStatus::done() : PrimitiveStatus::running();
  }
  void stop(PrimitiveContext& ctx) override {
    if (goal_) s_->hold(ctx.arm());
  }

 private:
  std::optional<motion::Pose> goal_;
  HumanReach reach_;
  double t_ = 0.0, max_force_ = 0.0;
};

/// arm_move_periodic and arm_exert: the motion the primitive makes (a stroke, a press), at the
/// operator's varying pace, trembling, after a moment's reaction.
class Paced : public OperatorPrimitive {
 public:
  Paced(std::shared_ptr<State> s, std::shared_ptr<Primitive> robot, bool varies)
      : OperatorPrimitive(std::move(s), std::move(robot)), varies_(varies) {}
  void start(const PrimitiveCall& call, PrimitiveContext&) override {
    call_ = call;
    delay_ = s_->uniform(0.0, s_->model.reaction_max);
    pace_phase_ = s_->uniform(0.0, 2.0 * M_PI);
    started_ = false;
    t_ = 0.0;
  }
  PrimitiveStatus tick(PrimitiveContext& ctx, double dt) override {
    OperatorContext octx(ctx, *s_);
    s_->clock += dt;
    t_ += dt;
    if (t_ < delay_) {
      s_->hold(ctx.arm());
      return PrimitiveStatus::running();
    }
    if (!started_) {
      robot_->start(call_, octx);
      started_ = true;
    }
    // A person's rhythm drifts: ±15 % about the intended one, slowly.
    const double pace = varies_ ? 1.0 + 0.15 * std::sin(2.0 * M_PI * 0.3 * t_ + pace_phase_) : 1.0;
    return robot_->tick(octx, dt * pace);
  }
  void stop(PrimitiveContext& ctx) override {
    OperatorContext octx(ctx, *s_);
    if (started_) robot_->stop(octx);
    else s_->hold(ctx.arm());
  }

 private:
  bool varies_;
  PrimitiveCall call_;
  double delay_ = 0.0, pace_phase_ = 0.0, t_ = 0.0;
  bool started_ = false;
};

/// hand_preshape, hand_grasp, hand_release: the operator moves the fingers (thesis 3.1.1) at its
/// own speed after a moment, sometimes into another preshape first, while the arm it holds
/// trembles and now and then wanders.
class Fingers : public OperatorPrimitive {
 public:
  Fingers(std::shared_ptr<State> s, std::shared_ptr<Primitive> robot, std::shared_ptr<Primitive> detour)
      : OperatorPrimitive(std::move(s), std::move(robot)), detour_(std::move(detour)) {}
  void start(const PrimitiveCall& call, PrimitiveContext& ctx) override {
    call_ = call;
    if (call.name != "hand_preshape") {
      const double speed = with_standard_defaults(call).number("speed");  // the signature's default
      call_ = with_arg(call, "speed", Value{Quantity{speed * s_->uniform(s_->model.finger_speed_min, 1.0)}});
    }
    t_ = 0.0;
    delay_ = s_->uniform(0.0, s_->model.reaction_max);
    phase_ = Phase::waiting;
    wander_.draw(*s_, delay_);
    other_.reset();
    if (detour_ && ctx.robot() && s_->chance(s_->model.preshape_change_probability)) {
      const std::string meant = call.symbol("shape", ctx.default_preshape());
      std::vector<std::string> others = ctx.robot()->preshapes();
      std::erase(others, meant);
      if (!others.empty())
        other_ = with_arg(call, "shape", Value{Symbol{others[static_cast<std::size_t>(s_->uniform(0.0, 1.0) * others.size()) % others.size()]}});
    }
  }
  PrimitiveStatus tick(PrimitiveContext& ctx, double dt) override {
    OperatorContext octx(ctx, *s_);
    s_->clock += dt;
    t_ += dt;
    s_->aside = wander_.at(t_);
    s_->hold(ctx.arm());
    switch (phase_) {
      case Phase::waiting:
        if (t_ < delay_) return PrimitiveStatus::running();
        if (other_) {
          detour_->start(*other_, octx);
          phase_ = Phase::detour;
        } else {
          robot_->start(call_, octx);
          phase_ = Phase::meant;
        }
        return PrimitiveStatus::running();
      case Phase::detour: {
        const PrimitiveStatus status = detour_->tick(octx, dt);
        if (status.kind == PrimitiveStatus::Kind::running) return status;
        detour_->stop(octx);
        robot_->start(call_, octx);
        phase_ = Phase::meant;
        return PrimitiveStatus::running();
      }
      case Phase::meant: {
        const PrimitiveStatus status = robot_->tick(octx, dt);
        if (status.kind == PrimitiveStatus::Kind::done) s_->aside.setZero();
        return status;
      }
    }
    return PrimitiveStatus::running();
  }
  void stop(PrimitiveContext& ctx) override {
    OperatorContext octx(ctx, *s_);
    if (phase_ == Phase::detour) detour_->stop(octx);
    if (phase_ == Phase::meant) robot_->stop(octx);
    s_->aside.setZero();
    s_->hold(ctx.arm());
  }

 private:
  enum class Phase { waiting, detour, meant };
  std::shared_ptr<Primitive> detour_;
  PrimitiveCall call_;
  std::optional<PrimitiveCall> other_;
  Wander wander_;
  double t_ = 0.0, delay_ = 0.0;
  Phase phase_ = Phase::waiting;
};

}  // namespace

HumanOperator::HumanOperator(OperatorModel model, unsigned seed, PrimitiveFactory robot_primitives)
    : state_(std::make_shared<State>(std::move(model), seed, std::move(robot_primitives))) {}

HumanOperator::~HumanOperator() = default;

const OperatorModel& HumanOperator::model() const { return state_->model; }

std::shared_ptr<Primitive> HumanOperator::primitive(const std::string& name) {
  std::shared_ptr<Primitive> robot = state_->robot(name);
  if (!robot) return nullptr;
  if (name == "arm_move" || name == "arm_rotate") return std::make_shared<Reach>(state_, robot);
  if (name == "arm_move_periodic") return std::make_shared<Paced>(state_, robot, true);
  if (name == "arm_exert") return std::make_shared<Paced>(state_, robot, false);
  if (name == "hand_preshape") return std::make_shared<Fingers>(state_, robot, state_->robot(name));
  if (name == "hand_grasp" || name == "hand_release") return std::make_shared<Fingers>(state_, robot, nullptr);
  return robot;  // a plugin's own primitive: performed as the robot would
}

PrimitiveFactory HumanOperator::factory() {
  return [this](const std::string& name) { return primitive(name); };
}

}  // namespace lam::demonstrator
