// lamrun plan --run: plan, act, perceive, plan again (thesis 4.2, Figure 4.6; docs/planning.md).

#include "plan_run.hpp"

#include <atomic>
#include <chrono>
#include <csignal>
#include <fstream>
#include <iostream>
#include <map>
#include <regex>
#include <set>

#include <fmt/format.h>
#include <fmt/ranges.h>

#include "put_back.hpp"
#include "lam/core/plan_execution.hpp"
#include "lam/core/role_binding.hpp"
#include "lam/dsl/load.hpp"

namespace lam::tools {

namespace {

std::atomic<bool> g_stop{false};
void on_interrupt(int) { g_stop = true; }

std::string pairs_text(const RelationalState& state) {
  std::vector<std::string> out;
  for (const auto& [a, b] : state.pairs()) out.push_back(fmt::format("touching({}, {})", a, b));
  return out.empty() ? std::string("nothing touches") : fmt::format("{}", fmt::join(out, ", "));
}

/// The step an invocation makes: its planner parameters bound as the invocation binds them, the
/// supports it leaves out completed from what the world sees.
std::optional<PlanStep> step_of(const Invocation& inv, const Ontology& ontology, const Perception& perception) {
  const ActionDef* action = ontology.find(inv.action);
  if (!action) return std::nullopt;
  const std::map<Role, std::string> roles =
      complete_roles(*action, inv.roles, [&](const std::string& o) { return perception.support_of(o); });
  PlanStep step{action->id, {}};
  for (const std::string& p : planner_action(*action).parameters) {
    const auto it = roles.find(*role_from_name(p));
    if (it == roles.end()) return std::nullopt;
    step.bindings.emplace_back(p, it->second);
  }
  return step;
}

/// Invocations written as a task's body would hold them (one a line, or `;` between), read in
/// the goal's scene: parsed as the body of a task whose header is put before the first line, the
/// diagnostics then told of the text as written.
std::optional<std::vector<Invocation>> invocations_in(const std::string& text, const std::string& path, const PlanContext& c,
                                                      const dsl::LoadOptions& options) {
  const std::string prefix = fmt::format("import \"{}\"; task lam_teacher in {} {{ ",
                                         std::filesystem::absolute(c.file).string(), c.scene->name);
  dsl::LoadResult loaded = dsl::load_source(prefix + text + "\n}\n", path, options);
  const auto characters = [](const std::string& s) {
    return static_cast<int>(std::count_if(s.begin(), s.end(), [](char ch) { return (ch & 0xC0) != 0x80; }));
  };
  for (dsl::Diagnostic& d : loaded.diagnostics) {
    if (d.file == path && d.line == 1 && d.source_line.rfind(prefix, 0) == 0) {
      d.column = std::max(1, d.column - characters(prefix));
      d.source_line.erase(0, prefix.size());
    }
    std::cerr << format(d);
  }
  const Task* task = loaded.ok() ? loaded.program.find_task("lam_teacher") : nullptr;
  if (!task) return std::nullopt;
  return task->invocations;
}

/// The teacher (thesis 4.2, Figure 4.6): the invocations of a file given in turn (one a line, or
/// an .act file's own task), or what is typed on the terminal.
class Teacher {
 public:
  Teacher(const PlanContext& context, const std::string& source, const dsl::LoadOptions& options)
      : context_(context), source_(source), options_(options) {}

  /// Reads a teacher file; false, with the diagnostics printed, when it is wrong.
  bool load() {
    if (source_ == "-") return true;
    std::ifstream in(source_);
    if (!in) {
      std::cerr << fmt::format("lamrun plan: --teacher: cannot read {}\n", source_);
      return false;
    }
    const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    // An .act file of its own (it imports, or has a task), else bare invocations.
    static const std::regex act_item(R"((^|\n)[ \t]*(task|import)[ \t])");
    if (std::regex_search(text, act_item)) {
      if (!load_act_file()) return false;
    } else if (const auto given = invocations_in(text, source_, context_, options_)) {
      steps_ = *given;
    } else {
      return false;
    }
    if (steps_.empty()) {
      std::cerr << fmt::format("lamrun plan: --teacher {}: it gives no invocation; write one a line "
                               "(take_down(main = red, primary = box1, secondary = table)), or a task in {} {{ … }}\n",
                               source_, context_.scene->name);
      return false;
    }
    return true;
  }

  /// The teacher's next step, and the invocation as the teacher wrote it (with its parameters).
  std::optional<std::pair<PlanStep, Invocation>> next(const RelationalState& state, const std::vector<PlanStep>& applicable,
                                                      const std::string& why) {
    Perception& perception = context_.world.backend->perception();
    if (source_ != "-") {
      if (next_ >= steps_.size()) return std::nullopt;
      const Invocation& inv = steps_[next_++];
      std::cout << fmt::format("teacher ({}): {}\n", why, inv.action);
      const std::optional<PlanStep> step = step_of(inv, context_.program->ontology, perception);
      if (!step) return std::nullopt;
      return std::pair{*step, inv};
    }
    std::cerr << fmt::format("\nThe teacher is asked: {}.\nThe scene: {}.\nSteps whose preconditions hold:\n", why,
                             pairs_text(state));
    for (std::size_t i = 0; i < applicable.size(); ++i) std::cerr << fmt::format("  {:>2}  {}\n", i + 1, to_string(applicable[i]));
    for (;;) {
      std::cerr << "A number, an invocation (take_down(main = red, primary = box1, secondary = table)), or an empty line "
                   "to leave it to the planner: " << std::flush;
      std::string line;
      if (!std::getline(std::cin, line) || line.find_first_not_of(" \t") == std::string::npos) return std::nullopt;
      char* end = nullptr;
      const long n = std::strtol(line.c_str(), &end, 10);
      if (end && *end == '\0' && n >= 1 && static_cast<std::size_t>(n) <= applicable.size()) {
        const PlanStep& step = applicable[n - 1];
        Invocation inv{step.action, {}, {}};
        for (const auto& [role, object] : step.bindings) inv.roles[*role_from_name(role)] = object;
        return std::pair{step, inv};
      }
      const std::optional<std::vector<Invocation>> typed = invocations_in(line, "<teacher>", context_, options_);
      if (!typed || typed->size() != 1) {
        std::cerr << "That is not one invocation of an action in this scene; try again.\n";
        continue;
      }
      if (const std::optional<PlanStep> step = step_of(typed->front(), context_.program->ontology, perception))
        return std::pair{*step, typed->front()};
    }
  }

 private:
  /// An .act file with a task of its own in the goal's scene: that task's invocations.
  bool load_act_file() {
    const dsl::LoadResult loaded = dsl::load_files({context_.file, source_}, options_);
    for (const dsl::Diagnostic& d : loaded.diagnostics) std::cerr << format(d);
    if (!loaded.ok()) return false;
    std::set<std::string> own;
    for (const Task& t : context_.program->tasks) own.insert(t.name);
    for (const Task& t : loaded.program.tasks) {
      if (own.count(t.name)) continue;
      if (t.scene != context_.scene->name) {
        std::cerr << fmt::format("lamrun plan: --teacher {}: task {} is in scene {}, the goal in scene {}\n", source_, t.name,
                                 t.scene, context_.scene->name);
        return false;
      }
      steps_.insert(steps_.end(), t.invocations.begin(), t.invocations.end());
    }
    return true;
  }

  const PlanContext& context_;
  std::string source_;
  dsl::LoadOptions options_;
  std::vector<Invocation> steps_;
  std::size_t next_ = 0;
};

/// `pre ACTION { … }` lines for --learn, appended to what the file holds already.
bool append_learned(const std::filesystem::path& path, const std::vector<LearnedPrecondition>& learned, const PlanContext& c) {
  std::ofstream out(path, std::ios::app);
  if (!out) return false;
  out << fmt::format("# learned by lamrun plan --run from goal {} of {} (thesis 4.2)\n", c.goal->name, c.file.string());
  for (const LearnedPrecondition& l : learned)
    out << fmt::format("pre {} {{ {} }}   # {}\n", l.action, to_string(l.literal), l.from);
  return static_cast<bool>(out);
}

nlohmann::json step_json(const ExecutedStep& s) {
  const auto pairs = [](const RelationalState& state) {
    nlohmann::json out = nlohmann::json::array();
    for (const auto& [a, b] : state.pairs()) out.push_back({a, b});
    return out;
  };
  return {{"step", to_string(s.step)}, {"by", s.teacher ? "teacher" : "planner"}, {"outcome", s.success ? "success" : "failure"},
          {"reason", s.reason.empty() ? nlohmann::json(nullptr) : nlohmann::json(s.reason)},
          {"touching_before", pairs(s.before)}, {"touching_after", pairs(s.after)}};
}

}  // namespace

int run_plan(PlanContext& context, const PluginRegistry& registry, const PlanOptions& options, const CommonOptions& common,
             const RunOptions& run_options) {
  const dsl::Program& program = *context.program;
  const Scene& scene = *context.scene;
  std::optional<Teacher> teacher;
  if (!options.teacher.empty()) {
    teacher.emplace(context, options.teacher, load_options(common, false, registry));
    if (!teacher->load()) return 2;
  }
  Backend& backend = *context.world.backend;
  RunSettings settings;
  settings.stop = &g_stop;
  settings.retract_after_last = true;  // the next step starts from above, as within a task
  apply_declared_settings(context.placed, scene, settings);
  const PrimitiveFactory primitives = [&](const std::string& name) {
    return registry.create_as<Primitive>(ComponentKind::primitive, name);
  };
  Ontology own;  // lam's own put back, outside the ontology the planner uses
  own.add(put_back_action());
  const double d81 = context.placed.thresholds().d81;

  Trace trace;
  TaskResult all;
  all.task = context.goal->name;
  std::string held;  // what the hand still holds, where putting it back failed
  std::map<std::string, Invocation> taught;  // the teacher's invocations, by step
  int steps_run = 0;
  const auto run_one = [&](const Invocation& inv, const Ontology& ontology) {
    const Task task{inv.action, scene.name, {inv}, {}};
    TaskResult r = run_task({&task, &ontology, &program.classes, &scene, &context.placed,
                             static_cast<int>(all.actions.size()) + 1},
                            backend, primitives, context.world.sensors, settings, &trace);
    all.actions.push_back(r.actions.front());
    all.interrupted = all.interrupted || r.interrupted;
    return r.actions.front();
  };

  PlanExecutionHooks hooks;
  hooks.perceive = [&] {
    return perceived_relations(backend.perception(), context.problem.objects, d81, context.problem.hand, held);
  };
  hooks.stopped = [] { return g_stop.load(); };
  hooks.execute = [&](const PlanStep& step, bool by_teacher) -> StepOutcome {
    Invocation inv{step.action, {}, {}};
    if (const auto it = taught.find(to_string(step)); by_teacher && it != taught.end()) {
      inv = it->second;
    } else {
      for (const auto& [role, object] : step.bindings) inv.roles[*role_from_name(role)] = object;
    }
    const ActionDef& action = *program.ontology.find(step.action);
    const std::string handled = inv.roles.count(action.handled()) ? inv.roles.at(action.handled()) : std::string();
    const std::optional<std::string> rested_on = handled.empty() ? std::nullopt : backend.perception().support_of(handled);
    if (!common.quiet) std::cout << fmt::format("step {}{}: {}\n", ++steps_run, by_teacher ? " (teacher)" : "", to_string(step)) << std::flush;
    try {
      const ActionResult r = run_one(inv, program.ontology);
      if (r.outcome == "success") return {true, {}};
      if (!common.quiet) std::cout << fmt::format("  failed: {}\n", r.reason);
      // The hand still holds what it took: put it back where it was, so the next plan starts free.
      const bool holding = r.record.end && r.record.end->grasped && !handled.empty();
      if (!holding || all.interrupted) return {false, r.reason};
      Invocation back{"put_back", {{Role::main, handled}, {Role::secondary, rested_on.value_or("table")}}, {}};
      if (!r.record.entries.empty()) {
        const auto& seen = r.record.entries.front().objects;
        if (const auto it = seen.find(handled); it != seen.end()) {
          const Eigen::Vector3d& p = it->second.position;
          back.params["goal"] = Value{Vector{{{p.x(), Dimension::length}, {p.y(), Dimension::length}, {p.z(), Dimension::length}}}};
        }
      }
      const ActionResult put = run_one(back, own);
      if (!common.quiet) std::cout << fmt::format("  put back {} onto {}: {}\n", handled, rested_on.value_or("table"), put.outcome);
      if (put.outcome != "success") {
        const auto& end = put.record.end;
        if (end && end->grasped) held = handled;
        return {false, fmt::format("{}; putting {} back failed too: {}", r.reason, handled, put.reason)};
      }
      return {false, r.reason};
    } catch (const std::exception& e) {
      return {false, e.what()};
    }
  };
  if (teacher) {
    hooks.teacher = [&](const RelationalState& state, const std::vector<PlanStep>& applicable,
                        const std::string& why) -> std::optional<PlanStep> {
      const auto given = teacher->next(state, applicable, why);
      if (!given) return std::nullopt;
      taught[to_string(given->first)] = given->second;
      return given->first;
    };
  }
  if (!common.quiet) {
    hooks.on_plan = [](const std::vector<PlanStep>& plan) {
      std::vector<std::string> steps;
      for (const PlanStep& s : plan) steps.push_back(to_string(s));
      std::cout << fmt::format("plan: {}\n", fmt::join(steps, "; "));
    };
    hooks.on_learned = [](const LearnedPrecondition& l) {
      std::cout << fmt::format("learned: pre {} {{ {} }}  ({})\n", l.action, to_string(l.literal), l.from);
    };
  }

  std::signal(SIGINT, on_interrupt);
  const auto wall_start = std::chrono::steady_clock::now();
  const PlanExecution done =
      execute_plans(context.problem, hooks, {options.max_length, options.max_failures, 4 * options.max_length});
  std::signal(SIGINT, SIG_DFL);
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  if (done.steps.empty() && !done.reached && !all.interrupted) {
    // Nothing could be done: as without --run, no plan is bad input, and there is no run to keep.
    std::cerr << fmt::format("lamrun plan: {} from scene {}\n", done.reason, scene.name);
    return 2;
  }
  all.success = done.reached;
  all.reason = done.reached ? std::string() : done.reason;
  all.sim_time = backend.time();

  const std::filesystem::path out = !run_options.out.empty() ? std::filesystem::path(run_options.out)
                                                             : std::filesystem::path("lam-out") / ("plan-" + context.goal->name + "-" + timestamp());
  const RunIdentity who{context.file.string(), context.robot_name, run_options.backend, context.seed};
  nlohmann::json report = report_json(all, who, wall);
  nlohmann::json plans = nlohmann::json::array(), steps = nlohmann::json::array(), learned = nlohmann::json::array();
  for (const auto& p : done.plans) {
    nlohmann::json one = nlohmann::json::array();
    for (const PlanStep& s : p) one.push_back(to_string(s));
    plans.push_back(one);
  }
  for (const ExecutedStep& s : done.steps) steps.push_back(step_json(s));
  for (const LearnedPrecondition& l : done.learned)
    learned.push_back({{"action", l.action}, {"literal", to_string(l.literal)}, {"from", l.from}});
  report["plan"] = {{"goal", context.goal->name}, {"reached", done.reached}, {"plans", plans}, {"steps", steps}, {"learned", learned}};
  if (!write_run_outputs(out, report, trace, all, who, context.placed, scene, run_options.png)) return 2;
  if (!options.learn.empty() && !done.learned.empty() && !append_learned(options.learn, done.learned, context)) {
    std::cerr << fmt::format("lamrun plan: --learn: cannot write {}\n", options.learn.string());
    return 2;
  }

  const int failed = static_cast<int>(std::count_if(done.steps.begin(), done.steps.end(), [](const ExecutedStep& s) { return !s.success; }));
  if (!common.quiet) {
    std::cout << fmt::format("\ngoal {}: {} after {} step{} ({} failed), {:.1f} s simulated, {:.2f} s wall. Output: {}\n",
                             context.goal->name, done.reached ? "reached" : "NOT reached", done.steps.size(),
                             done.steps.size() == 1 ? "" : "s", failed,
                             all.sim_time, wall, out.string());
    if (!done.learned.empty() && !options.learn.empty())
      std::cout << fmt::format("{} precondition{} learned, appended to {}\n", done.learned.size(),
                               done.learned.size() == 1 ? "" : "s", options.learn.string());
  }
  if (!done.reached) std::cerr << fmt::format("lamrun plan: goal {} not reached: {}\n", context.goal->name, done.reason);
  // As a task's run: exit 0 only when every action succeeded and the goal holds at the end.
  if (done.reached && failed > 0 && !common.quiet)
    std::cout << fmt::format("{} step{} failed on the way: exit 1 (0 is for the goal reached with every step succeeding)\n",
                             failed, failed == 1 ? "" : "s");
  return all.interrupted ? 130 : done.reached && failed == 0 ? 0 : 1;
}

}  // namespace lam::tools
