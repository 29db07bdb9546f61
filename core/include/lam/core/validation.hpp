#pragma once
// Checking an action against the ontology's constraints (thesis 2.1.1, constraints 1–4, the
// role constraints of Table 2.1, the categories of Table 2.5) and against primitive signatures.

#include <string>
#include <vector>

#include "lam/core/action.hpp"

namespace lam {

class PrimitiveCatalog;

/// One broken constraint. `where` and the indices say which element of the definition it is
/// about, so a front end can point at it; `message` is a whole sentence naming the action, the
/// row and the column.
struct Violation {
  enum class Where { action, category, role, row, cell, column, step, rule };
  Where where = Where::action;
  int index = -1;   ///< role declaration, SEC row, step or rules row (0-based)
  int column = -1;  ///< SEC column (0-based) for cells
  std::string message;
  bool warning = false;  ///< worth saying, but the action is still valid
};

/// Every violation of the ontology's constraints in `action`; empty when it is valid.
/// Primitive calls are assumed already bound (see bind_call); this checks that every
/// transition has one and that role targets name declared roles.
std::vector<Violation> validate_action(const ActionDef& action);

}  // namespace lam
