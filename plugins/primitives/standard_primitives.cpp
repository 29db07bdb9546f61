#include "standard_primitives.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <optional>

#include <fmt/format.h>

#include "lam/core/goal_resolver.hpp"
#include "lam/core/grip.hpp"
#include "lam/core/motion/cartesian_dmp.hpp"
#include "lam/core/motion/periodic.hpp"

namespace lam::primitives {

namespace {

Eigen::Vector3d vector3(const PrimitiveCall& c, std::string_view name) {
  const Value* v = c.arg(name);
  if (!v || !v->vector()) return Eigen::Vector3d::Zero();
  const auto& e = v->vector()->elements;
  return {e.size() > 0 ? e[0].value : 0.0, e.size() > 1 ? e[1].value : 0.0, e.size() > 2 ? e[2].value : 0.0};
}


/// The object in a role as it is now: the hand's copy if the hand holds it (it turned with the
/// hand since the action's first picture), else as perceived.
std::optional<PerceivedObject> now(PrimitiveContext& ctx, std::string_view role_name) {
  const std::optional<Role> role = role_from_name(role_name);
  if (const std::optional<PrimitiveContext::Held> in_hand = ctx.held(); in_hand && role == in_hand->role) return in_hand->now;
  const PerceivedObject* o = role ? ctx.object(*role, false) : nullptr;
  return o ? std::optional<PerceivedObject>(*o) : std::nullopt;
}

/// Which way an object's own x axis points about the vertical (0 for no object).
double axes_heading(const std::optional<PerceivedObject>& o) { return o ? own_heading(*o) : 0.0; }

/// A guarded motion (any motion primitive's `max_force`): it stops where the force from outside on
/// the hand, or on what it holds, passes the limit.
class ForceGuard {
 public:
  void start(const PrimitiveCall& call) {
    const Value* limit = call.arg("max_force");  // no default: an unguarded motion
    limit_ = limit && limit->quantity() ? limit->quantity()->value : 0.0;
  }
  bool tripped(const ArmDriver& arm) const { return limit_ > 0.0 && arm.external_force().norm() > limit_; }

 private:
  double limit_ = 0.0;
};

/// Runs a Cartesian DMP to a goal pose, then lets the arm settle.
class DmpMotion {
 public:
  void start(const motion::Pose& from, const motion::Pose& to, double duration, bool bulge, ArmDriver& arm) {
    std::array<std::vector<double>, 3> weights;
    if (bulge) weights[2] = motion::half_sine_weights(10, -30.0);
    dmp_.emplace(from, to, duration, weights);
    dmp_->join(from.position, arm.velocity());  // joining: continue the motion before
    duration_ = duration;
    goal_ = to;
  }
  /// A turn in place by the whole of `turn`.
  void start_turn(const motion::Pose& from, const Eigen::AngleAxisd& turn, double duration, ArmDriver& arm) {
    dmp_.emplace(from, turn, duration);
    dmp_->join(from.position, arm.velocity());
    duration_ = duration;
    goal_ = {from.position, Eigen::Quaterniond(turn) * from.orientation};
  }
  /// A turn by the whole of `turn` about `pivot`: the hand goes round it.
  void start_turn(const motion::Pose& from, const Eigen::AngleAxisd& turn, const Eigen::Vector3d& pivot,
                  double duration) {
    dmp_.emplace(from, turn, pivot, duration);
    duration_ = duration;
    goal_ = {pivot + turn * (from.position - pivot), Eigen::Quaterniond(turn) * from.orientation};
  }
  PrimitiveStatus tick(ArmDriver& arm, double dt) {
    arm.command_pose(dmp_->step(dt));
    const bool settled = dmp_->time() >= duration_ && (dmp_->reached(1e-3) || dmp_->time() >= duration_ + 1.0);
    return settled ? PrimitiveStatus::done() : PrimitiveStatus::running();
  }
  void hold(ArmDriver& arm) const { arm.command_pose(arm.pose()); }
  /// The motion's own time is up (it may still be settling).
  bool elapsed() const { return dmp_ && dmp_->time() >= duration_; }
  const motion::Pose& goal() const { return goal_; }

 private:
  std::optional<motion::CartesianDmp> dmp_;
  double duration_ = 1.0;
  motion::Pose goal_;
};

class ArmMove : public Primitive {
 public:
  void start(const PrimitiveCall& given, PrimitiveContext& ctx) override {
    const PrimitiveCall call = with_standard_defaults(given);
    error_.clear();
    unreachable_ = false;
    main_to_.reset();
    legs_.clear();
    const std::string target = call.symbol("target");
    const RobotDecl* robot = ctx.robot();
    const Eigen::Vector3d base = robot ? robot->base() : Eigen::Vector3d::Zero();
    GoalRequest r;
    r.target_name = target;
    r.initial = call.symbol("pose") == "initial";
    r.hand = ctx.arm().pose();
    r.in_hand = ctx.held();
    r.base = base;
    // The object a role names (a value, or the argument `key`), as perceived now.
    const auto seen_role = [&](const Value& v) -> std::optional<PerceivedObject> {
      const std::optional<Role> role = v.symbol() ? role_from_name(v.symbol()->name) : std::nullopt;
      const PerceivedObject* o = role ? ctx.object(*role, false) : nullptr;
      return o ? std::optional<PerceivedObject>(*o) : std::nullopt;
    };
    const auto seen = [&](std::string_view key) -> std::optional<PerceivedObject> {
      const Value* v = call.arg(key);
      return v ? seen_role(*v) : std::nullopt;
    };
    if (target == "free") {
      // arm_move(free) goes back to where the hand starts, above the middle of the workspace.
      r.target = GoalRequest::Target::free;
      r.place = base + (robot ? *robot : RobotDecl{}).start();
    } else if (target == "goal") {
      const auto g = ctx.goal();
      if (!g) {
        error_ = "arm_move(goal): the invocation gives no goal and the action no shift";
        return;
      }
      r.target = GoalRequest::Target::goal;
      r.place = *g;
      main_to_ = *g;
      const PerceivedObject* main = ctx.object(Role::main, true);
      r.place_top = g->z() + (main ? main->top - main->position.z() : 0.0);  // main's top, once there
    } else {
      const std::optional<Role> role = role_from_name(target);
      const PerceivedObject* o = role ? ctx.object(*role, r.initial) : nullptr;
      if (!o) {
        error_ = fmt::format("arm_move({}): the {} object is not seen", target, target);
        return;
      }
      r.target = GoalRequest::Target::object;
      r.object = *o;
      if (const PerceivedObject* now = ctx.object(*role, false)) r.object_now = *now;
      r.declared = ctx.declared_frame(*role);
      r.target_in_hand = r.in_hand && r.in_hand->role == *role;
    }
    r.over = seen("over");
    if (const Call* over = call.arg("from")->call()) {
      // from = over(R): R's x and y at the target's top, from the target's centre frame.
      if (r.over) {
        error_ = fmt::format("arm_move({}): over = {} and from = {} both say where: give one", target,
                             call.symbol("over"), to_string(*over));
        return;
      }
      r.over = seen_role(over->args.at(0).value);
      if (!r.over) {
        error_ = fmt::format("arm_move({}, from = {}): the {} object is not seen", target, to_string(*over),
                             to_string(over->args.at(0).value));
        return;
      }
      r.from = "center";
    } else {
      r.from = call.symbol("from");
    }
    if (const std::string held = call.symbol("held"); !held.empty()) r.held_point = held;
    r.offset = vector3(call, "offset");
    if (const Call* line = call.arg("axes")->call()) {
      // axes = line(A, B): the line from A's centre (or the base) to B's, as perceived now.
      r.axes = GoalRequest::Axes::line;
      GoalRequest::Line l;
      l.text = to_string(*line);
      for (std::size_t end = 0; end < 2; ++end) {
        const Value& v = line->args.at(end).value;
        const std::optional<PerceivedObject> o = seen_role(v);
        if (!o && to_string(v) != "base") {
          error_ = fmt::format("arm_move({}, axes = {}): the {} object is not seen", target, l.text, to_string(v));
          return;
        }
        (end == 0 ? l.from : l.to) = o ? o->position : base;
      }
      r.line = l;
    } else {
      const std::string axes = call.symbol("axes");
      r.axes = axes == "own" ? GoalRequest::Axes::own : axes == "hand" ? GoalRequest::Axes::hand : GoalRequest::Axes::world;
    }
    r.along = vector3(call, "along");
    r.away_from = seen("away_from");
    r.toward = seen("toward");
    if (const Value* v = call.arg("bring"); v && v->symbol()) {
      // What the hand brings, from this tick's picture: an earlier column may have moved it
      // (push_from_to pushes the apple off the box first). The other objects the action names
      // may stand in its way.
      const std::optional<Role> role = role_from_name(v->symbol()->name);
      if (const PerceivedObject* o = role ? ctx.seen(*role) : nullptr) r.bring = *o;
      const std::optional<Role> to = role_from_name(target);
      for (const Role other : kAllRoles) {
        if (other == role || other == to || other == Role::manipulator || is_support(other)) continue;
        if (r.in_hand && r.in_hand->role == other) continue;
        if (const PerceivedObject* o = ctx.seen(other)) r.in_the_way.push_back(*o);
      }
      if (robot) r.inner_reach = robot->start().head<2>().norm();
    }
    r.facing = seen("facing");
    r.bearing = seen("bearing");
    if (const Value* heading = call.arg("heading"); heading && heading->quantity()) r.heading = heading->quantity()->value;
    // The robot's posture preference: a heading as any other, from the x axis of the call's axes.
    if (call.symbol("prefer") == "tip") r.heading = (robot ? *robot : RobotDecl{}).tip_heading();
    if (const double extra = call.number("yaw"); extra != 0.0) r.yaw = extra;
    if (robot) r.grasp_height = robot->preshape_height(ctx.preshape_in_use());
    if (robot) r.grasp_centre = robot->preshape_centre(ctx.preshape_in_use());
    if (robot) r.open_side = robot->preshape_opens(ctx.preshape_in_use());
    r.fingers_deeper = ctx.preshape_deeper();
    if (const std::optional<HandDriver::FingerReach> reach = ctx.hand().finger_reach()) {
      r.hand_out = reach->out;
      r.palm_out = reach->palm_out;
      r.palm_depth = reach->palm - (r.grasp_centre ? r.grasp_centre->z() : 0.0);
    }
    r.fingers_lead = ctx.fingers_lead();
    r.aim_tcp = call.symbol("aim") == "tcp";
    const ResolvedGoal resolved = resolve_goal(r);
    if (!resolved.error.empty()) {
      error_ = resolved.error;
      return;
    }
    const motion::Pose goal = resolved.pose;
    const double reach = (robot ? *robot : RobotDecl{}).reach();
    if (const double from_base = (goal.position - base).head<2>().norm(); from_base > reach) {
      // Where the target is cannot change by trying again: the action fails at once.
      const std::string what = r.target == GoalRequest::Target::object
                                   ? r.object->name
                                   : fmt::format("({:.2f}, {:.2f}, {:.2f})", goal.position.x(), goal.position.y(),
                                                 goal.position.z());
      error_ = fmt::format("arm_move({}) to {}: {:.2f} m from the base, the arm reaches {:.2f} m", target, what,
                           from_base, reach);
      unreachable_ = true;
      return;
    }
    const double distance = (goal.position - ctx.arm().pose().position).norm();
    double duration = call.number("duration");
    if (duration <= 0.0) duration = std::max(0.8, distance / 0.15);  // about 15 cm/s
    const bool bulge = call.symbol("dmp") == "half_sine";
    // Round what stands in the way (bring): through the via points, the duration shared between
    // the legs by their lengths.
    std::vector<Eigen::Vector3d> points = resolved.via;
    points.push_back(goal.position);
    std::vector<double> lengths;
    for (std::size_t k = 0; k < points.size(); ++k)
      lengths.push_back((points[k] - (k == 0 ? ctx.arm().pose().position : points[k - 1])).norm());
    const double length = std::accumulate(lengths.begin(), lengths.end(), 0.0);
    for (std::size_t k = 0; k < points.size(); ++k) {
      const double share = length < 1e-9 ? 1.0 / static_cast<double>(points.size()) : lengths[k] / length;
      const double leg = points.size() == 1 ? duration : std::max(duration * share, 0.3);
      legs_.push_back({{points[k], goal.orientation}, leg, bulge});
    }
    next_leg(ctx.arm());
    guard_.start(call);
    const Value* enter = call.arg("enter");  // no default: a move that need not go in
    enter_ = enter && enter->quantity() ? enter->quantity()->value : 0.0;
    target_ = target;
    target_role_ = role_from_name(target);
  }
  PrimitiveStatus tick(PrimitiveContext& ctx, double dt) override {
    if (!error_.empty()) return unreachable_ ? PrimitiveStatus::impossible(error_) : PrimitiveStatus::failed(error_);
    if (!legs_.empty() && motion_.elapsed()) next_leg(ctx.arm());  // at a via point: on without settling
    PrimitiveStatus status = motion_.tick(ctx.arm(), dt);
    // A guarded move stops where something pushes back harder than it may.
    const double force = ctx.arm().external_force().norm();
    if (guard_.tripped(ctx.arm())) {
      motion_.hold(ctx.arm());
      status = PrimitiveStatus::done();
    }
    if (status.kind != PrimitiveStatus::Kind::done) return status;
    // The hand at the goal has brought main there (thesis Table 2.6: "pushed to the goal
    // position"), or it slipped from under the hand on the way (thesis Figure 4.3).
    if (auto off = off_goal(ctx)) return PrimitiveStatus::failed("arm_move(goal): " + *off);
    if (enter_ <= 0.0) return status;
    // What the hand holds must have gone into the target (a spoon into a cup), not been held
    // back on it (on the rim).
    const std::optional<PrimitiveContext::Held> in_hand = ctx.held();
    const PerceivedObject* t = target_role_ ? ctx.object(*target_role_, false) : nullptr;
    if (!in_hand || !t) return status;
    const double under = t->top - bottom_of(in_hand->now);
    if (under >= enter_) return status;
    return PrimitiveStatus::failed(fmt::format("arm_move({}) was held back: {} got {:.1f} cm under {}'s top, it must go "
                                               "{:.1f} cm in (the force on the hand is {:.1f} N)",
                                               target_, in_hand->now.name, under * 100, t->name, enter_ * 100, force));
  }
  void stop(PrimitiveContext& ctx) override {
    if (error_.empty()) motion_.hold(ctx.arm());
  }
  std::optional<Eigen::Vector3d> goal() const override {
    if (!error_.empty()) return std::nullopt;
    return motion_.goal().position;
  }
  std::optional<motion::Pose> goal_pose() const override {
    if (!error_.empty()) return std::nullopt;
    return legs_.empty() ? motion_.goal() : legs_.back().to;
  }
  std::optional<std::string> unfinished(const PrimitiveContext& ctx) const override { return off_goal(ctx); }

 private:
  /// arm_move(goal): how far main is from where it goes, in words, when that is too far.
  std::optional<std::string> off_goal(const PrimitiveContext& ctx) const {
    const PerceivedObject* main = main_to_ ? ctx.seen(Role::main) : nullptr;
    if (!main) return std::nullopt;
    const double off = (main->position - *main_to_).head<2>().norm();
    if (off <= kGoalTolerance) return std::nullopt;
    return fmt::format("{} is {:.1f} cm from the goal, it did not come with the hand", main->name, off * 100);
  }

  /// A straight leg of a move through via points; each starts when the one before's time is up.
  struct Leg {
    motion::Pose to;
    double duration = 0.0;
    bool bulge = false;
  };
  void next_leg(ArmDriver& arm) {
    const Leg leg = legs_.front();
    legs_.erase(legs_.begin());
    motion_.start(arm.pose(), leg.to, leg.duration, leg.bulge, arm);
  }
  DmpMotion motion_;
  std::vector<Leg> legs_;  ///< the legs still to go, after the one running
  std::string error_;
  bool unreachable_ = false;
  ForceGuard guard_;
  double enter_ = 0.0;
  std::string target_;
  std::optional<Role> target_role_;
  std::optional<Eigen::Vector3d> main_to_;  ///< arm_move(goal): where main's centre goes
  /// How far main's centre may end from the goal: more is the object slipping or left behind, not
  /// the hand's own settling (millimetres), the picture's noise or the fingers bending back under
  /// the drag (2 cm behind the palm, dragging a 400 g box in the simulation: docs/dsl.md).
  static constexpr double kGoalTolerance = 0.03;  // m
};

class ArmMovePeriodic : public Primitive {
 public:
  void start(const PrimitiveCall& given, PrimitiveContext& ctx) override {
    const PrimitiveCall call = with_standard_defaults(given);
    Eigen::Vector3d a = vector3(call, "a"), b = vector3(call, "b");
    if (const std::string along = call.symbol("along"); !along.empty()) {
      // In the object's axes: a saw stroke along the blade, whichever way the knife lies.
      const Eigen::AngleAxisd turn(axes_heading(now(ctx, along)), Eigen::Vector3d::UnitZ());
      a = turn * a;
      b = turn * b;
    }
    motion_ = {ctx.arm().pose().position, a, b, call.number("omega")};
    pose_ = ctx.arm().pose();
    duration_ = call.number("duration");
    t_ = 0.0;
    guard_.start(call);
  }
  PrimitiveStatus tick(PrimitiveContext& ctx, double dt) override {
    if (guard_.tripped(ctx.arm())) {
      stop(ctx);
      return PrimitiveStatus::done();
    }
    t_ += dt;
    motion::Pose p = pose_;
    p.position = motion_.at(t_);
    ctx.arm().command_pose(p);
    return t_ >= duration_ ? PrimitiveStatus::done() : PrimitiveStatus::running();
  }
  void stop(PrimitiveContext& ctx) override { ctx.arm().command_pose(ctx.arm().pose()); }

 private:
  motion::PeriodicMotion motion_;
  motion::Pose pose_;
  double duration_ = 1.0, t_ = 0.0;
  ForceGuard guard_;
};

class ArmRotate : public Primitive {
 public:
  void start(const PrimitiveCall& given, PrimitiveContext& ctx) override {
    const PrimitiveCall call = with_standard_defaults(given);
    Eigen::Vector3d axis = vector3(call, "axis").normalized();
    const std::string axes = call.symbol("axes");  // not given with along (the signature excludes it)
    if (const std::string along = call.symbol("along"); !along.empty()) {
      // In the object's axes: x along it (a spoon's from its handle to its head), z up.
      axis = Eigen::AngleAxisd(axes_heading(now(ctx, along)), Eigen::Vector3d::UnitZ()) * axis;
    } else if (axes == "hand") {
      axis = ctx.arm().pose().orientation * axis;
    } else if (axes == "base") {
      // x along the horizontal line from the robot's base to the hand, z up.
      const RobotDecl* robot = ctx.robot();
      const Eigen::Vector3d out = ctx.arm().pose().position - (robot ? robot->base() : Eigen::Vector3d::Zero());
      axis = Eigen::AngleAxisd(std::atan2(out.y(), out.x()), Eigen::Vector3d::UnitZ()) * axis;
    }
    double angle = call.number("angle");
    error_.clear();
    if (const std::string toward = call.symbol("toward"); !toward.empty()) {
      // Of the turn and its mirror, the one after which the hand's approach points more towards
      // that object: the hand tipped to take something from the side comes from away from it.
      const std::optional<PerceivedObject> o = now(ctx, toward);
      if (!o) {
        error_ = fmt::format("arm_rotate(toward = {}): the {} object is not seen", toward, toward);
        return;
      }
      const motion::Pose& hand = ctx.arm().pose();
      const Eigen::Vector3d to = o->position - hand.position;
      const auto approach = [&](double a) { return Eigen::AngleAxisd(a, axis) * (hand.orientation * Eigen::Vector3d::UnitZ()); };
      if (approach(-angle).dot(to) > approach(angle).dot(to)) angle = -angle;
    }
    double duration = call.number("duration");
    if (duration <= 0.0) duration = std::max(0.8, std::abs(angle) / (M_PI / 3));  // 60°/s
    // The whole angle, the way it says: a lid is turned 200° anticlockwise, not 160° back.
    const Eigen::AngleAxisd turn(angle, axis);
    if (const std::string about = call.symbol("about"); !about.empty()) {
      // About that object's middle: a scoop lying in a bowl tips up in place instead of swinging
      // round the hand that holds it by its handle.
      const std::optional<PerceivedObject> o = now(ctx, about);
      if (!o) {
        error_ = fmt::format("arm_rotate(about = {}): the {} object is not seen", about, about);
        return;
      }
      motion_.start_turn(ctx.arm().pose(), turn, o->position, duration);
    } else {
      motion_.start_turn(ctx.arm().pose(), turn, duration, ctx.arm());
    }
    guard_.start(call);
  }
  PrimitiveStatus tick(PrimitiveContext& ctx, double dt) override {
    if (!error_.empty()) return PrimitiveStatus::failed(error_);
    if (guard_.tripped(ctx.arm())) {
      motion_.hold(ctx.arm());
      return PrimitiveStatus::done();
    }
    return motion_.tick(ctx.arm(), dt);
  }
  void stop(PrimitiveContext& ctx) override { motion_.hold(ctx.arm()); }
  std::optional<motion::Pose> goal_pose() const override {
    if (!error_.empty()) return std::nullopt;
    return motion_.goal();
  }

 private:
  DmpMotion motion_;
  ForceGuard guard_;
  std::string error_;  ///< why it cannot turn (an object it names is not seen)
};

class ArmExert : public Primitive {
 public:
  void start(const PrimitiveCall& given, PrimitiveContext& ctx) override {
    const PrimitiveCall call = with_standard_defaults(given);
    force_ = vector3(call, "force");
    duration_ = call.number("duration");
    t_ = 0.0;
    ctx.arm().command_force(force_);
  }
  PrimitiveStatus tick(PrimitiveContext& ctx, double dt) override {
    t_ += dt;
    if (duration_ <= 0.0) return PrimitiveStatus::done();  // stays in effect for the transition
    if (t_ < duration_) return PrimitiveStatus::running();
    ctx.arm().command_force(Eigen::Vector3d::Zero());
    return PrimitiveStatus::done();
  }
  void stop(PrimitiveContext& ctx) override {
    if (duration_ > 0.0) ctx.arm().command_force(Eigen::Vector3d::Zero());
  }

 private:
  Eigen::Vector3d force_ = Eigen::Vector3d::Zero();
  double duration_ = 0.0, t_ = 0.0;
};

/// How far the fingers may reach out from the grasp axis to go down into an open vessel the
/// handled object lies in (an object of the action's that has a floor): the opening's half width,
/// less how far the object lies off the vessel's axis and a clearance. Nothing when it lies in none.
struct RoomInVessel {
  double room = 0.0;
  std::string vessel, object;
};
std::optional<RoomInVessel> room_in_vessel(const PrimitiveContext& ctx) {
  constexpr double kClearance = 0.005;  // m
  // What the hand holds is where the latest picture sees it (it moved since the aimed-by one).
  const std::optional<PrimitiveContext::Held> in_hand = ctx.held();
  const PerceivedObject* o = in_hand && in_hand->role == ctx.handled() ? &in_hand->now : ctx.object(ctx.handled(), false);
  if (!o) return std::nullopt;
  std::optional<RoomInVessel> tightest;
  for (Role role : kAllRoles) {
    const PerceivedObject* v = ctx.object(role, false);
    if (!v || !v->floor || v->name == o->name) continue;
    const double off = (o->position - v->position).head<2>().norm();
    if (off >= v->opening || bottom_of(*o) >= v->top) continue;  // not in it
    const double room = v->opening - off - kClearance;
    if (!tightest || room < tightest->room) tightest = RoomInVessel{room, v->name, o->name};
  }
  return tightest;
}

/// The grasp types that strike rather than take (thesis 2.1.2.3's point, to poke and flick with
/// one finger out; the fist, to punch): what meets the target is the fingers' leading point, not
/// the grasp centre between open fingers, which for them is empty space.
bool strikes(std::string_view grasp_type) { return grasp_type == "point" || grasp_type == "fist"; }

/// Puts the hand in a preshape. When what it is to take lies in an open vessel, the fingers then
/// narrow from the preshape, the way the robot says it narrows (else as it closes), until they
/// fit through the opening: a hand opened wider than the vessel would come down on its rim. A hand
/// shaped to strike says how far its fingers lead past the grasp centre, where they reach in the
/// posture (HandDriver::finger_reach), so that moves aim them, not the grasp centre.
class HandPreshape : public Primitive {
 public:
  void start(const PrimitiveCall& call, PrimitiveContext& ctx) override {
    const std::string shape = call.symbol("shape", ctx.default_preshape());
    q_ = ctx.preshape(shape);
    error_ = q_.empty() ? fmt::format("the robot has no preshape '{}'", shape) : std::string();
    if (error_.empty()) {
      ctx.hand().command_positions(q_, 1.0);
      ctx.use_preshape(shape);
      if (ctx.robot()) narrowing_dir_ = ctx.robot()->narrowing(shape, q_.size());
      joints_ = ctx.hand().joints();
    }
    t_ = 0.0;
    narrowed_ = 0.0;
    narrowing_ = false;
  }
  PrimitiveStatus tick(PrimitiveContext& ctx, double dt) override {
    if (!error_.empty()) return PrimitiveStatus::failed(error_);
    t_ += dt;
    if (narrowing_) return narrow(ctx, dt);
    const auto q = ctx.hand().positions();
    double worst = 0.0;
    for (std::size_t j = 0; j < q.size() && j < q_.size(); ++j) worst = std::max(worst, std::abs(q[j] - q_[j]));
    if (worst >= 0.01 && t_ <= 4.0) return PrimitiveStatus::running();
    room_ = room_in_vessel(ctx);
    const std::optional<HandDriver::FingerReach> reach = ctx.hand().finger_reach();
    if (reach && strikes(ctx.preshape_in_use())) ctx.lead_with(reach->lead);
    if (!room_ || !reach || reach->out <= room_->room || narrowing_dir_.empty()) return PrimitiveStatus::done();
    preshape_down_ = reach->down();
    narrowing_ = true;
    return PrimitiveStatus::running();
  }
  void stop(PrimitiveContext& ctx) override { ctx.hand().command_positions(ctx.hand().positions(), 1.0); }

 private:
  /// One step of closing from the preshape: at 0.5 rad/s (a sliding finger: 5 cm/s), until the
  /// fingers fit or every joint is at its limit.
  PrimitiveStatus narrow(PrimitiveContext& ctx, double dt) {
    const std::optional<HandDriver::FingerReach> reach = ctx.hand().finger_reach();
    if (!reach || reach->out <= room_->room) return finish(ctx, reach);
    if (t_ > 10.0) return too_wide(ctx, *reach);
    narrowed_ += dt;
    std::vector<double> q = q_;
    bool moves = false;  // some joint that narrows is not yet at its limit
    for (std::size_t j = 0; j < q.size() && j < joints_.size() && j < narrowing_dir_.size(); ++j) {
      const HandJoint& joint = joints_[j];
      const double speed = joint.kind == HandJoint::Kind::revolute ? 0.5 : 0.05;
      const double lo = std::min(joint.lower, joint.upper), hi = std::max(joint.lower, joint.upper);
      q[j] = std::clamp(q_[j] + narrowing_dir_[j] * speed * narrowed_, lo, hi);
      moves = moves || (narrowing_dir_[j] != 0.0 && q[j] > lo && q[j] < hi);
    }
    if (!moves) return too_wide(ctx, *reach);
    ctx.hand().command_positions(q, 1.0);
    return PrimitiveStatus::running();
  }

  PrimitiveStatus finish(PrimitiveContext& ctx, const std::optional<HandDriver::FingerReach>& reach) {
    ctx.hand().command_positions(ctx.hand().positions(), 1.0);  // where they fit, not where the last step aimed
    if (reach) ctx.use_preshape(ctx.preshape_in_use(), std::max(0.0, reach->down() - preshape_down_));
    return PrimitiveStatus::done();
  }

  /// Narrowed as far as it goes, the hand would still come down on the rim: trying again cannot
  /// change that.
  PrimitiveStatus too_wide(PrimitiveContext& ctx, const HandDriver::FingerReach& reach) {
    ctx.hand().command_positions(ctx.hand().positions(), 1.0);
    return PrimitiveStatus::impossible(fmt::format(
        "hand_preshape({}): the fingers do not fit into {} to take {}: narrowed as far as they go, they reach "
        "{:.1f} cm from the grasp axis, and the opening leaves {:.1f} cm",
        ctx.preshape_in_use(), room_->vessel, room_->object, reach.out * 100, room_->room * 100));
  }

  std::vector<double> q_, narrowing_dir_;  ///< the preshape, and how it narrows
  std::vector<HandJoint> joints_;
  std::string error_;
  double t_ = 0.0, narrowed_ = 0.0, preshape_down_ = 0.0;
  bool narrowing_ = false;
  std::optional<RoomInVessel> room_;
};

/// Closes (grasp) or opens (release) the fingers by velocity until the sensors say so. Each joint
/// moves as the preshape in use says it closes (a three-finger hand's pinch may turn its proximal
/// joints in and its distal ones out, so the fingertips meet level; a parallel gripper's fingers
/// slide together);
/// the leading joint tells how far the hand has gone.
class HandMove : public Primitive {
 public:
  explicit HandMove(bool close) : close_(close) {}
  void start(const PrimitiveCall& call, PrimitiveContext& ctx) override {
    const double speed = with_standard_defaults(call).number("speed") * (close_ ? 1.0 : -1.0);
    joints_ = ctx.hand().joints();
    const std::vector<double> closing =
        ctx.robot() ? ctx.robot()->closing(ctx.preshape_in_use(), joints_.size()) : std::vector<double>(joints_.size(), 1.0);
    qdot_.clear();
    for (double c : closing) qdot_.push_back(speed * c);
    lead_ = leading_joint(closing);
    ctx.hand().command_velocities(qdot_, close_ ? HandDriver::Motion::closing : HandDriver::Motion::opening);
    start_ = ctx.hand().positions();
    t_ = 0.0;
    holding_ = false;
    room_ = close_ ? std::nullopt : room_in_vessel(ctx);
  }
  PrimitiveStatus tick(PrimitiveContext& ctx, double dt) override {
    t_ += dt;
    if (close_ && ctx.grasped()) return finish(ctx);
    if (close_) {
      // The fingers stop where the sensor first feels the grasp and squeeze there while it is
      // confirmed; if the feeling goes (a knock, not a grasp), they close on.
      const bool felt = ctx.grasp_felt();
      if (felt && !holding_) ctx.hand().stop_fingers();
      if (!felt && holding_) ctx.hand().command_velocities(qdot_, HandDriver::Motion::closing);
      holding_ = felt;
      if (felt) return PrimitiveStatus::running();
    }
    const auto q = ctx.hand().positions();
    const bool leads = lead_ >= 0 && static_cast<std::size_t>(lead_) < q.size() && static_cast<std::size_t>(lead_) < start_.size();
    const double moved = leads ? std::abs(q[lead_] - start_[lead_]) : 0.0;
    if (!close_ && !ctx.grasped() && leads && moved > release_travel(joints_[lead_].kind)) return finish(ctx);
    // Letting go inside a vessel, the fingers open no wider than its opening: they must come out.
    if (!close_ && !ctx.grasped() && room_) {
      const std::optional<HandDriver::FingerReach> reach = ctx.hand().finger_reach();
      if (reach && reach->out >= room_->room) return finish(ctx);
    }
    const bool end = leads && at_limit(joints_[lead_], q[lead_], qdot_[lead_]);
    return end || t_ > 5.0 ? finish(ctx) : PrimitiveStatus::running();
  }
  /// Ended from outside: a grasp stops where it is; a release the relations have overtaken (the
  /// hand no longer touches what it let go, and the next column's motion begins) still opens as
  /// far as it would have, so that what it let go falls free instead of against the fingers —
  /// except inside a vessel, where they open no wider than they are.
  void stop(PrimitiveContext& ctx) override {
    std::vector<double> q = ctx.hand().positions();
    const bool leads = lead_ >= 0 && static_cast<std::size_t>(lead_) < q.size() && static_cast<std::size_t>(lead_) < start_.size();
    if (close_ || room_ || !leads || qdot_[lead_] == 0.0) return ctx.hand().stop_fingers();
    const double left = release_travel(joints_[lead_].kind) - std::abs(q[lead_] - start_[lead_]);
    if (left <= 0.0) return ctx.hand().stop_fingers();
    const double scale = left / std::abs(qdot_[lead_]);
    for (std::size_t j = 0; j < q.size() && j < qdot_.size() && j < joints_.size(); ++j) {
      const double lo = std::min(joints_[j].lower, joints_[j].upper), hi = std::max(joints_[j].lower, joints_[j].upper);
      q[j] = std::clamp(q[j] + qdot_[j] * scale, lo, hi);
    }
    ctx.hand().command_positions(q, std::abs(qdot_[lead_]));
  }

 private:
  PrimitiveStatus finish(PrimitiveContext& ctx) {
    ctx.hand().stop_fingers();
    return PrimitiveStatus::done();
  }
  bool close_;
  std::vector<HandJoint> joints_;
  std::vector<double> qdot_, start_;
  int lead_ = -1;
  double t_ = 0.0;
  bool holding_ = false;  ///< closing: stopped where the grasp is felt, until it is confirmed
  std::optional<RoomInVessel> room_;  ///< opening: the vessel the fingers let go in, if any
};

}  // namespace

std::unique_ptr<Primitive> make(const std::string& name) {
  if (name == "arm_move") return std::make_unique<ArmMove>();
  if (name == "arm_move_periodic") return std::make_unique<ArmMovePeriodic>();
  if (name == "arm_rotate") return std::make_unique<ArmRotate>();
  if (name == "arm_exert") return std::make_unique<ArmExert>();
  if (name == "hand_preshape") return std::make_unique<HandPreshape>();
  if (name == "hand_grasp") return std::make_unique<HandMove>(true);
  if (name == "hand_release") return std::make_unique<HandMove>(false);
  return nullptr;
}

void register_all(PluginRegistrar& registrar) {
  const PrimitiveCatalog catalog = PrimitiveCatalog::standard();
  for (const std::string& name : catalog.names())
    registrar.add_primitive(*catalog.find(name), [name] { return make(name); });
}

}  // namespace lam::primitives
