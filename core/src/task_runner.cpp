#include "lam/core/task_runner.hpp"

#include <algorithm>
#include <cmath>
#include <set>
#include <stdexcept>

#include <fmt/format.h>

#include "lam/core/motion/cartesian_dmp.hpp"
#include "lam/core/rules.hpp"
#include "lam/core/sec_extraction.hpp"

namespace lam {

namespace {

constexpr const char* kHand = "hand";

RuleThresholds thresholds(const RobotDecl& robot) {
  RuleThresholds d;
  d.d11 = robot.number("d11", d.d11);
  d.d21 = robot.number("d21", d.d21);
  d.d51 = robot.number("d51", d.d51);
  d.d52 = robot.number("d52", d.d52);
  d.d61 = robot.number("d61", d.d61);
  d.d62 = robot.number("d62", d.d62);
  d.d71 = robot.number("d71", d.d71);
  d.d72 = robot.number("d72", d.d72);
  d.d81 = robot.number("d81", d.d81);
  d.d91 = robot.number("d91", d.d91);
  return d;
}

/// Distance from a point to an object's bounding box (0 inside it).
double point_distance(const Eigen::Vector3d& p, const PerceivedObject& o) {
  return ((p - o.position).cwiseAbs() - o.extent).cwiseMax(0.0).norm();
}

/// One invocation running on the backend: the engine's world and the primitives' context.
class ActionWorld : public ExecutionWorld, public PrimitiveContext {
 public:
  ActionWorld(const ActionDef& action, const std::map<Role, std::string>& objects, const Invocation& inv,
              const RunInputs& in, Backend& backend, const PrimitiveFactory& primitives, const SensorSet& sensors,
              const RunSettings& settings, Trace* trace, int index, double& next_sample)
      : action_(action), objects_(objects), inv_(inv), in_(in), backend_(backend), primitives_(primitives),
        sensors_(sensors), settings_(settings), trace_(trace), index_(index), next_sample_(next_sample),
        d_(thresholds(*in.robot)) {
    for (const SecRow& r : action.sec.rows()) rows_.push_back({r.pair, object_of(r.pair.a), object_of(r.pair.b)});
    // Rows that describe one object pair (same-object roles, or roles bound to one object) are
    // one relation: detect it with all their rules together.
    for (const Row& r : rows_) {
      std::vector<int> rules;
      for (const Row& o : rows_) {
        const bool same = (o.a == r.a && o.b == r.b) || (o.a == r.b && o.b == r.a);
        const RowRules* own = action.rules_for(o.pair);
        if (same && own) rules.insert(rules.end(), own->rules.begin(), own->rules.end());
      }
      pair_rules_.push_back(std::move(rules));
    }
    snapshot_ = backend_.perception().perceive();
    start_orientation_ = backend_.arm().pose().orientation;
    initial_ = snapshot_;
    latest_ = snapshot_;
    relations_ = vision_relations();
  }

  // ---- ExecutionWorld
  std::vector<Rel> relations() override { return relations_; }
  void start_primitive(const PrimitiveCall& call) override {
    // Primitives aim at the objects as last pictured (at the start, or after a recovery): as in
    // the thesis, an object moved meanwhile is missed, and the error handling takes a new picture.
    running_ = primitive(call.name);
    primitive_name_ = call.name;
    running_->start(call, *this);
  }
  PrimitiveStatus tick_primitive(double dt) override {
    const PrimitiveStatus status = running_ ? running_->tick(*this, dt) : PrimitiveStatus::done();
    advance(dt);
    return status;
  }
  void stop_primitive() override {
    if (running_) running_->stop(*this);
    running_.reset();
    primitive_name_.clear();
  }
  void start_recovery(bool open_hand) override {
    backend_.arm().command_force(Eigen::Vector3d::Zero());
    if (open_hand) {
      // Open the way the hand closed from its preshape (a joint that turns fingers about the
      // palm keeps its place).
      std::vector<double> qdot = in_.robot->closing(preshape_in_use_, backend_.hand().joints().size());
      for (double& v : qdot) v *= -0.8;
      backend_.hand().command_velocities(qdot, HandDriver::Motion::opening);
    }
    motion::Pose up = backend_.arm().pose();
    up.position.z() = std::max(up.position.z() + 0.15, 0.30);  // retract: up, out of the way
    // and turned back as at the action's start: its turns (arm_rotate) are relative, so a column
    // run again after a recovery must start from the same orientation (a bottle half tipped when
    // the pour went wrong is set upright).
    up.orientation = start_orientation_;
    retract_.emplace(backend_.arm().pose(), up, 1.5);
    retract_->join(backend_.arm().pose().position, backend_.arm().velocity());
    recovery_time_ = 0.0;
    primitive_name_ = "(recovery)";
  }
  bool tick_recovery(double dt) override {
    recovery_time_ += dt;
    backend_.arm().command_pose(retract_->step(dt));
    advance(dt);
    return recovery_time_ >= 2.0;
  }
  void reperceive() override {
    backend_.hand().stop_fingers();
    snapshot_ = backend_.perception().perceive();
    relations_ = vision_relations();
    primitive_name_.clear();
  }
  void enter_column(int column) override {
    column_ = column;
    backend_.arm().command_force(Eigen::Vector3d::Zero());  // a force lasts for its transition
  }

  // ---- PrimitiveContext
  ArmDriver& arm() override { return backend_.arm(); }
  HandDriver& hand() override { return backend_.hand(); }
  const PerceivedObject* object(Role role, bool at_start) const override {
    auto it = objects_.find(role);
    if (it == objects_.end()) return nullptr;
    return find(at_start ? initial_ : snapshot_, it->second);
  }
  std::vector<double> preshape(const std::string& name) const override { return in_.robot->preshape(name); }
  std::optional<Eigen::Vector3d> goal() const override {
    const PerceivedObject* main = object(Role::main, true);
    if (!main) return std::nullopt;
    const double half_height = main->top - main->position.z();
    if (auto it = inv_.params.find("goal"); it != inv_.params.end()) {
      const auto& e = it->second.vector()->elements;
      Eigen::Vector3d g(e[0].value, e[1].value, 0.0);
      if (e.size() > 2) {
        g.z() = e[2].value;
      } else {
        // On the secondary object (or what main stands on): its top, plus main's half height.
        const PerceivedObject* on = object(Role::secondary, false);
        if (!on) on = object(Role::main_support, false);
        g.z() = (on ? on->top : 0.0) + half_height;
      }
      return g;
    }
    const Value* shift = inv_.params.count("shift") ? &inv_.params.at("shift")
                         : action_.params.count("shift") ? &action_.params.at("shift") : nullptr;
    if (!shift || !shift->vector()) return std::nullopt;
    const auto& e = shift->vector()->elements;
    // Where main started, moved by the shift, standing on the secondary (or its own support).
    const PerceivedObject* on = object(Role::secondary, false);
    if (!on) on = object(Role::main_support, false);
    Eigen::Vector3d g = main->position + Eigen::Vector3d(e[0].value, e.size() > 1 ? e[1].value : 0.0, 0.0);
    g.z() = (on ? on->top : main->position.z() - half_height) + half_height + (e.size() > 2 ? e[2].value : 0.0);
    return g;
  }
  std::string default_preshape() const override {
    auto it = objects_.find(action_.handled());
    if (it == objects_.end()) return "power";
    const SceneObject* o = in_.scene->find(it->second);
    const Value* grasp = o ? object_property(*o, *in_.classes, "grasp") : nullptr;
    return grasp && grasp->symbol() ? grasp->symbol()->name : "power";
  }
  bool grasped() const override { return sensors_.grasped->read(backend_.arm(), backend_.hand()); }
  const RobotDecl* robot() const override { return in_.robot; }
  std::string preshape_in_use() const override { return preshape_in_use_; }
  void use_preshape(const std::string& name) override { preshape_in_use_ = name; }
  std::optional<Held> held() const override {
    auto it = objects_.find(action_.handled());
    if (!grasped() || it == objects_.end()) return std::nullopt;
    const PerceivedObject* o = find(latest_, it->second);
    if (!o) return std::nullopt;
    return Held{action_.handled(), *o, grip_orientation_.value_or(backend_.arm().pose().orientation)};
  }

  const std::string& primitive_name() const { return primitive_name_; }
  double time() const { return backend_.time(); }
  void set_column(int c) { column_ = c; }
  void sample() { record(backend_.perception().perceive()); }

  /// The hand rises straight up by `height` over `duration` (thesis 2.1.1: "then it retracts and
  /// the action ends"): between two actions of a task, so that the next one does not start among
  /// the objects the last one left, nor preshape the hand around what it just let go. It rises
  /// at least `clearance` above the tallest object, so that the next action's first move, which
  /// sets off from here, passes over a bottle standing near.
  void retract(double height, double clearance, double duration) {
    primitive_name_ = "(retract)";
    const motion::Pose from = backend_.arm().pose();
    motion::Pose to = from;
    double tallest = 0.0;
    for (const PerceivedObject& o : latest_) tallest = std::max(tallest, o.top);
    to.position.z() = std::max(from.position.z() + height, tallest + clearance);
    motion::CartesianDmp dmp(from, to, duration, {});
    const int ticks = static_cast<int>(std::lround(duration / settings_.dt));
    for (int k = 0; k < ticks; ++k) {
      if (settings_.stop && settings_.stop->load()) return;
      backend_.arm().command_pose(dmp.step(settings_.dt));
      advance(settings_.dt);
    }
  }

 private:
  struct Row {
    RolePair pair;
    std::string a, b;  // objects, "hand" for the manipulator
  };

  std::string object_of(Role role) const {
    if (role == Role::manipulator) return kHand;
    auto it = objects_.find(role);
    return it == objects_.end() ? std::string() : it->second;
  }
  static const PerceivedObject* find(const std::vector<PerceivedObject>& list, const std::string& name) {
    for (const PerceivedObject& o : list) {
      if (o.name == name) return &o;
    }
    return nullptr;
  }
  std::shared_ptr<Primitive> primitive(const std::string& name) {
    auto it = cache_.find(name);
    if (it != cache_.end()) return it->second;
    auto made = primitives_(name);
    if (!made) throw std::invalid_argument(fmt::format("no plugin provides the primitive '{}'", name));
    cache_[name] = made;
    return made;
  }
  bool contact_z() const { return sensors_.contact_z->read(backend_.arm(), backend_.hand()); }

  /// Relations from vision alone, as before and after an action (thesis 2.1.2.2).
  std::vector<Rel> vision_relations() const {
    std::vector<Rel> out;
    const Eigen::Vector3d ee = backend_.arm().pose().position;
    for (const Row& r : rows_) {
      const PerceivedObject* a = r.a == kHand ? nullptr : find(snapshot_, r.a);
      const PerceivedObject* b = find(snapshot_, r.b);
      if ((!a && r.a != kHand) || !b) {
        out.push_back(Rel::A);
      } else if (r.a == kHand) {
        out.push_back(grasped() && point_distance(ee, *b) < d_.d11 ? Rel::T : Rel::N);
      } else {
        out.push_back(vision_relation(backend_.perception().surface_distance(r.a, r.b), d_.d81));
      }
    }
    return out;
  }

  Rel hand_relation(const std::string& object) const {
    for (std::size_t i = 0; i < rows_.size(); ++i) {
      if (rows_[i].a == kHand && rows_[i].b == object) return relations_[i];
    }
    return Rel::N;
  }

  /// The relations after this tick, from this tick's picture `now`.
  void update_relations(const std::vector<PerceivedObject>& now) {
    // An object out of the picture (removed, or cut into pieces) is absent (A).
    auto exists = [&](const std::string& o) { return o == kHand || find(now, o) != nullptr; };
    const Eigen::Vector3d ee = backend_.arm().pose().position;
    const SensorFlags flags{grasped(), contact_z()};
    for (std::size_t i = 0; i < rows_.size(); ++i) {
      const Row& r = rows_[i];
      if (!exists(r.a) || !exists(r.b)) {
        relations_[i] = Rel::A;
        continue;
      }
      if (relations_[i] == Rel::A) relations_[i] = Rel::N;  // it came back
      RelationInput input;
      input.flags = flags;
      const PerceivedObject* a = r.a == kHand ? nullptr : find(now, r.a);
      const PerceivedObject* b = find(now, r.b);
      input.manip_distance_a = a ? point_distance(ee, *a) : 0.0;
      input.manip_distance_b = b ? point_distance(ee, *b) : 1e9;
      if (r.a == kHand) {
        input.object_distance = input.manip_distance_b;  // vision sees the hand as an object too
      } else {
        input.object_distance = backend_.perception().surface_distance(r.a, r.b);
        input.manip_a = hand_relation(r.a);
        input.manip_b = hand_relation(r.b);
      }
      relations_[i] = apply_rules(relations_[i], pair_rules_[i], input, d_);
    }
  }

  void advance(double dt) {
    backend_.step(dt);
    latest_ = backend_.perception().perceive();  // one picture a tick
    // The hand's orientation as it took hold: where a held object taken back is turned back to.
    if (!grasped()) grip_orientation_.reset();
    else if (!grip_orientation_) grip_orientation_ = backend_.arm().pose().orientation;
    const std::vector<PerceivedObject>& now = latest_;
    update_relations(now);
    if (backend_.time() + 1e-9 >= next_sample_) {
      record(now);
      next_sample_ += settings_.sample_period;
    }
  }

  void record(const std::vector<PerceivedObject>& now) {
    if (!trace_) return;
    TraceSample s;
    s.t = backend_.time();
    s.action = index_;
    s.column = column_;
    s.primitive = primitive_name_;
    s.ee = backend_.arm().pose();
    if (running_) s.goal = running_->goal();
    s.hand_q = backend_.hand().positions();
    s.tactile = backend_.hand().tactile();
    s.grasped = grasped();
    s.force = backend_.arm().external_force();
    s.contact_z = contact_z();
    for (const PerceivedObject& o : now) s.objects[o.name] = {o.position, o.yaw.value_or(0.0)};
    // Relations of every object pair, the hand included: the action's own from the rules, the
    // rest from vision.
    std::vector<std::string> names;
    for (const auto& [name, o] : s.objects) names.push_back(name);
    for (std::size_t i = 0; i < names.size(); ++i) {
      s.relations[{kHand, names[i]}] = Rel::N;
      for (std::size_t j = i + 1; j < names.size(); ++j)
        s.relations[{names[i], names[j]}] = vision_relation(backend_.perception().surface_distance(names[i], names[j]), d_.d81);
    }
    for (std::size_t i = 0; i < rows_.size(); ++i) {
      const auto& [a, b] = std::minmax(rows_[i].a, rows_[i].b);
      const std::pair<std::string, std::string> key = rows_[i].a == kHand ? std::pair{std::string(kHand), rows_[i].b}
                                                                          : std::pair{a, b};
      if (s.relations.count(key)) s.relations[key] = relations_[i];
    }
    trace_->add(std::move(s));
  }

  const ActionDef& action_;
  std::map<Role, std::string> objects_;
  const Invocation& inv_;
  const RunInputs& in_;
  Backend& backend_;
  const PrimitiveFactory& primitives_;
  const SensorSet& sensors_;
  const RunSettings& settings_;
  Trace* trace_;
  int index_;
  double& next_sample_;
  RuleThresholds d_;
  std::vector<Row> rows_;
  std::vector<std::vector<int>> pair_rules_;  // per row: the rules of every row of its object pair
  std::vector<Rel> relations_;
  std::string preshape_in_use_;
  std::vector<PerceivedObject> snapshot_, initial_, latest_;  // as aimed at, at the start, this tick
  std::map<std::string, std::shared_ptr<Primitive>> cache_;
  std::shared_ptr<Primitive> running_;
  std::string primitive_name_;
  std::optional<motion::CartesianDmp> retract_;
  Eigen::Quaterniond start_orientation_ = Eigen::Quaterniond::Identity();  ///< the hand's, as the action began
  std::optional<Eigen::Quaterniond> grip_orientation_;  ///< the hand's, as it took hold of what it holds
  double recovery_time_ = 0.0;
  int column_ = 1;
};

/// The objects bound to every role: as bound, same-object roles shared, supports inferred.
std::map<Role, std::string> bind(const ActionDef& action, const Invocation& inv, Perception& perception) {
  std::map<Role, std::string> out = inv.roles;
  for (const RoleDecl& d : action.roles) {
    if (d.role == Role::manipulator || out.count(d.role)) continue;
    const Role canonical = action.canonical(d.role);
    if (canonical != d.role && out.count(canonical)) {
      out[d.role] = out[canonical];
    } else if (is_support(d.role)) {
      auto object = out.find(*supported_by(d.role));
      if (object == out.end()) continue;
      if (auto support = perception.support_of(object->second)) out[d.role] = *support;
    }
  }
  // A role declared the same as a support that was inferred afterwards.
  for (const RoleDecl& d : action.roles) {
    if (d.same_as && !out.count(d.role) && out.count(*d.same_as)) out[d.role] = out[*d.same_as];
  }
  return out;
}

}  // namespace

constexpr double kRetractHeight = 0.15;   // m
constexpr double kRetractClearance = 0.12;  // m above the tallest object: the fingers reach below the grasp centre
constexpr double kRetractDuration = 1.5;  // s

TaskResult run_task(const RunInputs& in, Backend& backend, const PrimitiveFactory& primitives,
                    const SensorSet& sensors, const RunSettings& settings, Trace* trace) {
  if (!sensors.grasped || !sensors.contact_z) throw std::invalid_argument("the run needs the grasped and contact_z sensors");
  SimulationControl* simulation = backend.simulation();
  if (!in.task->faults.empty() && !simulation)
    throw std::invalid_argument(fmt::format("task {} has faults, which only a simulated world can apply", in.task->name));
  TaskResult result;
  result.task = in.task->name;
  const int count = static_cast<int>(in.task->invocations.size());
  for (int i = 0; i < count; ++i) {
    ActionResult r;
    r.index = i + 1;
    r.action = in.task->invocations[i].action;
    result.actions.push_back(r);
  }
  std::set<std::size_t> fired;
  auto apply_faults = [&](int action, int column) {
    for (std::size_t f = 0; f < in.task->faults.size(); ++f) {
      const Fault& fault = in.task->faults[f];
      if (fired.count(f)) continue;
      const bool due = fault.when.time ? backend.time() >= *fault.when.time
                                       : fault.when.action == action && (!fault.when.column || *fault.when.column == column);
      if (!due) continue;
      fired.insert(f);
      simulation->apply_fault(fault.operation);
    }
  };

  double next_sample = backend.time();
  result.success = true;
  for (int i = 0; i < count; ++i) {
    const Invocation& inv = in.task->invocations[i];
    const ActionDef* action = in.ontology->find(inv.action);
    if (!action) throw std::invalid_argument(fmt::format("task {}: no action '{}'", in.task->name, inv.action));
    ActionResult& r = result.actions[i];
    const std::map<Role, std::string> objects = bind(*action, inv, backend.perception());
    for (const auto& [role, object] : objects) r.bindings[std::string(role_name(role))] = object;
    r.columns = static_cast<int>(action->sec.columns());
    r.t_start = backend.time();
    r.sec_expected = action->sec;

    ActionWorld world(*action, objects, inv, in, backend, primitives, sensors, settings, trace, i + 1, next_sample);
    ActionExecutor engine(*action, world, settings.engine);
    int last_column = 0;
    std::string last_primitive;
    double next_report = backend.time();
    while (!engine.finished()) {
      if (settings.stop && settings.stop->load()) {
        result.interrupted = true;
        break;
      }
      if (backend.time() - r.t_start > settings.action_time_limit) break;
      if (engine.state() == EngineState::SelectPrimitive || engine.state() == EngineState::ExecutePrimitive)
        apply_faults(i + 1, engine.current_column());
      apply_faults(0, 0);  // timed faults
      engine.tick(settings.dt);
      const std::string& prim = world.primitive_name();
      if (settings.on_progress &&
          (engine.current_column() != last_column || prim != last_primitive || backend.time() >= next_report)) {
        settings.on_progress({i + 1, count, action->id, engine.current_column(), r.columns, prim, backend.time()});
        last_column = engine.current_column();
        last_primitive = prim;
        next_report = backend.time() + 1.0;
      }
    }
    world.sample();
    r.t_end = backend.time();
    r.column_reached = engine.current_column();
    r.recoveries = engine.recoveries();
    // The rows the action does not care about change as they please (the hand brushing the box
    // next to it); they make no states of their own.
    RelationSeries observed = engine.observed();
    for (auto& sample : observed.samples) {
      for (std::size_t k = 0; k < sample.size() && k < action->sec.rows().size(); ++k) {
        if (action->sec.rows()[k].type() == RowType::dont_care) sample[k] = Rel::Any;
      }
    }
    r.sec_observed = extract_sec(observed);
    r.sec_match = compare_sec(action->sec, r.sec_observed).equal;
    if (engine.state() == EngineState::Success) {
      r.outcome = "success";
      if (i + 1 < count) world.retract(kRetractHeight, kRetractClearance, kRetractDuration);
      continue;
    }
    r.outcome = "failure";
    r.reason = result.interrupted ? "the run was interrupted"
               : engine.finished() ? engine.failure_reason()
                                   : fmt::format("action {}: it took longer than {} s of simulated time", action->id,
                                                 settings.action_time_limit);
    result.success = false;
    result.reason = fmt::format("action {} ({}) failed: {}", i + 1, action->id, r.reason);
    break;
  }
  result.sim_time = backend.time();
  return result;
}

}  // namespace lam
