// lamrun FILE.act [TASK] --in SCENE: a task written for one scene run in another, each object it
// names that the scene lacks replaced by the present object most likely to afford the same roles
// in the same actions (thesis 4.3, ROAR; docs/replacement.md).

#include <filesystem>
#include <fstream>
#include <iostream>
#include <set>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "affordances.hpp"
#include "commands.hpp"
#include "lam/core/did_you_mean.hpp"
#include "lam/core/object_repository.hpp"

namespace lam::tools {

namespace {

std::string uses_text(const std::vector<ObjectUse>& uses) {
  std::vector<std::string> out;
  for (const ObjectUse& u : uses) out.push_back(fmt::format("{} as {}", u.action, u.role));
  return fmt::format("{}", fmt::join(out, ", "));
}

std::string invocation_text(const Invocation& inv, const std::map<std::string, std::string>& replaced) {
  std::vector<std::string> args;
  for (const auto& [role, object] : inv.roles) {
    const auto it = replaced.find(object);
    args.push_back(fmt::format("{} = {}", role_name(role), it == replaced.end() ? object : it->second));
  }
  for (const auto& [name, value] : inv.params) args.push_back(fmt::format("{} = {}", name, to_string(value)));
  return fmt::format("{}({})", inv.action, fmt::join(args, ", "));
}

}  // namespace

int run_in_scene(const std::filesystem::path& file, const std::string& task_name, const ReplaceOptions& options,
                 const CommonOptions& common, const RunOptions& run_options) {
  PluginRegistry registry;
  registry.load_from(PluginRegistry::search_path(common.plugin_path));
  const std::optional<dsl::LoadResult> loaded = load_to_run(file, common, registry);
  if (!loaded) return 2;
  const dsl::Program& program = loaded->program;
  const Task* task = task_to_run(program, file, task_name);
  if (!task) return 2;
  const auto target = program.scenes.find(options.scene);
  if (target == program.scenes.end()) {
    std::vector<std::string> names;
    for (const auto& [n, s] : program.scenes) names.push_back(n);
    std::cerr << fmt::format("lamrun: --in: {} declares no scene '{}'{}\n", file.string(), options.scene,
                             did_you_mean(options.scene, names));
    return 2;
  }
  const Scene& from = program.scenes.at(task->scene);
  const Scene& to = target->second;
  if (!task->faults.empty()) {
    std::cerr << fmt::format("lamrun: --in: task {} has faults, which name the objects of scene {}; run it without them\n",
                             task->name, from.name);
    return 2;
  }
  const std::string robot = !common.robot.empty() ? common.robot : to.robot.value_or(from.robot.value_or(""));

  const std::optional<std::vector<AffordanceEvidence>> evidence = campaign_evidence(options.affordances, common, robot);
  if (!evidence) return 2;
  const ObjectRepository repository(program.classes, *evidence);

  // What the task names, in order, and the roles each takes.
  std::vector<std::string> named;
  std::map<std::string, std::vector<ObjectUse>> uses;
  for (const Invocation& inv : task->invocations)
    for (const auto& [role, object] : inv.roles) {
      if (object == "table") continue;
      if (!uses.count(object)) named.push_back(object);
      const ObjectUse use{inv.action, std::string(role_name(role))};
      if (std::find(uses[object].begin(), uses[object].end(), use) == uses[object].end()) uses[object].push_back(use);
    }
  std::set<std::string> taken(named.begin(), named.end());
  std::map<std::string, std::string> replaced;
  for (const std::string& object : named) {
    if (to.find(object)) continue;
    const SceneObject* was = from.find(object);
    const std::string cls = was ? was->cls : object;
    std::vector<std::pair<std::string, std::string>> present;
    for (const SceneObject& o : to.objects)
      if (!taken.count(o.name) && o.name != "table") present.emplace_back(o.name, o.cls);
    const std::vector<ReplacementCandidate> ranked = repository.rank(cls, uses[object], present);
    const auto judged = [&](const ReplacementCandidate& c) {
      std::string out;
      for (const UseJudgement& j : c.uses)
        out += fmt::format("\n    {} as {}: {}{}", j.use.action, j.use.role, j.acceptable ? "" : "NOT acceptable: ", j.basis);
      return out;
    };
    if (ranked.empty() || !ranked.front().acceptable) {
      std::string why;
      for (const ReplacementCandidate& c : ranked) why += fmt::format("\n  {} ({}):{}", c.object, c.cls, judged(c));
      std::cerr << fmt::format("lamrun: --in {}: no object there can take the place of {} ({}, in {}){}\n", to.name, object, cls,
                               uses_text(uses[object]), ranked.empty() ? std::string(": the scene has no object the task does not use already") : why);
      return 2;
    }
    const ReplacementCandidate& best = ranked.front();
    replaced[object] = best.object;
    taken.insert(best.object);
    if (!common.quiet) {
      std::cout << fmt::format("{} ({}) is not in scene {}: {} ({}) takes its place, likelihood {:.2f}{}\n", object, cls, to.name,
                               best.object, best.cls, best.likelihood, judged(best));
      for (std::size_t i = 1; i < ranked.size(); ++i)
        std::cout << fmt::format("  not {} ({}): {} {:.2f}\n", ranked[i].object, ranked[i].cls,
                                 ranked[i].acceptable ? "less likely," : "not acceptable,", ranked[i].likelihood);
    }
  }

  // The task rewritten for the scene, kept beside the run's outputs, and run as any task.
  const std::string new_task = fmt::format("{}_in_{}", task->name, to.name);
  const std::filesystem::path out = !run_options.out.empty() ? std::filesystem::path(run_options.out)
                                                             : std::filesystem::path("lam-out") / (new_task + "-" + timestamp());
  std::error_code ec;
  std::filesystem::create_directories(out, ec);
  const std::filesystem::path rewritten = out / "replaced.act";
  {
    std::ofstream f(rewritten);
    f << fmt::format("# Task {} of {} rewritten by lamrun --in {} (thesis 4.3; docs/replacement.md)\n", task->name,
                     file.string(), to.name);
    for (const auto& [was, now] : replaced) f << fmt::format("#   {} in place of {}\n", now, was);
    f << fmt::format("import \"{}\"\n\ntask {} in {} {{\n", std::filesystem::absolute(file).string(), new_task, to.name);
    for (const Invocation& inv : task->invocations) f << "  " << invocation_text(inv, replaced) << "\n";
    f << "}\n";
    if (!f) {
      std::cerr << fmt::format("lamrun: cannot write {}\n", rewritten.string());
      return 2;
    }
  }
  if (!common.quiet) std::cout << fmt::format("wrote {} (task {})\n\n", rewritten.string(), new_task);
  RunOptions in_scene = run_options;
  in_scene.out = out.string();
  // The repository learns (thesis Figure 4.7): how each replacement fared in its uses, as
  // campaign evidence to pass back with --affordances.
  RunHooks hooks;
  hooks.on_end = [&](const Trace&, const TaskResult& result, const std::filesystem::path& dir) {
    nlohmann::json evidence = nlohmann::json::array();
    for (const ActionResult& a : result.actions) {
      if (a.outcome == "not_run") continue;
      for (const auto& [role, object] : a.bindings) {
        const auto it = std::find_if(replaced.begin(), replaced.end(), [&](const auto& r) { return r.second == object; });
        if (it == replaced.end()) continue;
        const SceneObject* so = to.find(object);
        nlohmann::json failures = nlohmann::json::array();
        if (a.outcome != "success") failures.push_back({{"cause", a.reason}, {"trials", 1}, {"kind", "random"}});
        evidence.push_back({{"class", so ? so->cls : object}, {"action", a.action}, {"role", role},
                            {"successes", a.outcome == "success" ? 1 : 0}, {"trials", 1}, {"failures", failures}});
      }
    }
    std::ofstream(dir / "affordances.json") << evidence.dump(1) << "\n";
  };
  return run(rewritten, new_task, common, in_scene, hooks);
}

}  // namespace lam::tools
