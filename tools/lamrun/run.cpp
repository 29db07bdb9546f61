// lamrun FILE.act [TASK]: run a task on a backend, show progress, leave trace.csv and report.json.

#include <unistd.h>

#include <atomic>
#include <chrono>
#include <csignal>
#include <filesystem>
#include <iostream>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "commands.hpp"
#include "run_outputs.hpp"
#include "lam/core/did_you_mean.hpp"
#include "lam/core/plugin_registry.hpp"
#include "lam/core/task_runner.hpp"
#include "lam/dsl/load.hpp"

namespace lam::tools {

namespace {

std::atomic<bool> g_stop{false};
void on_interrupt(int) { g_stop = true; }

}  // namespace

int run(const std::filesystem::path& file, const std::string& task_name, const CommonOptions& options,
        const RunOptions& run_options, const RunHooks& hooks) {
  PluginRegistry registry;
  registry.load_from(PluginRegistry::search_path(options.plugin_path));
  const std::optional<dsl::LoadResult> loaded = load_to_run(file, options, registry);
  if (!loaded) return 2;
  const dsl::Program& program = loaded->program;

  const Task* task = task_to_run(program, file, task_name);
  if (!task) return 2;
  const Scene& scene = program.scenes.at(task->scene);
  std::string robot_name = !options.robot.empty() ? options.robot : scene.robot.value_or("");
  if (hooks.robot) {
    try {
      robot_name = hooks.robot(program, robot_name, !options.robot.empty());
    } catch (const std::invalid_argument& e) {
      std::cerr << "lamrun: " << e.what() << "\n";
      return 2;
    }
  }
  if (robot_name.empty()) {
    std::cerr << fmt::format("lamrun: scene {} has no robot; add `robot NAME` to it or pass --robot NAME\n", scene.name);
    return 2;
  }
  auto robot = program.robots.find(robot_name);
  if (robot == program.robots.end()) {
    std::cerr << fmt::format("lamrun: no robot '{}' is declared\n", robot_name);
    return 2;
  }
  // The robot where the scene puts it (`robot NAME at (…)`): one base for the world and the primitives.
  const RobotDecl placed = robot->second.placed_at(scene.robot_at);
  const unsigned seed = run_seed(scene, run_options);

  RunWorld world;
  try {
    world = open_world(registry, run_options.backend, scene, program.classes, placed, seed);
  } catch (const std::exception& e) {
    std::cerr << "lamrun: " << e.what() << "\n";
    return 2;
  }
  Backend& backend = *world.backend;

  const bool tty = ::isatty(STDOUT_FILENO) != 0;
  RunSettings settings;
  settings.stop = &g_stop;
  apply_declared_settings(placed, scene, settings);
  const auto progress_start = std::chrono::steady_clock::now();
  if (!options.quiet) {
    settings.on_progress = [&](const Progress& p) {
      // The real-time factor so far, and an estimate of the wall time left: the simulated time
      // per column done so far, over the columns still to go (a rough guess, honest about it).
      const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - progress_start).count();
      const double rtf = wall > 0.05 ? p.sim_time / wall : 0.0;
      const double done = (p.action - 1) + (p.columns > 0 ? static_cast<double>(p.column - 1) / p.columns : 0.0);
      const double eta = done > 0.2 && rtf > 0 ? p.sim_time / done * (p.actions - done) / rtf : -1.0;
      if (run_options.json) {
        nlohmann::json j{{"event", "progress"}, {"action", p.action}, {"actions", p.actions}, {"id", p.action_id}, {"column", p.column},
                         {"columns", p.columns}, {"primitive", p.primitive}, {"sim_time", p.sim_time},
                         {"real_time_factor", rtf}};
        if (eta >= 0) j["eta_s"] = eta;
        std::cout << j.dump() << std::endl;
      } else {
        const std::string line =
            fmt::format("[{}/{}] {:<18} column {}/{}  {:<20} t = {:7.2f} s  {:4.0f}x  ETA {}", p.action, p.actions,
                        p.action_id, p.column, p.columns, p.primitive, p.sim_time, rtf,
                        eta >= 0 ? fmt::format("{:.0f} s", std::ceil(eta)) : std::string("?"));
        std::cout << (tty ? "\r\033[K" + line : line + "\n") << std::flush;
      }
    };
  }
  if (hooks.on_start) hooks.on_start(task->name, robot_name, seed);
  settings.on_action = hooks.on_action;
  settings.on_sample = hooks.on_sample;
  std::signal(SIGINT, on_interrupt);
  Trace trace;
  const auto wall_start = std::chrono::steady_clock::now();
  TaskResult result;
  try {
    PrimitiveFactory primitives = [&](const std::string& name) {
      return registry.create_as<Primitive>(ComponentKind::primitive, name);
    };
    if (hooks.performer) primitives = hooks.performer(std::move(primitives));
    result = run_task({task, &program.ontology, &program.classes, &scene, &placed}, backend, primitives, world.sensors,
                      settings, &trace);
  } catch (const std::exception& e) {
    std::cerr << "\nlamrun: " << e.what() << "\n";
    return 2;
  }
  std::signal(SIGINT, SIG_DFL);
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  if (tty && !options.quiet && !run_options.json) std::cout << "\n";

  const std::filesystem::path out = !run_options.out.empty()
                                        ? std::filesystem::path(run_options.out)
                                        : std::filesystem::path("lam-out") / (task->name + "-" + timestamp());
  const RunIdentity who{file.string(), robot_name, run_options.backend, seed};
  if (!write_run_outputs(out, report_json(result, who, wall), trace, result, who, placed, scene, run_options.png)) return 2;
  if (hooks.on_end) hooks.on_end(trace, result, out);

  // The summary: on stdout, or on stderr with --json (stdout holds only JSON lines). --quiet
  // leaves it out but still says why a task did not succeed.
  std::ostream& summary = run_options.json ? std::cerr : std::cout;
  const char* outcome = result.interrupted ? "interrupted" : result.success ? "success" : "failure";
  if (!options.quiet) {
    summary << fmt::format("\n{:<3} {:<18} {:<9} {:>9} {:>8}  {}\n", "#", "action", "outcome", "duration", "retries",
                           "SEC as defined");
    for (const ActionResult& a : result.actions)
      summary << fmt::format("{:<3} {:<18} {:<9} {:>8.1f}s {:>8}  {}\n", a.index, a.action, a.outcome,
                             a.t_end - a.t_start, a.recoveries.size(),
                             a.outcome == "not_run" ? "-" : a.sec_match ? "yes" : "no");
    summary << fmt::format("\n{}: {} in {:.1f} s simulated, {:.2f} s wall ({:.0f}x real time). Output: {}\n",
                           task->name, result.success ? "success" : result.interrupted ? "INTERRUPTED" : "FAILURE",
                           result.sim_time, wall, wall > 0 ? result.sim_time / wall : 0.0, out.string());
    if (!result.success) summary << result.reason << "\n";
  } else if (!result.success) {
    std::cerr << fmt::format("lamrun: {}: {}: {}\n", task->name, outcome, result.reason);
  }
  if (run_options.json) {
    nlohmann::json outputs{{"dir", out.string()}, {"report", (out / "report.json").string()},
                           {"trace", (out / "trace.csv").string()}, {"replay", (out / "replay.html").string()},
                           {"adt", (out / "adt").string()}};
    std::cout << nlohmann::json{{"event", "result"},
                                {"outcome", outcome},
                                {"task", task->name},
                                {"reason", result.reason.empty() ? nlohmann::json(nullptr) : nlohmann::json(result.reason)},
                                {"outputs", outputs}}
                     .dump()
              << std::endl;
  }
  return result.interrupted ? 130 : result.success ? 0 : 1;
}

}  // namespace lam::tools
