#pragma once
// Planning operators from actions (thesis 4.2): the SEC's first column gives the preconditions,
// its last column the effects, the roles the parameters.

#include <string>
#include <vector>

namespace lam {

struct ActionDef;

/// touching(a, b) or !touching(a, b). In operators a and b are role names; in goals, objects.
struct Literal {
  bool touching = true;
  std::string a;
  std::string b;

  bool operator==(const Literal&) const = default;
};

/// "touching(main, primary)" or "!touching(manipulator, main)".
std::string to_string(const Literal& literal);

struct PlanningOperator {
  std::string name;                     ///< operatorPutOnTop
  std::vector<std::string> parameters;  ///< role names, the manipulator excluded
  std::vector<Literal> preconditions;
  std::vector<Literal> effects;
};

/// The operator of one action: a literal for every row that is T or N in the first (last)
/// column, then the action's own `pre` (`effect`) literals. Don't-care and absent cells give none.
PlanningOperator make_operator(const ActionDef& action);

/// The general operator of thesis 4.2 that holds for every action:
/// operatorAction(main, primary, secondary).
PlanningOperator general_operator();

/// "operator" followed by the id in upper camel case: put_on_top → operatorPutOnTop.
std::string operator_name(std::string_view action_id);

/// The operator as the thesis prints it: name(params) :, Precondition:, Effect: lines.
std::string to_string(const PlanningOperator& op);

}  // namespace lam
