#include "lam/core/plan_execution.hpp"

#include <fmt/format.h>

#include "lam/core/precondition_learning.hpp"

namespace lam {

namespace {

class Executor {
 public:
  Executor(PlanningProblem problem, const PlanExecutionHooks& hooks, const PlanExecutionSettings& settings)
      : problem_(std::move(problem)), hooks_(hooks), settings_(settings) {}

  PlanExecution run() {
    state_ = hooks_.perceive();
    for (;;) {
      if (holds_all(state_, problem_.goal)) {
        out_.reached = true;
        return std::move(out_);
      }
      if (hooks_.stopped && hooks_.stopped()) return give_up("interrupted");
      if (static_cast<int>(out_.steps.size()) >= settings_.max_steps)
        return give_up(fmt::format("{} steps executed and the goal does not hold", out_.steps.size()));
      problem_.initial = state_;
      const std::optional<std::vector<PlanStep>> plan = shortest_plan(problem_, settings_.max_length);
      if (!plan) {
        const std::string why = fmt::format("no plan of at most {} actions reaches the goal", settings_.max_length);
        if (!ask_teacher(why)) return give_up(why);
        if (too_many_failures()) return give_up(failures_reason());
        continue;
      }
      out_.plans.push_back(*plan);
      if (hooks_.on_plan) hooks_.on_plan(*plan);
      for (const PlanStep& step : *plan) {
        const PlannerAction* action = find_action(problem_, step.action);
        const std::optional<RelationalState> expected = action ? apply(problem_, state_, *action, step) : std::nullopt;
        if (!expected) break;  // the scene changed under the plan: plan again
        if (hooks_.stopped && hooks_.stopped()) return give_up("interrupted");
        const RelationalState before = state_;
        if (!execute(step, false)) {
          problem_.failed.insert({before, *expected});
          if (too_many_failures()) return give_up(failures_reason());
          ask_teacher(fmt::format("{} failed", to_string(step)));  // none given: plan again without it
          if (too_many_failures()) return give_up(failures_reason());
          break;
        }
        if (state_.pairs() != expected->pairs()) break;  // not what the operator said: plan again
      }
    }
  }

 private:
  /// Executes a step and perceives after it; learns from a success of an action that failed.
  bool execute(const PlanStep& step, bool teacher) {
    ExecutedStep done{step, teacher, false, {}, state_, {}};
    const StepOutcome outcome = hooks_.execute(step, teacher);
    state_ = hooks_.perceive();
    done.success = outcome.success;
    done.reason = outcome.reason;
    done.after = state_;
    out_.steps.push_back(done);
    if (hooks_.on_step) hooks_.on_step(done);
    if (!done.success) {
      ++failures_;
      failed_.push_back({done.before, step});
      return false;
    }
    learn_from({done.before, step});
    return true;
  }

  /// Compares the success with each earlier failure of the same action (thesis 4.2).
  void learn_from(const StepAttempt& success) {
    for (auto it = failed_.begin(); it != failed_.end();) {
      if (it->step.action != success.step.action) {
        ++it;
        continue;
      }
      for (PlannerAction& action : problem_.actions) {
        if (action.id != success.step.action) continue;
        for (const Literal& l : learned_preconditions(problem_, action, *it, success)) {
          action.preconditions.push_back(l);
          const LearnedPrecondition learned{action.id, l,
                                            fmt::format("{} failed, {} succeeded", to_string(it->step), to_string(success.step))};
          out_.learned.push_back(learned);
          if (hooks_.on_learned) hooks_.on_learned(learned);
        }
      }
      it = failed_.erase(it);
    }
  }

  /// The teacher's step, executed; false when there is no teacher or it gives none.
  bool ask_teacher(const std::string& why) {
    if (!hooks_.teacher) return false;
    const std::optional<PlanStep> step = hooks_.teacher(state_, applicable_steps(problem_, state_), why);
    if (!step) return false;
    execute(*step, true);
    return true;
  }

  bool too_many_failures() const { return failures_ >= settings_.max_failures; }
  std::string failures_reason() const { return fmt::format("{} steps failed (at most {})", failures_, settings_.max_failures); }

  PlanExecution give_up(const std::string& reason) {
    out_.reason = reason;
    return std::move(out_);
  }

  PlanningProblem problem_;
  const PlanExecutionHooks& hooks_;
  const PlanExecutionSettings& settings_;
  RelationalState state_;
  std::vector<StepAttempt> failed_;
  int failures_ = 0;
  PlanExecution out_;
};

}  // namespace

PlanExecution execute_plans(PlanningProblem problem, const PlanExecutionHooks& hooks, const PlanExecutionSettings& settings) {
  return Executor(std::move(problem), hooks, settings).run();
}

}  // namespace lam
