#include "lam/core/precondition_learning.hpp"

#include <algorithm>
#include <optional>
#include <set>

namespace lam {

namespace {

/// The role an object has in the step: its parameter, `manipulator` for the hand, `other` for a
/// movable object it does not bind; none for the rest.
std::optional<std::string> role_of(const PlanningProblem& problem, const PlanStep& step, const std::string& object) {
  if (object == problem.hand) return std::string("manipulator");
  for (const auto& [role, o] : step.bindings)
    if (o == object) return role;
  if (problem.movable(object)) return std::string(kOtherObject);
  return std::nullopt;
}

/// The touching pairs of a state as literals over the step's roles, each written in one order.
std::set<std::pair<std::string, std::string>> lifted(const PlanningProblem& problem, const StepAttempt& attempt) {
  std::set<std::pair<std::string, std::string>> out;
  for (const auto& [a, b] : attempt.before.pairs()) {
    const std::optional<std::string> ra = role_of(problem, attempt.step, a), rb = role_of(problem, attempt.step, b);
    if (!ra || !rb || (*ra == kOtherObject && *rb == kOtherObject)) continue;
    // What touches a fixed object (the table) says nothing of it: it has room for more.
    if ((*ra == kOtherObject && !problem.movable(b)) || (*rb == kOtherObject && !problem.movable(a))) continue;
    // `other` first (as docs/dsl.md writes it), else by name: one spelling per pair.
    if (*rb == kOtherObject || (*ra != kOtherObject && *rb < *ra))
      out.insert({*rb, *ra});
    else
      out.insert({*ra, *rb});
  }
  return out;
}

}  // namespace

std::vector<Literal> learned_preconditions(const PlanningProblem& problem, const PlannerAction& action,
                                           const StepAttempt& failed, const StepAttempt& succeeded) {
  const auto at_failure = lifted(problem, failed), at_success = lifted(problem, succeeded);
  std::vector<Literal> out;
  const auto add = [&](const Literal& l) {
    if (!has_literal(action.preconditions, l) && !has_literal(out, l)) out.push_back(l);
  };
  for (const auto& [a, b] : at_failure)
    if (!at_success.count({a, b})) add({false, a, b});
  for (const auto& [a, b] : at_success)
    if (!at_failure.count({a, b}) && a != kOtherObject) add({true, a, b});
  return out;
}

}  // namespace lam
