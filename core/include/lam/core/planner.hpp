#pragma once
// A planner over touching relations (thesis 4.2): states are the pairs of objects that touch,
// operators the actions' first and last SEC columns (planning.hpp), and a breadth-first search
// with duplicate detection finds the shortest plans from a state to a goal.

#include <functional>
#include <optional>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "lam/core/planning.hpp"

namespace lam {

struct ActionDef;

/// The objects that touch, as unordered pairs; every other pair does not touch.
class RelationalState {
 public:
  void set(const std::string& a, const std::string& b, bool touching);
  bool touching(const std::string& a, const std::string& b) const;
  bool holds(const Literal& literal) const { return touching(literal.a, literal.b) == literal.touching; }
  const std::set<std::pair<std::string, std::string>>& pairs() const { return pairs_; }
  bool operator<(const RelationalState& other) const { return pairs_ < other.pairs_; }

 private:
  std::set<std::pair<std::string, std::string>> pairs_;
};

/// An action as the planner uses it: its parameters are the roles bound to objects of their
/// own (the manipulator is the hand, a role declared the same as another is that one), its
/// literals are over those roles and `manipulator`.
struct PlannerAction {
  std::string id;
  std::vector<std::string> parameters;
  std::vector<Literal> preconditions;
  std::vector<Literal> effects;
  /// The parameters whose support the action names (take down's primary, whose primary_support
  /// is the secondary): objects that rest on something, which a fixed object such as the table
  /// never is.
  std::vector<std::string> supported;
};

/// Whether a role's object is one the hand moves (main, tool, load): what typing keeps the table
/// out of, and what PDDL types `movable`.
bool moved_by_the_hand(const std::string& role);

/// In a precondition, `!touching(other, secondary)`: no object that the step does not bind, and
/// that the hand could move, touches the secondary (thesis 4.2's learned "no other object on top
/// of the secondary object"; docs/planning.md). It says nothing where the secondary is fixed:
/// the table has room for more than one thing.
inline constexpr const char* kOtherObject = "other";

/// The action's operator (make_operator) with its roles made the planner's parameters.
PlannerAction planner_action(const ActionDef& action);

/// One step of a plan: the action and the object bound to each of its parameters.
struct PlanStep {
  std::string action;
  std::vector<std::pair<std::string, std::string>> bindings;  ///< parameter role, object
};

/// "take_down(main = apple_red, primary = box, secondary = table)".
std::string to_string(const PlanStep& step);

struct PlanningProblem {
  std::vector<PlannerAction> actions;
  std::vector<std::string> objects;  ///< what parameters may be bound to (the table included)
  std::string hand = "hand";         ///< the object the manipulator role stands for
  RelationalState initial;
  std::vector<Literal> goal;  ///< over objects (and the hand)
  /// Objects the hand never moves (the table): never bound to main, tool or load, nor to a role
  /// whose support the action names (PlannerAction::supported).
  std::set<std::string> fixed;
  /// Typing beyond that: whether an object may take a role of an action (lamrun plan asks the
  /// classes and the campaigns). All may when unset.
  std::function<bool(const std::string& action, const std::string& role, const std::string& object)> may_bind;
  /// Transitions that failed when they were executed: the state a step was tried in and the one
  /// it was to lead to. The search plans no step, of any action, from the one to the other again
  /// (plan_execution.hpp): what failed is getting there, and another action binding the same
  /// objects to the same end meets the same obstacle.
  std::set<std::pair<RelationalState, RelationalState>> failed;

  /// Whether the hand could move the object (it is not fixed): what `other` ranges over.
  bool movable(const std::string& object) const;
};

/// Every plan of the shortest length that reaches the goal, in the order the search meets them
/// (actions in the problem's order, objects in its order), up to `most`; empty when no plan of
/// at most `max_length` steps reaches it. A goal that holds already has the one empty plan.
std::vector<std::vector<PlanStep>> shortest_plans(const PlanningProblem& problem, int max_length, std::size_t most = 1);

/// Every binding of the action's parameters to distinct objects that the problem's typing allows.
std::vector<PlanStep> groundings(const PlanningProblem& problem, const PlannerAction& action);

/// What a search did, for benchmarks and the docs.
struct SearchStats {
  std::size_t steps = 0;     ///< grounded steps compiled
  std::size_t expanded = 0;  ///< states expanded
  std::size_t generated = 0; ///< successors generated
};

/// One shortest plan, fast (plan_search.cpp): A* over the states as bit sets, each grounded step
/// compiled to the pairs it needs and sets, with an admissible heuristic (the goal pairs still
/// wrong need at least as many steps as a vertex cover of them takes, over the most one step can
/// cover) and duplicate detection. Ties go to the deeper state, then to the problem's order of
/// actions and objects. None when no plan of at most `max_length` steps reaches the goal.
std::optional<std::vector<PlanStep>> shortest_plan(const PlanningProblem& problem, int max_length,
                                                   SearchStats* stats = nullptr);

/// The steps whose preconditions hold in the state, in the problem's order of actions and objects.
std::vector<PlanStep> applicable_steps(const PlanningProblem& problem, const RelationalState& state);

/// The problem's action of that id, or null.
const PlannerAction* find_action(const PlanningProblem& problem, const std::string& id);

/// Whether the list has the literal, its two sides either way round (touching is symmetric).
bool has_literal(const std::vector<Literal>& literals, const Literal& literal);

/// Whether every literal holds in the state.
bool holds_all(const RelationalState& state, const std::vector<Literal>& literals);

/// The state after a step, or none when its preconditions do not hold there.
std::optional<RelationalState> apply(const PlanningProblem& problem, const RelationalState& state, const PlannerAction& action,
                                     const PlanStep& step);

}  // namespace lam
