#include "lam/core/task_runner.hpp"

#include <stdexcept>

#include <fmt/format.h>

#include "lam/core/role_binding.hpp"
#include "lam/core/sec_extraction.hpp"
#include "run/action_world.hpp"
#include "run/fault_scheduler.hpp"

namespace lam {

std::string ActionResult::object(Role role) const {
  if (role == Role::manipulator) return kHand;
  auto it = bindings.find(std::string(role_name(role)));
  return it == bindings.end() ? std::string() : it->second;
}

constexpr double kRetractHeight = 0.15;   // m
constexpr double kRetractClearance = 0.12;  // m above the tallest object: the fingers reach below the grasp centre
constexpr double kRetractDuration = 1.5;  // s

void apply_declared_settings(const RobotDecl& robot, const Scene& scene, RunSettings& settings) {
  const auto scene_number = [&](const char* name) -> std::optional<double> {
    const auto it = scene.properties.find(name);
    if (it == scene.properties.end() || !it->second.quantity()) return std::nullopt;
    return it->second.quantity()->value;
  };
  if (auto retries = robot.retries()) settings.engine.max_retries = *retries;
  if (auto retries = scene_number("retries")) settings.engine.max_retries = static_cast<int>(*retries);
  if (auto limit = scene_number("time_limit")) settings.action_time_limit = *limit;
}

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
    r.index = in.first_action + i;
    r.action = in.task->invocations[i].action;
    result.actions.push_back(r);
  }
  run::FaultScheduler faults(in.task->faults, simulation);

  double next_sample = backend.time();
  result.success = true;
  for (int i = 0; i < count; ++i) {
    const Invocation& inv = in.task->invocations[i];
    const ActionDef* action = in.ontology->find(inv.action);
    if (!action) throw std::invalid_argument(fmt::format("task {}: no action '{}'", in.task->name, inv.action));
    ActionResult& r = result.actions[i];
    const std::map<Role, std::string> objects = complete_roles(
        *action, inv.roles, [&](const std::string& object) { return backend.perception().support_of(object); });
    for (const auto& [role, object] : objects) r.bindings[std::string(role_name(role))] = object;
    r.columns = static_cast<int>(action->sec.columns());
    r.t_start = backend.time();
    r.sec_expected = action->sec;
    if (settings.on_action) settings.on_action(r);

    run::ActionWorld world({*action, objects, inv, *in.scene, *in.classes, *in.robot}, backend, primitives, sensors, settings,
                           trace, in.first_action + i, next_sample);
    ActionExecutor engine(*action, world, settings.engine);
    int last_column = 0;
    std::string last_primitive;
    double next_report = backend.time();
    std::optional<std::string> diverged;  // the simulation's physics broke down: the run ends there
    while (!engine.finished()) {
      if (settings.stop && settings.stop->load()) {
        result.interrupted = true;
        break;
      }
      if (backend.time() - r.t_start > settings.action_time_limit) break;
      if (engine.state() == EngineState::SelectPrimitive || engine.state() == EngineState::ExecutePrimitive ||
          engine.state() == EngineState::Settle)
        faults.apply_due(i + 1, engine.current_column(), backend.time());
      faults.apply_due(0, 0, backend.time());  // timed faults
      engine.tick(settings.dt);
      if (simulation && (diverged = simulation->divergence())) break;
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
    r.record = world.action_record();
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
    const SecComparison sec = compare_sec(action->sec, r.sec_observed);
    r.sec_match = sec.equal;
    // The end state reached is not the action done: after a recovery the scene may match the
    // last column by itself (the object fell where it was to go); an action succeeds only with
    // its SEC.
    const bool not_through_its_sec = engine.state() == EngineState::Success && !sec.equal;
    if (engine.state() == EngineState::Success && !not_through_its_sec && !diverged) {
      r.outcome = "success";
      if (i + 1 < count || settings.retract_after_last) world.retract(kRetractHeight, kRetractClearance, kRetractDuration);
      continue;
    }
    r.outcome = "failure";
    r.reason = result.interrupted ? "the run was interrupted"
               : diverged             ? fmt::format("action {}: {}", action->id, *diverged)
               : not_through_its_sec
                   ? fmt::format("action {}: the relations reached its last column, but not through its SEC ({})",
                                 action->id, sec.differences.empty() ? "it differs" : sec.differences.front())
               : engine.finished() ? engine.failure_reason()
                                   : fmt::format("action {}: it took longer than {} s of simulated time", action->id,
                                                 settings.action_time_limit);
    result.success = false;
    result.reason = fmt::format("action {} ({}) failed: {}", r.index, action->id, r.reason);
    break;
  }
  result.sim_time = backend.time();
  result.faults = faults.applied();
  return result;
}

}  // namespace lam
