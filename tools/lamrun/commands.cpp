#include "commands.hpp"

#include <algorithm>
#include <ctime>
#include <fstream>
#include <iostream>

#include <fmt/format.h>

#include "lam/core/category.hpp"
#include "lam/core/did_you_mean.hpp"
#include "lam/core/fsm.hpp"
#include "lam/core/planning.hpp"
#include "lam/core/plugin_registry.hpp"
#include "lam/dsl/load.hpp"
#include "plots.hpp"
#include "sec_json.hpp"

namespace lam::tools {

dsl::LoadOptions load_options(const CommonOptions& options, bool with_std, const PluginRegistry& plugins) {
  dsl::LoadOptions out;
  out.act_path.insert(out.act_path.begin(), options.act_path.begin(), options.act_path.end());
  out.with_std = with_std;
  out.robot = options.robot;
  // Calls are checked against the standard seven and whatever the plugins found provide.
  const PrimitiveCatalog found = plugins.primitives();
  for (const std::string& name : found.names()) out.primitives.add(*found.find(name));
  return out;
}

namespace {

dsl::LoadOptions load_options(const CommonOptions& options, bool with_std) {
  PluginRegistry registry;
  registry.load_from(PluginRegistry::search_path(options.plugin_path));
  return load_options(options, with_std, registry);
}

void print_diagnostics(const std::vector<dsl::Diagnostic>& diagnostics) {
  for (const dsl::Diagnostic& d : diagnostics) std::cerr << dsl::format(d);
}

/// The library (std.act) plus the given files; nullopt (after reporting) when it has errors.
std::optional<dsl::LoadResult> load_library(const std::vector<std::filesystem::path>& files,
                                            const CommonOptions& options) {
  dsl::LoadResult result = dsl::load_files(files, load_options(options, true));
  print_diagnostics(result.diagnostics);
  if (!result.ok()) {
    std::cerr << "lamrun: the action library has errors\n";
    return std::nullopt;
  }
  return result;
}

const ActionDef* find_action(const Ontology& ontology, const std::string& name) {
  if (const ActionDef* a = ontology.find(name)) return a;
  std::cerr << fmt::format("lamrun: unknown action '{}'{}; 'lamrun list' shows them all\n", name,
                           did_you_mean(name, ontology.names()));
  return nullptr;
}

std::string calls(const std::vector<PrimitiveCall>& list) {
  std::string out;
  for (std::size_t i = 0; i < list.size(); ++i) out += (i ? ", " : "") + to_string(list[i]);
  return out;
}

std::string role_list(const ActionDef& a) {
  std::string out;
  for (std::size_t i = 0; i < a.roles.size(); ++i) {
    out += (i ? ", " : "") + std::string(role_name(a.roles[i].role));
    if (a.roles[i].same_as) out += " = " + std::string(role_name(*a.roles[i].same_as));
  }
  return out;
}

void print_category(const Ontology& ontology, const CategoryNode& node, std::vector<std::string>& path,
                    int depth) {
  path.emplace_back(node.name);
  std::cout << fmt::format("{:{}}{} — {}\n", "", depth * 2, node.name, node.title);
  for (const ActionDef* a : ontology.in_category(path)) {
    std::string aka = a->aliases.empty() ? "" : fmt::format(" (aka {})", fmt::join(a->aliases, ", "));
    std::cout << fmt::format("{:{}}{:<44} {}\n", "", depth * 2 + 4, a->id + aka, a->title);
  }
  if (!node.children.empty() || depth > 0) {
    if (node.children.empty() && ontology.in_category(path).empty())
      std::cout << fmt::format("{:{}}(none)\n", "", depth * 2 + 4);
  }
  for (const CategoryNode& child : node.children) print_category(ontology, child, path, depth + 1);
  path.pop_back();
}

}  // namespace

unsigned run_seed(const Scene& scene, const RunOptions& options) {
  if (!options.seed_given && scene.properties.count("seed"))
    return static_cast<unsigned>(scene.properties.at("seed").quantity()->value);
  return options.seed;
}

std::string timestamp() {
  const std::time_t now = std::time(nullptr);
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y%m%d-%H%M%S", std::localtime(&now));
  return buf;
}

const Task* task_to_run(const dsl::Program& program, const std::filesystem::path& file, const std::string& task_name) {
  if (!task_name.empty()) {
    if (const Task* task = program.find_task(task_name)) return task;
    std::vector<std::string> names;
    for (const Task& t : program.tasks) names.push_back(t.name);
    std::cerr << fmt::format("lamrun: {} has no task '{}'{}\n", file.string(), task_name, did_you_mean(task_name, names));
    return nullptr;
  }
  if (program.tasks.size() == 1) return &program.tasks.front();
  if (program.tasks.empty())
    std::cerr << fmt::format("lamrun: {} has no task; write one (task NAME in SCENE {{ ... }}, docs/dsl.md)\n", file.string());
  else
    std::cerr << fmt::format("lamrun: {} has {} tasks; name the one to run: lamrun {} TASK\n", file.string(),
                             program.tasks.size(), file.string());
  return nullptr;
}

std::optional<dsl::LoadResult> load_to_run(const std::filesystem::path& file, const CommonOptions& options,
                                           const PluginRegistry& plugins) {
  dsl::LoadResult loaded = dsl::load_files({file}, load_options(options, false, plugins));
  for (const dsl::Diagnostic& d : loaded.diagnostics) std::cerr << dsl::format(d);
  if (!loaded.ok()) return std::nullopt;
  return loaded;
}

int plot_pngs(const std::filesystem::path& run_dir) {
  int rendered = 0;
  for (const char* name : {"timeline", "trajectory"}) {
    const std::filesystem::path svg = run_dir / (std::string(name) + ".svg");
    std::error_code ec;
    if (!std::filesystem::is_regular_file(svg, ec)) continue;
    const std::filesystem::path png = run_dir / (std::string(name) + ".png");
    if (const std::string why = plots::render_png(svg, png); !why.empty()) {
      std::cerr << fmt::format("lamrun plot: {}: {}\n", svg.string(), why);
      return 2;
    }
    ++rendered;
  }
  if (rendered == 0) {
    std::cerr << fmt::format("lamrun plot: {} has no timeline.svg or trajectory.svg (is it a run's output directory?)\n",
                             run_dir.string());
    return 2;
  }
  return 0;
}

int check(const std::vector<std::filesystem::path>& files, const CommonOptions& options) {
  // A file that is not there is a wrong input (exit 2, as a run), not a file with errors.
  for (const std::filesystem::path& f : files) {
    std::error_code ec;
    if (!std::filesystem::is_regular_file(f, ec) || !std::ifstream(f)) {
      std::cerr << fmt::format("{}: error: {}\n", f.string(),
                               std::filesystem::is_directory(f, ec) ? "is a folder, not an .act file" : "cannot open the file");
      return 2;
    }
  }
  const dsl::LoadResult result = dsl::load_files(files, load_options(options, false));
  print_diagnostics(result.diagnostics);
  if (!options.robot.empty() && dsl::error_count(result.diagnostics) == 0 && !result.program.robots.count(options.robot)) {
    std::cerr << fmt::format("lamrun check: no robot '{}' is declared (import \"std.act\" for the standard robots)\n", options.robot);
    return 2;
  }
  const std::size_t errors = dsl::error_count(result.diagnostics);
  if (errors) {
    std::cerr << fmt::format("lamrun check: {} error{}\n", errors, errors == 1 ? "" : "s");
    return 1;
  }
  if (!options.quiet) {
    const dsl::Program& p = result.program;
    std::cout << fmt::format("ok: {} file{}, {} actions, {} classes, {} robots, {} scenes, {} tasks, {} goals, {} campaigns\n",
                             p.files.size(), p.files.size() == 1 ? "" : "s", p.ontology.actions().size(),
                             p.classes.names().size(), p.robots.size(), p.scenes.size(), p.tasks.size(),
                             p.goals.size(), p.campaigns.size());
  }
  return 0;
}

int list(const std::vector<std::filesystem::path>& files, const CommonOptions& options) {
  auto lib = load_library(files, options);
  if (!lib) return 2;
  const Ontology& ontology = lib->program.ontology;
  std::cout << fmt::format("Ontology of actions (thesis Table 2.5), {} actions\n\n", ontology.actions().size());
  std::vector<std::string> path;
  for (const CategoryNode& top : category_tree()) print_category(ontology, top, path, 0);
  // Actions in categories the thesis's tree does not have.
  std::vector<const ActionDef*> other;
  for (const ActionDef& a : ontology.actions()) {
    if (!find_category(a.category)) other.push_back(&a);
  }
  if (!other.empty()) {
    std::cout << "other categories\n";
    for (const ActionDef* a : other)
      std::cout << fmt::format("    {:<32} {} [{}]\n", a->id, a->title, category_to_string(a->category));
  }
  return 0;
}

int show(const std::string& name, const std::vector<std::filesystem::path>& files, const CommonOptions& options,
         bool json) {
  auto lib = load_library(files, options);
  if (!lib) return 2;
  const ActionDef* a = find_action(lib->program.ontology, name);
  if (!a) return 2;
  if (json) {
    nlohmann::json roles = nlohmann::json::array(), primitives = nlohmann::json::array();
    for (const RoleDecl& r : a->roles) roles.push_back(std::string(role_name(r.role)));
    for (std::size_t i = 0; i < a->steps.size(); ++i) {
      nlohmann::json list = nlohmann::json::array();
      for (const PrimitiveCall& call : a->steps[i]) list.push_back(to_string(call));
      primitives.push_back({{"column", i + 1}, {"calls", list}});
    }
    nlohmann::json same = nlohmann::json::object();
    for (const RoleDecl& r : a->roles)
      if (r.same_as) same[std::string(role_name(r.role))] = std::string(role_name(*r.same_as));
    std::cout << nlohmann::json{{"id", a->id},
                                {"title", a->title},
                                {"aliases", a->aliases},
                                {"category", category_to_string(a->category)},
                                {"roles", roles},
                                {"same_as", same},
                                {"sec", sec_json(a->sec)},
                                {"primitives", primitives}}
                     .dump()
              << "\n";
    return 0;
  }
  std::cout << fmt::format("{} — {}\n", a->id, a->title);
  if (!a->aliases.empty()) std::cout << fmt::format("aliases:  {}\n", fmt::join(a->aliases, ", "));
  std::cout << fmt::format("category: {}\n", category_to_string(a->category));
  std::cout << fmt::format("roles:    {}\n\n", role_list(*a));

  const std::size_t n = a->sec.columns();
  std::size_t width = 16;
  for (const SecRow& r : a->sec.rows()) width = std::max(width, to_string(r.pair).size() + 2);
  std::string header = fmt::format("{:<{}}", "Relation / State", width);
  for (std::size_t c = 1; c <= n; ++c) header += fmt::format("{:>3}", c);
  std::cout << header << "   type        rules\n";
  for (const SecRow& r : a->sec.rows()) {
    std::string line = fmt::format("{:<{}}", to_string(r.pair), width);
    for (Rel v : r.values) line += fmt::format("{:>3}", to_char(v));
    const RowRules* rules = a->rules_for(r.pair);
    line += fmt::format("   {:<11} {}", row_type_name(r.type()),
                        rules ? fmt::format("{}", fmt::join(rules->rules, ", ")) : "vision");
    std::cout << line << "\n";
  }
  std::cout << "\nPrimitives (transition: calls in order)\n";
  for (std::size_t i = 0; i < a->steps.size(); ++i)
    std::cout << fmt::format("  {} -> {}  {}\n", i + 1, i + 2, calls(a->steps[i]));
  if (!a->params.empty()) {
    std::cout << "\nParameters\n";
    for (const auto& [key, value] : a->params) std::cout << fmt::format("  {} = {}\n", key, to_string(value));
  }
  std::cout << "\nPlanning operator (thesis 4.2)\n" << to_string(make_operator(*a));
  return 0;
}

int fsm(const std::string& name, bool dot, const std::vector<std::filesystem::path>& files,
        const CommonOptions& options) {
  auto lib = load_library(files, options);
  if (!lib) return 2;
  const ActionDef* a = find_action(lib->program.ontology, name);
  if (!a) return 2;
  const MooreMachine m = make_fsm(*a);
  std::cout << (dot ? to_dot(m) : to_text(m));
  return 0;
}

int plugins(const CommonOptions& options) {
  PluginRegistry registry;
  registry.load_from(PluginRegistry::search_path(options.plugin_path));
  std::cout << "Searched:\n";
  for (const auto& dir : registry.searched()) std::cout << "  " << dir.string() << "\n";
  if (registry.components().empty()) {
    std::cout << "No plugin components found. The seven standard primitives are built in.\n";
  } else {
    std::cout << "Components:\n";
    for (const FoundComponent& c : registry.components())
      std::cout << fmt::format("  {:<12} {:<24} {}\n", component_kind_name(c.kind), c.name, c.library.string());
  }
  if (!registry.refusals().empty()) {
    std::cout << "Refused:\n";
    for (const Refusal& r : registry.refusals()) std::cout << fmt::format("  {}: {}\n", r.library.string(), r.reason);
  }
  return 0;
}

}  // namespace lam::tools
