#pragma once
// The definition of one manipulation action (thesis 2.1.1): roles, SEC, primitives per
// transition, detection rules per row, planning extras and default parameters.

#include <map>
#include <optional>
#include <string>
#include <vector>

#include "lam/core/planning.hpp"
#include "lam/core/primitive.hpp"
#include "lam/core/role.hpp"
#include "lam/core/sec.hpp"
#include "lam/core/value.hpp"

namespace lam {

/// A declared role; `same_as` makes it the same object as another role
/// (`secondary_support = primary`).
struct RoleDecl {
  Role role = Role::main;
  std::optional<Role> same_as;
};

/// The relation-detection rules (thesis Table 2.3, numbers 1–9) used for one SEC row.
struct RowRules {
  RolePair pair;
  std::vector<int> rules;
};

struct ActionDef {
  std::string id;
  std::string title;
  std::vector<std::string> aliases;
  std::vector<std::string> category;  ///< path, e.g. {"without_main_support", "…"}
  std::vector<RoleDecl> roles;
  SecMatrix sec;
  /// steps[i] are the primitives of the transition from column i+1 to i+2 (0-based index i).
  std::vector<std::vector<PrimitiveCall>> steps;
  std::vector<RowRules> rules;
  std::vector<Literal> pre;     ///< preconditions beyond the SEC's first column
  std::vector<Literal> effect;  ///< effects beyond the SEC's last column
  std::map<std::string, Value> params;

  bool has_role(Role role) const;
  /// The role this one is declared the same object as, following chains; itself otherwise.
  Role canonical(Role role) const;
  /// A tool action binds a tool that the hand holds while the tool acts on the main object.
  bool uses_tool() const { return has_role(Role::tool); }
  /// The role the manipulator grasps or touches: the tool in a tool action, else main.
  Role handled() const { return uses_tool() ? Role::tool : Role::main; }
  const RowRules* rules_for(const RolePair& pair) const;
};

}  // namespace lam
