#pragma once
// A learned action written as `.act` (docs/learning.md): its category in the ontology (thesis
// Table 2.5, from which roles share an object), its roles, its SEC and its primitives per
// column, with a comment block of what each recording showed.

#include <string>
#include <vector>

#include "lam/learning/combination.hpp"

namespace lam::learning {

/// The category path of an action with these roles and SEC (thesis Table 2.5), e.g.
/// {"without_main_support", "primary_is_secondary_support"}.
std::vector<std::string> category_of(const RoleBinding& roles, const SecMatrix& sec);

/// The `.act` text of the action `id`, importing std.act.
std::string write_action(const std::string& id, const CombinedAction& action, const std::vector<Demonstration>& demos);

/// How the learned action is invoked with the roles found: `id(main = apple1, primary = table)`.
std::string invocation(const std::string& id, const RoleBinding& roles);

/// One recording's primitives per column, as Figure 3.17 lists them: "1: hand_preshape, arm_move(main) ×2".
std::vector<std::string> primitive_lines(const Demonstration& d);

}  // namespace lam::learning
