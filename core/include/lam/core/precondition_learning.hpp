#pragma once
// Preconditions learned from execution (thesis 4.2, Figure 4.6): an action failed in one state
// and later succeeded in another; what held in the first and not in the second, over the
// action's roles, becomes a precondition (the green apple cannot go on the box while the red
// apple lies there: "no other object on top of the secondary object").

#include <string>
#include <vector>

#include "lam/core/planner.hpp"

namespace lam {

/// One execution of a step, and the state it began in.
struct StepAttempt {
  RelationalState before;
  PlanStep step;
};

/// The preconditions to add to the action of `failed` and `succeeded` (the same action), over
/// its roles (`manipulator` for the hand, kOtherObject for a movable object the step does not
/// bind; pairs with an object neither bound nor movable, such as an unbound table, and pairs of
/// an `other` with a fixed object say nothing):
/// - a pair that touched where it failed and not where it succeeded must not touch;
/// - a pair of two roles that touched where it succeeded and not where it failed must touch
///   (one of an `other` would say "some object", which the operators cannot state).
/// Literals the action already has are left out.
std::vector<Literal> learned_preconditions(const PlanningProblem& problem, const PlannerAction& action,
                                           const StepAttempt& failed, const StepAttempt& succeeded);

}  // namespace lam
