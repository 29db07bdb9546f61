// lamrun plan: the shortest plan from a goal's scene, as perception sees it, to the goal
// (thesis 4.2; docs/planning.md).

#include <fstream>
#include <iostream>
#include <set>

#include <fmt/format.h>
#include <fmt/ranges.h>

#include "affordances.hpp"
#include "commands.hpp"
#include "plan_run.hpp"
#include "lam/core/backend.hpp"
#include "lam/core/did_you_mean.hpp"
#include "lam/core/pddl.hpp"
#include "lam/core/planner.hpp"
#include "lam/core/rules.hpp"

namespace lam::tools {

namespace {
/// Campaign trials that must all have failed before a class is kept out of a role.
constexpr int kTypingTrials = 3;
}  // namespace

RelationalState perceived_relations(Perception& perception, const std::vector<std::string>& objects, double d81,
                                    const std::string& hand, const std::string& held) {
  RelationalState state;
  for (std::size_t i = 0; i < objects.size(); ++i)
    for (std::size_t j = i + 1; j < objects.size(); ++j)
      if (vision_relation(perception.surface_distance(objects[i], objects[j]), d81) == Rel::T)
        state.set(objects[i], objects[j], true);
  if (!held.empty()) state.set(hand, held, true);
  return state;
}

int plan(const std::filesystem::path& file, const std::string& goal_name, const PlanOptions& options,
         const CommonOptions& common, const RunOptions& run_options) {
  PluginRegistry registry;
  registry.load_from(PluginRegistry::search_path(common.plugin_path));
  const std::optional<dsl::LoadResult> loaded = load_to_run(file, common, registry);
  if (!loaded) return 2;
  const dsl::Program& program = loaded->program;

  const Goal* goal = nullptr;
  std::vector<std::string> goal_names;
  for (const Goal& g : program.goals) {
    goal_names.push_back(g.name);
    if (g.name == goal_name) goal = &g;
  }
  if (!goal) {
    std::cerr << fmt::format("lamrun plan: {} has no goal '{}'{}\n", file.string(), goal_name,
                             goal_names.empty() ? std::string("; it has no goal block") : did_you_mean(goal_name, goal_names));
    return 2;
  }
  const auto scene_it = program.scenes.find(goal->scene);
  if (scene_it == program.scenes.end()) {
    std::cerr << fmt::format("lamrun plan: goal {} is in scene '{}', which {} does not declare\n", goal->name, goal->scene,
                             file.string());
    return 2;
  }
  const Scene& scene = scene_it->second;
  const std::string robot_name = !common.robot.empty() ? common.robot : scene.robot.value_or("");
  const auto robot = program.robots.find(robot_name);
  if (robot == program.robots.end()) {
    std::cerr << fmt::format("lamrun plan: {}\n", robot_name.empty() ? fmt::format("scene {} has no robot; add `robot NAME` to it or pass --robot NAME", scene.name)
                                                                      : fmt::format("no robot '{}' is declared", robot_name));
    return 2;
  }

  // The operators: every action of the ontology, or those --actions names.
  PlanningProblem problem;
  std::vector<std::string> ids;
  for (const ActionDef& a : program.ontology.actions()) ids.push_back(a.id);
  for (const std::string& id : options.actions.empty() ? ids : options.actions) {
    const ActionDef* a = program.ontology.find(id);
    if (!a) {
      std::cerr << fmt::format("lamrun plan: --actions: no action '{}'{}\n", id, did_you_mean(id, ids));
      return 2;
    }
    problem.actions.push_back(planner_action(*a));
  }

  // The initial state: the scene as perception sees it when nothing has moved, touching by the
  // vision rule (thesis Table 2.3, rule 8, the robot's d81) and the hand touching nothing.
  PlanContext context{file, &program, goal, &scene, robot_name, robot->second.placed_at(scene.robot_at),
                      run_seed(scene, run_options), {}, {}};
  try {
    context.world = open_world(registry, run_options.backend, scene, program.classes, context.placed, context.seed);
    Perception& perception = context.world.backend->perception();
    for (const PerceivedObject& o : perception.perceive()) problem.objects.push_back(o.name);
    problem.initial = perceived_relations(perception, problem.objects, context.placed.thresholds().d81, problem.hand, {});
  } catch (const std::exception& e) {
    std::cerr << "lamrun plan: " << e.what() << "\n";
    return 2;
  }
  const std::set<std::string> known(problem.objects.begin(), problem.objects.end());
  for (const Literal& l : goal->literals)
    for (const std::string& o : {l.a, l.b})
      if (!known.count(o) && o != problem.hand) {
        std::cerr << fmt::format("lamrun plan: goal {} names {}, which scene {} does not have{}\n", goal->name, o, scene.name,
                                 did_you_mean(o, problem.objects));
        return 2;
      }
  for (std::size_t i = 0; i < goal->literals.size(); ++i)
    for (std::size_t j = i + 1; j < goal->literals.size(); ++j) {
      const Literal& a = goal->literals[i];
      const Literal& b = goal->literals[j];
      if (std::minmax(a.a, a.b) == std::minmax(b.a, b.b) && a.touching != b.touching) {
        std::cerr << fmt::format("lamrun plan: goal {} asks for {} and {}: no state has both\n", goal->name, to_string(a),
                                 to_string(b));
        return 2;
      }
    }
  problem.goal = goal->literals;
  // Typing (docs/planning.md): the table is fixed; a tool is a long object (a knife, a spoon);
  // a class the campaigns tried in a role of an action and never saw succeed is not bound to it.
  const auto class_of = [&](const std::string& object) {
    const SceneObject* so = scene.find(object.substr(0, object.find('.')));  // a cut piece is of its object's class
    return so ? so->cls : object;
  };
  for (const std::string& o : problem.objects)
    if (o == "table" || program.classes.is_a(class_of(o), "table")) problem.fixed.insert(o);
  const std::optional<std::vector<AffordanceEvidence>> evidence = campaign_evidence(options.affordances, common, robot_name);
  if (!evidence) return 2;
  const ObjectRepository repository(program.classes, *evidence);
  problem.may_bind = [&](const std::string& action, const std::string& role, const std::string& object) {
    const std::string cls = class_of(object);
    if (role == "tool" && !repository.facts(cls).elongated()) return false;
    const AffordanceEvidence* e = repository.evidence(cls, {action, role});
    return !(e && e->trials >= kTypingTrials && e->successes == 0);
  };

  if (!options.pddl.empty()) {
    // The same domain and problem for an external planner, written before this one searches.
    std::error_code ec;
    std::filesystem::create_directories(options.pddl, ec);
    std::ofstream domain(options.pddl / "domain.pddl"), task(options.pddl / "problem.pddl");
    domain << pddl_domain(problem, "lam");
    task << pddl_problem(problem, goal->name, "lam");
    if (ec || !domain || !task) {
      std::cerr << fmt::format("lamrun plan: --pddl: cannot write {}/domain.pddl and problem.pddl\n", options.pddl.string());
      return 2;
    }
    if (!common.quiet) std::cerr << fmt::format("wrote {} and {}\n", (options.pddl / "domain.pddl").string(), (options.pddl / "problem.pddl").string());
  }
  if (options.run) {
    context.problem = std::move(problem);
    return run_plan(context, registry, options, common, run_options);
  }
  const std::optional<std::vector<PlanStep>> plan = shortest_plan(problem, options.max_length);
  if (!plan) {
    std::cerr << fmt::format("lamrun plan: no plan of at most {} actions reaches goal {} from scene {} (with {})\n",
                             options.max_length, goal->name, scene.name,
                             options.actions.empty() ? std::string("every action of the ontology") : fmt::format("{}", fmt::join(options.actions, ",")));
    return 2;
  }
  if (plan->empty() && !common.quiet) std::cerr << fmt::format("goal {} holds already\n", goal->name);
  int n = 0;
  for (const PlanStep& step : *plan) std::cout << ++n << " " << to_string(step) << "\n";
  return 0;
}

}  // namespace lam::tools
