#pragma once
// The roles an invocation or an instruction leaves out, completed from those it names (thesis
// 2.1.1; docs/execution.md): a role declared the same as another shares its object, either way
// round, and a support role is what its object rests on. The run binds an invocation's roles with
// what perception sees (run/task_runner), the compiler an instruction's with the scene's facts
// (compile/scene_analysis): one rule for both.

#include <functional>
#include <map>
#include <optional>
#include <string>

#include "lam/core/action.hpp"

namespace lam {

/// What an object rests on, if anything is seen under it.
using RestsOn = std::function<std::optional<std::string>(const std::string& object)>;

/// `roles` with the same-as and support roles of `action` it lacks filled in where they can be.
std::map<Role, std::string> complete_roles(const ActionDef& action, std::map<Role, std::string> roles,
                                           const RestsOn& rests_on);

}  // namespace lam
