#include "action_world.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <fmt/format.h>

#include "lam/core/frames.hpp"
#include "trace_recorder.hpp"

namespace lam::run {

ActionWorld::ActionWorld(Bindings bindings, Backend& backend, const PrimitiveFactory& primitives, const SensorSet& sensors,
                         const RunSettings& settings, Trace* trace, int index, double& next_sample)
    : context_(bindings, backend, *sensors.grasped), backend_(backend), primitives_(primitives), sensors_(sensors),
      settings_(settings), trace_(trace), index_(index), next_sample_(next_sample),
      monitor_(bindings.action, bindings.objects, bindings.robot.thresholds()) {
  context_.aim_by(backend_.perception().perceive(), true);
  start_orientation_ = backend_.arm().pose().orientation;
  monitor_.from_vision(context_.aimed(), backend_.perception(), backend_.arm().pose().position,
                       [this] { return context_.grasped(); });
}

void ActionWorld::start_primitive(const PrimitiveCall& call) {
  // Primitives aim at the objects as last pictured (at the start, or after a recovery): as in
  // the thesis, an object moved meanwhile is missed, and the error handling takes a new picture.
  running_ = primitive(call.name);
  primitive_name_ = call.name;
  primitive_target_ = call.symbol("target");
  ++primitive_number_;
  finish_primitive("interrupted");
  ExecutedPrimitive executed;
  executed.column = column_;
  executed.call = call;
  executed.t_start = backend_.time();
  executed.ee_start = backend_.arm().pose();
  if (const std::optional<Role> role = role_from_name(primitive_target_)) {
    const auto bound = context_.bindings().objects.find(*role);
    if (bound != context_.bindings().objects.end()) {
      executed.target_object = bound->second;
      if (const PerceivedObject* o = find(context_.latest(), bound->second))
        executed.target_place = ObjectPlace{o->position, own_heading(*o)};
    }
  }
  running_->start(call, context_);
  executed.goal = running_->goal_pose();
  action_record_.primitives.push_back(std::move(executed));
}

PrimitiveStatus ActionWorld::tick_primitive(double dt) {
  const PrimitiveStatus status = running_ ? running_->tick(context_, dt) : PrimitiveStatus::done();
  advance(dt);
  if (status.kind == PrimitiveStatus::Kind::done) finish_primitive("done");
  if (status.kind == PrimitiveStatus::Kind::failed) finish_primitive("failed");
  return status;
}

void ActionWorld::finish_primitive(const char* ended) {
  if (action_record_.primitives.empty() || action_record_.primitives.back().t_end >= 0.0) return;
  ExecutedPrimitive& p = action_record_.primitives.back();
  p.t_end = backend_.time();
  p.ee_end = backend_.arm().pose();
  p.ended = ended;
}

ColumnEntry ActionWorld::snapshot(int column) const {
  ColumnEntry e;
  e.column = column;
  e.t = backend_.time();
  e.ee = backend_.arm().pose();
  e.grasped = context_.grasped();
  for (const PerceivedObject& o : context_.latest()) e.objects[o.name] = {o.position, own_heading(o)};
  return e;
}

void ActionWorld::sample() {
  record(backend_.perception().perceive());
  finish_primitive("interrupted");
  action_record_.end = snapshot(column_);
}

void ActionWorld::stop_primitive() {
  finish_primitive("stopped");
  if (running_) running_->stop(context_);
  running_.reset();
  primitive_name_.clear();
}

std::optional<std::string> ActionWorld::primitive_unfinished() const {
  return running_ ? running_->unfinished(context_) : std::nullopt;
}

void ActionWorld::start_recovery(bool open_hand) {
  const std::vector<double> closing =
      context_.bindings().robot.closing(context_.preshape_in_use(), backend_.hand().joints().size());
  finish_primitive("interrupted");
  recovery_.start(backend_.arm(), backend_.hand(), open_hand, closing, start_orientation_);
  primitive_name_ = "(recovery)";
}

bool ActionWorld::tick_recovery(double dt) {
  const bool done = recovery_.tick(backend_.arm(), dt);
  advance(dt);
  return done;
}

void ActionWorld::reperceive() {
  backend_.hand().stop_fingers();
  context_.aim_by(backend_.perception().perceive(), false);
  monitor_.from_vision(context_.aimed(), backend_.perception(), backend_.arm().pose().position,
                       [this] { return context_.grasped(); });
  primitive_name_.clear();
}

void ActionWorld::enter_column(int column) {
  column_ = column;
  action_record_.entries.push_back(snapshot(column));
  backend_.arm().command_force(Eigen::Vector3d::Zero());  // a force lasts for its transition
}

void ActionWorld::retract(double height, double clearance, double duration) {
  primitive_name_ = "(retract)";
  const motion::Pose from = backend_.arm().pose();
  motion::Pose to = from;
  double tallest = 0.0;
  for (const PerceivedObject& o : context_.latest()) tallest = std::max(tallest, o.top);
  to.position.z() = std::max(from.position.z() + height, tallest + clearance);
  motion::CartesianDmp dmp(from, to, duration, {});
  const int ticks = static_cast<int>(std::lround(duration / settings_.dt));
  for (int k = 0; k < ticks; ++k) {
    if (settings_.stop && settings_.stop->load()) return;
    backend_.arm().command_pose(dmp.step(settings_.dt));
    advance(settings_.dt);
  }
}

std::string ActionWorld::explain(std::size_t row) const {
  if (row >= monitor_.rows().size()) return {};
  const RelationMonitor::Row& r = monitor_.rows()[row];
  const std::vector<PerceivedObject>& now = context_.latest();
  for (const std::string* name : {&r.a, &r.b}) {
    if (!name->empty() && *name != kHand && !find(now, *name))
      return fmt::format("{} is not seen: it was taken away, or left the camera's view", *name);
  }
  // A row with a support (or the table) in it: where the object it should hold up is.
  const auto support_row = [&](Role support, const std::string& support_object) -> std::optional<Role> {
    if (is_support(support)) return supported_by(support);
    if (support_object == "table") return support == r.pair.a ? r.pair.b : r.pair.a;
    return std::nullopt;
  };
  std::optional<Role> held_up = support_row(r.pair.b, r.b);
  if (!held_up) held_up = support_row(r.pair.a, r.a);
  if (!held_up || *held_up == Role::manipulator) return {};
  const auto object = context_.bindings().objects.find(*held_up);
  if (object == context_.bindings().objects.end()) return {};
  const PerceivedObject* o = find(now, object->second);
  if (!o) return fmt::format("{} is not seen", object->second);
  const PerceivedObject* table = find(now, "table");
  const bool off = table && (std::abs(o->position.x() - table->position.x()) > table->extent.x() ||
                             std::abs(o->position.y() - table->position.y()) > table->extent.y() ||
                             o->position.z() < table->top);
  if (off)
    return fmt::format("{} rests on nothing: it fell off the table at ({:.2f}, {:.2f})", o->name, o->position.x(),
                       o->position.y());
  const bool unbound = r.a.empty() || r.b.empty();
  if (unbound)
    return fmt::format("{} rests on nothing at ({:.2f}, {:.2f}, {:.2f})", o->name, o->position.x(), o->position.y(),
                       o->position.z());
  return {};
}

std::shared_ptr<Primitive> ActionWorld::primitive(const std::string& name) {
  auto it = cache_.find(name);
  if (it != cache_.end()) return it->second;
  auto made = primitives_(name);
  if (!made) throw std::invalid_argument(fmt::format("no plugin provides the primitive '{}'", name));
  cache_[name] = made;
  return made;
}

void ActionWorld::advance(double dt) {
  backend_.step(dt);
  context_.sense(backend_.time());
  context_.see(backend_.perception().perceive());  // one picture a tick
  const std::vector<PerceivedObject>& now = context_.latest();
  // The hand is where it meets things: a striking hand's leading fingertip or knuckle, else the
  // grasp centre.
  const motion::Pose hand = backend_.arm().pose();
  const std::optional<Eigen::Vector3d> lead = context_.fingers_lead();
  const Eigen::Vector3d meets = lead ? Eigen::Vector3d(hand.position + hand.orientation * *lead) : hand.position;
  monitor_.update(now, backend_.perception(), meets, SensorFlags{context_.grasped(), contact_z()});
  if (backend_.time() + 1e-9 >= next_sample_) {
    record(now);
    next_sample_ += settings_.sample_period;
  }
}

void ActionWorld::record(const std::vector<PerceivedObject>& now) {
  if (!trace_) return;
  TraceSample s;
  s.t = backend_.time();
  s.action = index_;
  s.column = column_;
  s.primitive = primitive_name_;
  if (running_) {
    s.primitive_target = primitive_target_;
    s.primitive_number = primitive_number_;
  }
  s.ee = backend_.arm().pose();
  if (running_) s.goal = running_->goal();
  s.hand_q = backend_.hand().positions();
  s.tactile = backend_.hand().tactile();
  s.grasped = context_.grasped();
  s.force = backend_.arm().external_force();
  s.contact_z = contact_z();
  record_scene(s, now, backend_.perception(), monitor_);
  if (const SimulationControl* sim = backend_.simulation()) {
    s.bodies = sim->view_poses();
    for (const ViewPose& b : s.bodies)
      if (!trace_->described(b.id)) trace_->describe(b.id, sim->view_body(b.id));
  }
  trace_->add(std::move(s));
  if (settings_.on_sample) settings_.on_sample(*trace_);
}

}  // namespace lam::run
