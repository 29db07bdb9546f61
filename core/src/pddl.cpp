#include "lam/core/pddl.hpp"

#include <algorithm>

#include <fmt/format.h>

namespace lam {

namespace {

std::string term(const std::string& role) { return role == "manipulator" ? std::string("hand") : "?" + role; }

std::string atom(const std::string& a, const std::string& b, bool touching) {
  return touching ? fmt::format("(touching {} {})", a, b) : fmt::format("(not (touching {} {}))", a, b);
}

/// An operator's literal over its parameters; an effect both ways round, so that the state stays
/// symmetric and a precondition may ask either way.
std::string literal(const Literal& l, bool both_ways) {
  const std::string a = term(l.a), b = term(l.b);
  return both_ways ? atom(a, b, l.touching) + " " + atom(b, a, l.touching) : atom(a, b, l.touching);
}

/// What the hand moves, and what the action names the support of, is never fixed.
bool movable_parameter(const PlannerAction& action, const std::string& parameter) {
  return moved_by_the_hand(parameter) ||
         std::find(action.supported.begin(), action.supported.end(), parameter) != action.supported.end();
}

bool uses_other(const PlanningProblem& problem) {
  return std::any_of(problem.actions.begin(), problem.actions.end(), [](const PlannerAction& a) {
    return std::any_of(a.preconditions.begin(), a.preconditions.end(),
                       [](const Literal& l) { return l.a == kOtherObject || l.b == kOtherObject; });
  });
}

/// `!touching(other, R)`: R has room (a fixed object), or every movable object is a parameter or
/// does not touch it.
std::string no_other(const PlannerAction& action, const Literal& l) {
  const std::string of = term(l.a == kOtherObject ? l.b : l.a);
  std::string out = fmt::format("(or (has-room {}) (forall (?o - movable) (or", of);
  for (const std::string& p : action.parameters) out += fmt::format(" (= ?o ?{})", p);
  return out + fmt::format(" {})))", atom("?o", of, false));
}

/// The (action, role) pairs that typing keeps some movable object out of: each gets a static
/// predicate `allowed-ACTION-ROLE`, true in the problem for the objects that may take it.
std::vector<std::pair<const PlannerAction*, std::string>> restricted(const PlanningProblem& problem) {
  std::vector<std::pair<const PlannerAction*, std::string>> out;
  if (!problem.may_bind) return out;
  for (const PlannerAction& a : problem.actions)
    for (const std::string& role : a.parameters)
      if (std::any_of(problem.objects.begin(), problem.objects.end(), [&](const std::string& o) {
            return o != problem.hand && !problem.may_bind(a.id, role, o);
          }))
        out.emplace_back(&a, role);
  return out;
}

std::string allowed(const PlannerAction& a, const std::string& role) { return fmt::format("allowed-{}-{}", a.id, role); }

}  // namespace

std::string pddl_domain(const PlanningProblem& problem, const std::string& name) {
  // Preconditions over `other` need quantifiers and disjunction, and a predicate for the
  // objects with room for more (the fixed ones); without them the domain stays STRIPS.
  const bool other = uses_other(problem);
  std::string out = fmt::format(
      "(define (domain {})\n"
      "  (:requirements :strips :typing :equality :negative-preconditions{})\n"
      "  (:types movable fixed - thing thing hand - object)\n"
      "  (:constants hand - hand)\n"
      "  (:predicates (touching ?a - object ?b - object){}",
      name, other ? " :disjunctive-preconditions :universal-preconditions" : "", other ? " (has-room ?x - object)" : "");
  const auto typed = restricted(problem);
  for (const auto& [a, role] : typed) out += fmt::format(" ({} ?x - object)", allowed(*a, role));
  out += ")\n";
  for (const PlannerAction& a : problem.actions) {
    out += fmt::format("  (:action {}\n    :parameters (", a.id);
    for (std::size_t i = 0; i < a.parameters.size(); ++i)
      out += fmt::format("{}?{} - {}", i ? " " : "", a.parameters[i], movable_parameter(a, a.parameters[i]) ? "movable" : "thing");
    out += ")\n    :precondition (and";
    for (std::size_t i = 0; i < a.parameters.size(); ++i)
      for (std::size_t j = i + 1; j < a.parameters.size(); ++j)
        out += fmt::format(" (not (= ?{} ?{}))", a.parameters[i], a.parameters[j]);
    for (const auto& [t, role] : typed)
      if (t == &a) out += fmt::format(" ({} ?{})", allowed(a, role), role);
    for (const Literal& l : a.preconditions)
      out += " " + (l.a == kOtherObject || l.b == kOtherObject ? no_other(a, l) : literal(l, false));
    out += ")\n    :effect (and";
    for (const Literal& l : a.effects) out += " " + literal(l, true);
    out += "))\n";
  }
  return out + ")\n";
}

std::string pddl_problem(const PlanningProblem& problem, const std::string& name, const std::string& domain) {
  std::string out = fmt::format("(define (problem {})\n  (:domain {})\n  (:objects", name, domain);
  for (const std::string& o : problem.objects)
    if (o != problem.hand) out += fmt::format(" {} - {}", o, problem.movable(o) ? "movable" : "fixed");
  out += ")\n  (:init";
  if (uses_other(problem))
    for (const std::string& o : problem.objects)
      if (o != problem.hand && !problem.movable(o)) out += fmt::format(" (has-room {})", o);
  for (const auto& [a, role] : restricted(problem))
    for (const std::string& o : problem.objects)
      if (o != problem.hand && problem.may_bind(a->id, role, o)) out += fmt::format(" ({} {})", allowed(*a, role), o);
  const auto pddl_name = [&](const std::string& o) { return o == problem.hand ? std::string("hand") : o; };
  for (const auto& [a, b] : problem.initial.pairs()) out += " " + atom(pddl_name(a), pddl_name(b), true) + " " + atom(pddl_name(b), pddl_name(a), true);
  out += ")\n  (:goal (and";
  for (const Literal& l : problem.goal) out += " " + atom(pddl_name(l.a), pddl_name(l.b), l.touching);
  return out + "))\n)\n";
}

}  // namespace lam
