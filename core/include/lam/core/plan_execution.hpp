#pragma once
// Planning and acting (thesis 4.2, Figure 4.6): plan from the perceived relations, execute the
// plan a step at a time, perceive after each, and plan again when a step fails or the scene is
// not what the plan expected. A teacher may give the next step where a step failed or no plan
// exists; an action that failed and later succeeds teaches a precondition
// (precondition_learning.hpp). The world is the caller's: it executes steps and perceives.

#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "lam/core/planner.hpp"

namespace lam {

/// A step as it was executed: who chose it, the state before and after, and how it went.
struct ExecutedStep {
  PlanStep step;
  bool teacher = false;  ///< the teacher's step, not the plan's
  bool success = false;
  std::string reason;  ///< why it failed
  RelationalState before, after;
};

struct LearnedPrecondition {
  std::string action;
  Literal literal;  ///< over the action's roles, `other` for an object it does not bind
  std::string from;  ///< "failed in …, succeeded in …": the two steps compared
};

struct StepOutcome {
  bool success = false;
  std::string reason;
};

struct PlanExecutionHooks {
  /// Executes a step in the world (leaving the hand empty, whatever happened).
  std::function<StepOutcome(const PlanStep&, bool teacher)> execute;
  /// The relations as perceived now.
  std::function<RelationalState()> perceive;
  /// Asked where a step failed or no plan exists (`why`), with the state and the steps whose
  /// preconditions hold in it: the step to execute, or none to give up. Unset: no teacher.
  std::function<std::optional<PlanStep>(const RelationalState&, const std::vector<PlanStep>& applicable, const std::string& why)>
      teacher;
  /// Whether to stop now (Ctrl-C): checked before each plan and each step.
  std::function<bool()> stopped;
  /// Told each plan made, each step as it ends, each precondition learned.
  std::function<void(const std::vector<PlanStep>& plan)> on_plan;
  std::function<void(const ExecutedStep&)> on_step;
  std::function<void(const LearnedPrecondition&)> on_learned;
};

struct PlanExecutionSettings {
  int max_length = 6;    ///< the longest plan searched for
  int max_failures = 3;  ///< failed steps before it gives up
  int max_steps = 20;    ///< steps executed in all before it gives up (a world that never settles)
};

struct PlanExecution {
  bool reached = false;
  std::string reason;  ///< why the goal was not reached
  std::vector<std::vector<PlanStep>> plans;  ///< each plan made, in order
  std::vector<ExecutedStep> steps;
  std::vector<LearnedPrecondition> learned;
};

/// Plans from what `perceive` gives to the problem's goal and executes the plans until the goal
/// is perceived to hold, no plan exists (and no teacher helps), `max_failures` steps failed or
/// `max_steps` were executed. A teacher that gives no step where one failed leaves it to the
/// planner.
/// What a failed step was to do (from the state it was tried in, to the one its operator gives)
/// is not planned again; what is learned joins the operators at once.
PlanExecution execute_plans(PlanningProblem problem, const PlanExecutionHooks& hooks, const PlanExecutionSettings& settings);

}  // namespace lam
