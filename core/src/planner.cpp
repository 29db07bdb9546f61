#include "lam/core/planner.hpp"

#include <algorithm>
#include <map>

#include "lam/core/action.hpp"

namespace lam {

void RelationalState::set(const std::string& a, const std::string& b, bool touching) {
  const auto key = std::minmax(a, b);
  if (touching)
    pairs_.insert({key.first, key.second});
  else
    pairs_.erase({key.first, key.second});
}

bool RelationalState::touching(const std::string& a, const std::string& b) const {
  const auto key = std::minmax(a, b);
  return pairs_.count({key.first, key.second}) > 0;
}

bool moved_by_the_hand(const std::string& role) { return role == "main" || role == "tool" || role == "load"; }

bool PlanningProblem::movable(const std::string& object) const {
  return object != hand && !fixed.count(object);
}

PlannerAction planner_action(const ActionDef& action) {
  PlannerAction out;
  out.id = action.id;
  for (const RoleDecl& d : action.roles)
    if (d.role != Role::manipulator && !d.same_as) out.parameters.emplace_back(role_name(d.role));
  for (const RoleDecl& d : action.roles)
    if (const std::optional<Role> on = supported_by(d.role)) out.supported.emplace_back(role_name(action.canonical(*on)));
  // A role declared the same object as another is that one (put_on_top's secondary_support is
  // its primary), so two rows may give one literal.
  const auto canonical = [&](const std::string& name) {
    const std::optional<Role> role = role_from_name(name);
    return role ? std::string(role_name(action.canonical(*role))) : name;
  };
  const auto add = [&](std::vector<Literal>& to, const std::vector<Literal>& from) {
    for (const Literal& l : from) {
      const Literal c{l.touching, canonical(l.a), canonical(l.b)};
      if (std::find(to.begin(), to.end(), c) == to.end()) to.push_back(c);
    }
  };
  const PlanningOperator op = make_operator(action);
  add(out.preconditions, op.preconditions);
  add(out.effects, op.effects);
  return out;
}

std::string to_string(const PlanStep& step) {
  std::string out = step.action + "(";
  for (std::size_t i = 0; i < step.bindings.size(); ++i)
    out += (i ? ", " : "") + step.bindings[i].first + " = " + step.bindings[i].second;
  return out + ")";
}

namespace {

/// The literal with its roles replaced by the step's objects (the manipulator by the hand).
Literal ground(const Literal& l, const PlanStep& step, const std::string& hand) {
  const auto object = [&](const std::string& role) {
    if (role == "manipulator") return hand;
    for (const auto& [r, o] : step.bindings)
      if (r == role) return o;
    return role;  // a role the action does not bind: a name that no object has, never touching
  };
  return {l.touching, object(l.a), object(l.b)};
}

bool bound(const PlanStep& step, const std::string& object) {
  return std::any_of(step.bindings.begin(), step.bindings.end(), [&](const auto& b) { return b.second == object; });
}

/// Whether a precondition holds for the step. One over `other` holds for every movable object
/// the step does not bind, and says nothing of a fixed object: the table has room for more.
bool holds(const PlanningProblem& problem, const RelationalState& state, const Literal& l, const PlanStep& step) {
  const bool other_a = l.a == kOtherObject, other_b = l.b == kOtherObject;
  if (!other_a && !other_b) return state.holds(ground(l, step, problem.hand));
  const Literal g = ground(l, step, problem.hand);
  const std::string& of = other_a ? g.b : g.a;
  if (!problem.movable(of)) return true;
  return std::all_of(problem.objects.begin(), problem.objects.end(), [&](const std::string& o) {
    return !problem.movable(o) || bound(step, o) || o == of || state.touching(o, of) == l.touching;
  });
}

}  // namespace

std::vector<PlanStep> groundings(const PlanningProblem& problem, const PlannerAction& action) {
  std::vector<PlanStep> out;
  PlanStep step{action.id, {}};
  std::vector<bool> used(problem.objects.size(), false);
  const std::function<void(std::size_t)> bind = [&](std::size_t k) {
    if (k == action.parameters.size()) {
      out.push_back(step);
      return;
    }
    for (std::size_t i = 0; i < problem.objects.size(); ++i) {
      const std::string& o = problem.objects[i];
      const std::string& role = action.parameters[k];
      if (used[i] || o == problem.hand) continue;
      if (!problem.movable(o) &&
          (moved_by_the_hand(role) || std::count(action.supported.begin(), action.supported.end(), role)))
        continue;
      if (problem.may_bind && !problem.may_bind(action.id, role, o)) continue;
      used[i] = true;
      step.bindings.emplace_back(role, o);
      bind(k + 1);
      step.bindings.pop_back();
      used[i] = false;
    }
  };
  bind(0);
  return out;
}

std::optional<RelationalState> apply(const PlanningProblem& problem, const RelationalState& state, const PlannerAction& action,
                                     const PlanStep& step) {
  for (const Literal& l : action.preconditions)
    if (!holds(problem, state, l, step)) return std::nullopt;
  RelationalState next = state;
  for (const Literal& l : action.effects) {
    const Literal g = ground(l, step, problem.hand);
    next.set(g.a, g.b, g.touching);
  }
  return next;
}

bool has_literal(const std::vector<Literal>& literals, const Literal& l) {
  return std::any_of(literals.begin(), literals.end(), [&](const Literal& x) {
    return x.touching == l.touching && ((x.a == l.a && x.b == l.b) || (x.a == l.b && x.b == l.a));
  });
}

bool holds_all(const RelationalState& state, const std::vector<Literal>& literals) {
  return std::all_of(literals.begin(), literals.end(), [&](const Literal& l) { return state.holds(l); });
}

const PlannerAction* find_action(const PlanningProblem& problem, const std::string& id) {
  for (const PlannerAction& a : problem.actions)
    if (a.id == id) return &a;
  return nullptr;
}

std::vector<PlanStep> applicable_steps(const PlanningProblem& problem, const RelationalState& state) {
  std::vector<PlanStep> out;
  for (const PlannerAction& a : problem.actions)
    for (const PlanStep& step : groundings(problem, a))
      if (apply(problem, state, a, step)) out.push_back(step);
  return out;
}

std::vector<std::vector<PlanStep>> shortest_plans(const PlanningProblem& problem, int max_length, std::size_t most) {
  if (holds_all(problem.initial, problem.goal)) return {{}};
  std::vector<std::vector<PlanStep>> steps;  // every grounded step, per action
  for (const PlannerAction& a : problem.actions) steps.push_back(groundings(problem, a));
  // Breadth first, a level at a time: the first level that reaches the goal gives the shortest
  // plans. A state met at an earlier level is not expanded again; one met at this level keeps
  // every path to it (up to `most`), so that plans through the same state are all found (thesis
  // Figure 4.5: taking the red apple down and putting it on the table leave the same state).
  using Paths = std::vector<std::vector<PlanStep>>;
  std::set<RelationalState> seen{problem.initial};
  std::map<RelationalState, Paths> frontier{{problem.initial, {{}}}};
  Paths plans;
  for (int depth = 0; depth < max_length && !frontier.empty() && plans.empty(); ++depth) {
    std::map<RelationalState, Paths> next;
    for (const auto& [state, paths] : frontier) {
      for (std::size_t a = 0; a < problem.actions.size(); ++a) {
        for (const PlanStep& step : steps[a]) {
          std::optional<RelationalState> after = apply(problem, state, problem.actions[a], step);
          if (!after || (seen.count(*after) && !next.count(*after))) continue;
          if (!problem.failed.empty() && problem.failed.count({state, *after})) continue;
          const bool goal = holds_all(*after, problem.goal);
          Paths& to = goal ? plans : next[*after];
          for (const std::vector<PlanStep>& path : paths) {
            if (to.size() >= most) break;
            std::vector<PlanStep> longer = path;
            longer.push_back(step);
            to.push_back(std::move(longer));
          }
        }
      }
    }
    for (const auto& [state, paths] : next) seen.insert(state);
    frontier = std::move(next);
  }
  return plans;
}

}  // namespace lam
