// lamrun compile "INSTRUCTION" --scene FILE.act[:SCENE] --adt-db DIR...: a new instruction
// compiled from the ontology and a database of action data tables, written as .act and, with
// --run, executed, falling back to the next candidates where a column fails (thesis 3.3.2, 3.5;
// docs/compilation.md).

#include <algorithm>
#include <fstream>
#include <iostream>

#include <fmt/format.h>

#include "commands.hpp"
#include "lam/adt/adt_xml.hpp"
#include "lam/compile/adt_database.hpp"
#include "lam/compile/compiled_action.hpp"
#include "lam/compile/instruction.hpp"
#include "lam/compile/scene_analysis.hpp"
#include "lam/core/backend.hpp"
#include "lam/core/did_you_mean.hpp"

namespace lam::tools {
namespace {

using namespace lam::compile;

struct SceneChoice {
  std::filesystem::path file;
  std::string scene;  ///< empty: the file's only one
};

SceneChoice split_scene(const std::string& arg) {
  // FILE.act:SCENE — the last colon after the .act extension.
  const auto colon = arg.rfind(':');
  if (colon != std::string::npos && colon > 0 && arg.find(".act", 0) != std::string::npos && colon > arg.rfind(".act"))
    return {arg.substr(0, colon), arg.substr(colon + 1)};
  return {arg, {}};
}

std::string primitive_label(const DesiredPrimitive& d) {
  return d.target.empty() ? d.name : fmt::format("{}({})", d.name, d.target);
}

/// The object and its class: "bottle1 (glass_bottle)".
std::string object_label(const std::string& object, const SceneFacts& facts) {
  const auto it = facts.classes.find(object);
  return it == facts.classes.end() ? object : fmt::format("{} ({})", object, it->second);
}

void print_parse(const Instruction& instruction, const std::vector<std::map<Role, std::string>>& bound,
                 const Ontology& ontology, const SceneFacts& facts) {
  std::cout << fmt::format("Instruction: {}\n", instruction.text);
  for (std::size_t k = 0; k < instruction.actions.size(); ++k) {
    const ParsedAction& p = instruction.actions[k];
    std::cout << fmt::format("\n  action {}    {}  (\"{}\")\n", k + 1, p.action, p.verb);
    const ActionDef& a = *ontology.find(p.action);
    for (const RoleDecl& d : a.roles) {
      if (d.role == Role::manipulator || is_support(d.role) || d.same_as) continue;
      const auto it = bound[k].find(d.role);
      const auto phrase = p.phrases.find(d.role);
      std::cout << fmt::format("  {:<10} {:<34} {}\n", role_name(d.role),
                               it == bound[k].end() ? "-" : object_label(it->second, facts),
                               phrase != p.phrases.end()  ? fmt::format("\"{}\"", phrase->second)
                               : it != bound[k].end()     ? "(from what the objects rest on)"
                                                          : "");
    }
  }
}

void print_candidates(const CompiledAction& c, const AdtDatabase& db, const Ontology& ontology) {
  std::cout << fmt::format("\nCandidates for {} (thesis Table 3.5: the ontology's, * where the database has one; "
                           "level: Table 3.6's order, docs/compilation.md):\n",
                           c.tmpl->id);
  for (const auto& step : c.steps) {
    for (const Replacement& r : step) {
      std::string from_ontology;
      for (const OntologyCandidate& o : ontology_candidates(r.desired, ontology)) {
        const bool executed = std::any_of(r.candidates.begin(), r.candidates.end(), [&](const Candidate& k) {
          return k.example->column == o.column && k.example->index == o.index && same_action(db.tables()[k.example->table].table.name, o.action);
        });
        from_ontology += fmt::format("{}{}{} {}.{}", from_ontology.empty() ? "" : ", ", o.action, executed ? "*" : "",
                                     o.column, o.index);
      }
      std::cout << fmt::format("  {}.{} {:<24} {} candidate{}\n", r.desired.column, r.desired.index,
                               primitive_label(r.desired), r.candidates.size(), r.candidates.size() == 1 ? "" : "s");
      if (!from_ontology.empty()) std::cout << "      ontology: " << from_ontology << "\n";
      const std::size_t shown = std::min<std::size_t>(r.candidates.size(), 3);
      for (std::size_t i = 0; i < shown; ++i) {
        const Candidate& k = r.candidates[i];
        const adt::ActionDataTable& t = db.tables()[k.example->table].table;
        std::string objects;
        for (Role role : {Role::main, Role::primary, Role::secondary})
          if (auto o = t.objects.find(role); o != t.objects.end())
            objects += fmt::format("{}{}", objects.empty() ? "" : ", ", o->second.cls);
        std::cout << fmt::format("      {:>2}  {:<16} {}.{}  level {:>2} ({}): {}  {}\n", i + 1, t.name,
                                 k.example->column, k.example->index, k.level,
                                 level_text(k.level, focus_of(r.desired.target)), objects,
                                 db.tables()[k.example->table].source.string());
      }
      if (r.candidates.size() > shown) std::cout << fmt::format("      … {} more\n", r.candidates.size() - shown);
    }
  }
}

void print_replacements(const CompiledAction& c, const AdtDatabase& db) {
  std::cout << fmt::format("\nCompiled {} (thesis Table 3.8):\n", c.id);
  std::cout << fmt::format("  {:<6} {:<3} {:<24} {:<16} {:<6} {:<3} {:<6} {}\n", "state", "#", "primitive",
                           "replacement", "state", "#", "level", "source");
  for (const auto& step : c.steps) {
    for (const Replacement& r : step) {
      if (r.chosen < 0) {
        std::cout << fmt::format("  {:<6} {:<3} {:<24} {}\n", r.desired.column, r.desired.index,
                                 primitive_label(r.desired),
                                 r.candidates.empty() ? "(template: no candidate)" : "(template: the candidates' parameters tried)");
        continue;
      }
      const Candidate& k = r.candidates[static_cast<std::size_t>(r.chosen)];
      std::cout << fmt::format("  {:<6} {:<3} {:<24} {:<16} {:<6} {:<3} {:<6} {}\n", r.desired.column, r.desired.index,
                               primitive_label(r.desired), db.tables()[k.example->table].table.name, k.example->column,
                               k.example->index, k.level, db.tables()[k.example->table].source.string());
    }
  }
}

/// A name not yet taken: `base`, else `base_2`, `base_3`, …
template <typename Taken>
std::string free_name(const std::string& base, Taken taken) {
  if (!taken(base)) return base;
  for (int n = 2;; ++n)
    if (const std::string name = fmt::format("{}_{}", base, n); !taken(name)) return name;
}

/// Where a run failed: the action (1-based), the column it failed in, and its reason.
struct Failure {
  int action = 0;
  int column = 0;
  std::string reason;
};

Failure failure_of(const TaskResult& result) {
  for (const ActionResult& a : result.actions)
    if (a.outcome == "failure") return {a.index, std::max(1, a.column_reached), a.reason};
  return {};
}

/// Copies a run's ADTs into the database folder `db`, their recording pointing back at the run.
int store_adts(const std::filesystem::path& run_dir, const std::filesystem::path& db, const std::string& name) {
  const std::filesystem::path target = db / "compiled" / name;
  int stored = 0;
  std::error_code ec;
  for (const auto& entry : std::filesystem::directory_iterator(run_dir / "adt", ec)) {
    if (entry.path().extension() != ".xml") continue;
    adt::ActionDataTable t = adt::read_adt(entry.path());
    t.recording_uri = std::filesystem::relative(std::filesystem::absolute(run_dir / "trace.csv"),
                                                std::filesystem::absolute(target))
                          .string();
    adt::write_adt(target / entry.path().filename(), t);
    ++stored;
  }
  return stored;
}

}  // namespace

int compile(const CompileOptions& options, const CommonOptions& common, const RunOptions& run_options) {
  const SceneChoice choice = split_scene(options.scene);
  PluginRegistry registry;
  registry.load_from(PluginRegistry::search_path(common.plugin_path));
  const std::optional<dsl::LoadResult> loaded = load_to_run(choice.file, common, registry);
  if (!loaded) return 2;
  const dsl::Program& program = loaded->program;

  // The scene: the one named, or the file's only one.
  std::string scene_name = choice.scene;
  if (scene_name.empty()) {
    std::vector<std::string> own;
    for (const auto& [name, s] : program.scenes) own.push_back(name);
    if (own.size() != 1) {
      std::cerr << fmt::format("lamrun compile: {} has {} scenes; name one: --scene {}:SCENE\n", choice.file.string(),
                               own.size(), choice.file.string());
      return 2;
    }
    scene_name = own.front();
  }
  const auto scene_it = program.scenes.find(scene_name);
  if (scene_it == program.scenes.end()) {
    std::vector<std::string> names;
    for (const auto& [name, s] : program.scenes) names.push_back(name);
    std::cerr << fmt::format("lamrun compile: {} has no scene '{}'{}\n", choice.file.string(), scene_name,
                             did_you_mean(scene_name, names));
    return 2;
  }
  const Scene& scene = scene_it->second;

  // The database.
  std::vector<std::string> db_errors;
  AdtDatabase db;
  try {
    db = read_database(options.databases, db_errors);
  } catch (const std::runtime_error& e) {
    std::cerr << "lamrun compile: --adt-db: " << e.what() << "\n";
    return 2;
  }
  if (!db_errors.empty()) {
    for (const std::string& e : db_errors) std::cerr << e << "\n";
    std::cerr << fmt::format("lamrun compile: the database has {} broken ADT{} (lamrun adt check names them); mend or "
                             "remove them\n",
                             db_errors.size(), db_errors.size() == 1 ? "" : "s");
    return 2;
  }

  // 1. Parse the instruction.
  Instruction instruction;
  try {
    instruction = parse_instruction(options.instruction, program.ontology, scene, program.classes);
  } catch (const InstructionError& e) {
    std::cerr << fmt::format("lamrun compile: cannot parse the instruction\n  {}\n  {}^\n  {}\n", options.instruction,
                             std::string(e.offset(), ' '), e.what());
    return 2;
  }

  // 2. Analyse the scene: what perception sees, what each object rests on.
  std::string robot_name = !common.robot.empty() ? common.robot : scene.robot.value_or("");
  const auto robot = program.robots.find(robot_name);
  if (robot == program.robots.end()) {
    std::cerr << fmt::format("lamrun compile: {}\n", robot_name.empty()
                                                         ? fmt::format("scene {} has no robot; add `robot NAME` to it or pass --robot NAME", scene.name)
                                                         : fmt::format("no robot '{}' is declared", robot_name));
    return 2;
  }
  const RobotDecl placed = robot->second.placed_at(scene.robot_at);
  SceneFacts facts;
  try {
    const std::shared_ptr<Backend> backend = registry.create_as<Backend>(ComponentKind::backend, run_options.backend);
    backend->load({&scene, &program.classes, &placed, run_options.seed});
    Perception& perception = backend->perception();
    for (const PerceivedObject& o : perception.perceive()) {
      if (const SceneObject* so = scene.find(o.name)) facts.classes[o.name] = so->cls;
      if (auto under = perception.support_of(o.name)) facts.rests_on[o.name] = *under;
    }
  } catch (const std::exception& e) {
    std::cerr << "lamrun compile: " << e.what() << "\n";
    return 2;
  }
  std::vector<std::map<Role, std::string>> bound;
  try {
    bound = bind_instruction(instruction, program.ontology, facts);
  } catch (const BindingError& e) {
    std::cerr << "lamrun compile: " << e.what() << "\n";
    return 2;
  }
  for (const auto& roles : bound)
    for (const auto& [role, object] : roles)
      if (!facts.classes.count(object)) {
        std::cerr << fmt::format("lamrun compile: {} is not seen in scene {}: the {} cannot be {}\n", object, scene.name,
                                 role_name(role), object);
        return 2;
      }
  if (!common.quiet) print_parse(instruction, bound, program.ontology, facts);

  // Where the compiled task goes, and the names it takes.
  const std::filesystem::path out_dir = !run_options.out.empty()
                                            ? std::filesystem::path(run_options.out)
                                            : std::filesystem::path("lam-out") / ("compile-" + timestamp());
  const std::filesystem::path output = !options.output.empty() ? options.output : out_dir / "compiled.act";
  // The folder's own name, naming the stored ADTs (a trailing slash in --out or not).
  const std::string out_name = (std::filesystem::absolute(out_dir) / "").lexically_normal().parent_path().filename().string();
  const std::string task_name = free_name("compiled", [&](const std::string& n) { return program.find_task(n) != nullptr; });
  std::vector<std::string> ids;
  for (const ParsedAction& p : instruction.actions)
    ids.push_back(free_name(p.action + "_compiled", [&](const std::string& n) {
      return program.ontology.find(n) != nullptr || std::find(ids.begin(), ids.end(), n) != ids.end();
    }));

  // 3.–6. Template, candidates, ranking, the compiled task written; 7. with --run, executed, the
  // failing column's primitives moved on to their next candidates for the next attempt.
  std::vector<PassedOver> passed(instruction.actions.size());
  const int attempts = options.run ? std::max(1, options.attempts) : 1;
  for (int attempt = 1; attempt <= attempts; ++attempt) {
    std::vector<CompiledAction> compiled;
    for (std::size_t k = 0; k < instruction.actions.size(); ++k) {
      const ActionDef& tmpl = *program.ontology.find(instruction.actions[k].action);
      RoleClasses classes;
      for (const auto& [role, object] : bound[k]) classes[role] = facts.classes.at(object);
      compiled.push_back(compile_action(tmpl, ids[k], invoked_roles(tmpl, bound[k]), classes, db, program.classes, passed[k]));
    }
    if (!common.quiet) {
      for (const CompiledAction& c : compiled) {
        if (attempt == 1) print_candidates(c, db, program.ontology);
        print_replacements(c, db);
      }
    }
    std::error_code ec;
    std::filesystem::create_directories(std::filesystem::absolute(output).parent_path(), ec);
    const std::filesystem::path scene_file = std::filesystem::absolute(choice.file);
    std::string import = std::filesystem::relative(scene_file, std::filesystem::absolute(output).parent_path(), ec).string();
    if (ec || import.empty()) import = scene_file.string();
    std::string text = fmt::format(
        "# Compiled by `lamrun compile` (docs/compilation.md) from the instruction\n#   {}\n# in scene {} of {}, "
        "with {} ADT{} of {}.\nimport \"{}\"\n\n",
        instruction.text, scene.name, choice.file.string(), db.tables().size(), db.tables().size() == 1 ? "" : "s",
        [&] {
          std::string dirs;
          for (const auto& d : options.databases) dirs += (dirs.empty() ? "" : ", ") + d.string();
          return dirs.empty() ? std::string("no database") : dirs;
        }(),
        import);
    for (const CompiledAction& c : compiled) text += action_text(c, db) + "\n";
    text += fmt::format("task {} in {} {{\n", task_name, scene.name);
    for (const CompiledAction& c : compiled) text += "  " + invocation_text(c) + "\n";
    text += "}\n";
    {
      std::ofstream f(output);
      f << text;
      if (!f) {
        std::cerr << fmt::format("lamrun compile: cannot write {}\n", output.string());
        return 2;
      }
    }
    // The compiled file must load as any .act does; if it does not, that is lam's fault.
    CommonOptions quiet = common;
    quiet.quiet = true;
    if (!load_to_run(output, quiet, registry)) {
      std::cerr << fmt::format("lamrun compile: internal error: the compiled {} does not load\n", output.string());
      return 2;
    }
    if (!common.quiet) std::cout << fmt::format("\nWrote {} (task {})\n", output.string(), task_name);
    if (!options.run) return 0;

    RunOptions attempt_options = run_options;
    attempt_options.out = (out_dir / fmt::format("attempt-{}", attempt)).string();
    if (!common.quiet) std::cout << fmt::format("\nAttempt {}: lamrun {} {}\n", attempt, output.string(), task_name);
    Failure failure;
    RunHooks hooks;
    hooks.on_end = [&](const Trace&, const TaskResult& result, const std::filesystem::path&) { failure = failure_of(result); };
    const int code = run(output, task_name, common, attempt_options, hooks);
    if (code != 0 && code != 1) return code;
    // Each attempt keeps the task it ran beside its outputs.
    std::filesystem::copy_file(output, std::filesystem::path(attempt_options.out) / "compiled.act",
                               std::filesystem::copy_options::overwrite_existing, ec);
    const auto store = [&] {
      if (!options.store || options.databases.empty()) return;
      try {
        const int n = store_adts(attempt_options.out, options.databases.front(),
                                 fmt::format("{}-attempt-{}", out_name, attempt));
        if (!common.quiet)
          std::cout << fmt::format("Stored {} ADT{} in {}\n", n, n == 1 ? "" : "s",
                                   (options.databases.front() / "compiled").string());
      } catch (const std::exception& e) {
        std::cerr << "lamrun compile: cannot store the ADTs: " << e.what() << "\n";
      }
    };
    if (code == 0) {
      store();
      if (!common.quiet)
        std::cout << fmt::format("\ncompiled: success on attempt {} of {}\n", attempt, attempts);
      return 0;
    }
    // Thesis 3.5: "if the first one fails in execution, we can try the others".
    const int action = failure.action, column = failure.column;
    bool moved = false;
    if (action >= 1 && action <= static_cast<int>(compiled.size())) {
      const CompiledAction& c = compiled[static_cast<std::size_t>(action - 1)];
      for (std::size_t step : steps_to_retry(*c.tmpl, failure.column, failure.reason))
        for (const Replacement& r : c.steps[step]) {
          if (r.alternative + 1 >= r.alternatives) continue;  // every parameter set tried
          passed[static_cast<std::size_t>(action - 1)][{r.desired.column, r.desired.index}] = r.alternative + 1;
          moved = true;
        }
    }
    if (!moved || attempt == attempts) {
      store();
      std::cerr << fmt::format("lamrun compile: failed on attempt {}{}\n", attempt,
                               moved ? fmt::format(" of {} (--attempts)", attempts)
                                     : fmt::format(": column {} of action {} has no other parameters to try", column, action));
      return 1;
    }
    if (!common.quiet)
      std::cout << fmt::format("\nAttempt {} failed in column {} of {}: the primitives that led there take their next "
                               "candidates\n",
                               attempt, column, compiled[static_cast<std::size_t>(action - 1)].id);
  }
  return 1;
}

}  // namespace lam::tools
