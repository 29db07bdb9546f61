#include "lam/core/planning.hpp"

#include <cctype>

#include "lam/core/action.hpp"

namespace lam {

std::string to_string(const Literal& literal) {
  return std::string(literal.touching ? "" : "!") + "touching(" + literal.a + ", " + literal.b + ")";
}

std::string operator_name(std::string_view action_id) {
  std::string out = "operator";
  bool upper = true;
  for (char c : action_id) {
    if (c == '_') {
      upper = true;
      continue;
    }
    out += upper ? static_cast<char>(std::toupper(static_cast<unsigned char>(c))) : c;
    upper = false;
  }
  return out;
}

namespace {
std::vector<Literal> literals_of_column(const ActionDef& action, std::size_t column) {
  std::vector<Literal> out;
  for (const SecRow& row : action.sec.rows()) {
    if (column >= row.values.size()) continue;
    const Rel v = row.values[column];
    if (v != Rel::T && v != Rel::N) continue;
    out.push_back({v == Rel::T, std::string(role_name(row.pair.a)), std::string(role_name(row.pair.b))});
  }
  return out;
}
}  // namespace

PlanningOperator make_operator(const ActionDef& action) {
  PlanningOperator op;
  op.name = operator_name(action.id);
  for (const RoleDecl& d : action.roles) {
    if (d.role != Role::manipulator) op.parameters.emplace_back(role_name(d.role));
  }
  if (action.sec.columns() > 0) {
    op.preconditions = literals_of_column(action, 0);
    op.effects = literals_of_column(action, action.sec.columns() - 1);
  }
  op.preconditions.insert(op.preconditions.end(), action.pre.begin(), action.pre.end());
  op.effects.insert(op.effects.end(), action.effect.begin(), action.effect.end());
  return op;
}

PlanningOperator general_operator() {
  return {"operatorAction",
          {"main", "primary", "secondary"},
          {{false, "manipulator", "main"}, {true, "main", "primary"}, {false, "main", "secondary"}},
          {{false, "manipulator", "main"}, {false, "main", "primary"}, {true, "main", "secondary"}}};
}

std::string to_string(const PlanningOperator& op) {
  std::string out = op.name + "(";
  for (std::size_t i = 0; i < op.parameters.size(); ++i) out += (i ? ", " : "") + op.parameters[i];
  out += ") :\n  Precondition:\n";
  for (const Literal& l : op.preconditions) out += "    " + to_string(l) + "\n";
  out += "  Effect:\n";
  for (const Literal& l : op.effects) out += "    " + to_string(l) + "\n";
  return out;
}

}  // namespace lam
