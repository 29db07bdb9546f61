#pragma once
// A planning problem written as PDDL (STRIPS with typing, equality and negative preconditions),
// for an external planner (docs/planning.md): the same operators and state lamrun plan uses.

#include <string>

#include "lam/core/planner.hpp"

namespace lam {

/// The domain: a type `movable` for what the hand may move (main, tool, load) and for the
/// parameters whose support the action names, `fixed` for the rest, the constant `hand`, the predicate `touching`, and one action per operator. Touching is
/// symmetric, so every effect is written both ways round; the parameters are distinct. A
/// precondition over `other` (planner.hpp) becomes `(or (has-room ?r) (forall (?o - movable)
/// (or (= ?o ?p)… (not (touching ?o ?r)))))`, with the requirements that needs. Where typing
/// (`may_bind`) keeps an object out of a role of an action, a static predicate
/// `allowed-ACTION-ROLE` in the action's precondition says which may take it.
std::string pddl_domain(const PlanningProblem& problem, const std::string& name);

/// The problem: the objects with their types, the touching pairs of the initial state (both
/// ways round), `has-room` for the fixed objects where the domain uses it, and the goal.
std::string pddl_problem(const PlanningProblem& problem, const std::string& name, const std::string& domain);

}  // namespace lam
