#pragma once
// Running a task (docs/execution.md, thesis 2.4.3): its actions one after the other on a backend, each
// through the execution engine, with relations detected by the rules of thesis Table 2.3 from the
// robot's sensors and vision, the faults of the task applied when they are due, and a trace
// sampled for the report and plots. A failed action stops the task. The parts are in
// core/src/run/ (docs/architecture.md).

#include <atomic>
#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "lam/core/action_record.hpp"
#include "lam/core/backend.hpp"
#include "lam/core/engine.hpp"
#include "lam/core/ontology.hpp"
#include "lam/core/sensor.hpp"
#include "lam/core/task.hpp"
#include "lam/core/trace.hpp"

namespace lam {

using PrimitiveFactory = std::function<std::shared_ptr<Primitive>(const std::string& name)>;

/// The sensor flags the rules read (thesis 2.1.2.2), made from plugins or in process.
struct SensorSet {
  std::shared_ptr<Sensor> grasped;
  std::shared_ptr<Sensor> contact_z;
};

struct RunSettings {
  double dt = 0.001;                ///< control tick, s
  double sample_period = 0.01;      ///< trace sampling (100 Hz)
  double action_time_limit = 300;   ///< simulated seconds an action may take
  EngineConfig engine;
  const std::atomic<bool>* stop = nullptr;  ///< set (e.g. by Ctrl-C) to end the run cleanly
  /// The hand retracts after a successful action when another follows; also after the last one
  /// when the world goes on to a next task (lamrun plan --run runs a task per step).
  bool retract_after_last = false;
  /// Called at each change of action, column or primitive, and about once a simulated second.
  std::function<void(const struct Progress&)> on_progress;
  /// Called when an invocation starts, its roles bound (ActionResult's bindings, columns, t_start
  /// and sec_expected are set), and after each trace sample: how a live view follows a run.
  std::function<void(const struct ActionResult&)> on_action;
  std::function<void(const Trace&)> on_sample;
};

struct Progress {
  int action = 0;  ///< 1-based
  int actions = 0;
  std::string action_id;
  int column = 0;
  int columns = 0;
  std::string primitive;
  double sim_time = 0.0;
};

struct ActionResult {
  int index = 0;
  std::string action;
  std::map<std::string, std::string> bindings;  ///< role → object, supports inferred
  std::string outcome = "not_run";              ///< success, failure, not_run
  std::string reason;
  int columns = 0;
  int column_reached = 0;
  std::vector<Recovery> recoveries;
  double t_start = 0.0, t_end = 0.0;
  SecMatrix sec_expected, sec_observed;
  bool sec_match = false;
  /// What it did column by column: the scene as each began, the primitives with their goals.
  ActionRecord record;
  /// The object bound to a role ("hand" for the manipulator); empty when the role is unbound.
  std::string object(Role role) const;
};

/// A fault of the task as it fired: when, in which invocation and column (0 for a timed fault
/// outside them), and what it did ("remove(cup1)").
struct AppliedFault {
  double t = 0.0;
  int action = 0;
  int column = 0;
  std::string operation;
};

struct TaskResult {
  std::string task;
  bool success = false;
  std::string reason;
  double sim_time = 0.0;
  bool interrupted = false;
  std::vector<ActionResult> actions;
  std::vector<AppliedFault> faults;
};

/// Everything a run needs besides the backend.
struct RunInputs {
  const Task* task = nullptr;
  const Ontology* ontology = nullptr;
  const ClassLibrary* classes = nullptr;
  const Scene* scene = nullptr;
  const RobotDecl* robot = nullptr;
  /// The number the task's first action has in the result and the trace: a run made of several
  /// tasks on one backend (lamrun plan --run) numbers its actions on.
  int first_action = 1;
};

/// The execution settings a robot and a scene declare, over `settings`: the recoveries an action
/// may make (the robot's `retries`, then the scene's) and an action's simulated time (the scene's
/// `time_limit`; docs/dsl.md).
void apply_declared_settings(const RobotDecl& robot, const Scene& scene, RunSettings& settings);

/// Runs the task on a loaded backend. Never throws for a failing action; throws
/// std::invalid_argument when the task cannot be set up (an action or object missing).
/// `sensors` must be configured for the robot (Sensor::configure).
TaskResult run_task(const RunInputs& inputs, Backend& backend, const PrimitiveFactory& primitives,
                    const SensorSet& sensors, const RunSettings& settings, Trace* trace = nullptr);

}  // namespace lam
