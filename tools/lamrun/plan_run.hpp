#pragma once
// lamrun plan --run (docs/planning.md): the plan executed in the simulation a step at a time,
// the relations perceived after each, a failed step's object put back and the goal planned for
// again from what is seen, a teacher asked where one is given, and what is learned written out.

#include <filesystem>
#include <string>

#include "commands.hpp"
#include "run_outputs.hpp"
#include "lam/core/perception.hpp"
#include "lam/core/planner.hpp"
#include "lam/dsl/program.hpp"

namespace lam::tools {

/// What lamrun plan has set up before it plans: the program, the goal in its scene, the robot
/// where the scene puts it, the world loaded, and the problem with the perceived initial state.
struct PlanContext {
  std::filesystem::path file;
  const dsl::Program* program = nullptr;
  const Goal* goal = nullptr;
  const Scene* scene = nullptr;
  std::string robot_name;
  RobotDecl placed;
  unsigned seed = 1;
  RunWorld world;
  PlanningProblem problem;
};

/// The touching pairs as perception sees them now: vision's rule (thesis Table 2.3, rule 8) with
/// the robot's d81 between every two objects; the hand touches what it holds (`held`, if any).
RelationalState perceived_relations(Perception& perception, const std::vector<std::string>& objects, double d81,
                                    const std::string& hand, const std::string& held);

/// Executes the plans; 0 the goal reached, 1 it was not, 2 bad input (a teacher file).
int run_plan(PlanContext& context, const PluginRegistry& registry, const PlanOptions& options, const CommonOptions& common,
             const RunOptions& run_options);

}  // namespace lam::tools
