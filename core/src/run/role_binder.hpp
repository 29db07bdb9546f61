#pragma once
// Which object plays each role of an invocation (thesis 2.1.1; docs/execution.md): the roles as
// bound, a role declared the same as another sharing its object, and a support role left out
// being what perception sees its object rest on.

#include <map>
#include <string>

#include "lam/core/action.hpp"
#include "lam/core/perception.hpp"
#include "lam/core/task.hpp"

namespace lam::run {

std::map<Role, std::string> bind_roles(const ActionDef& action, const Invocation& invocation, const Perception& perception);

}  // namespace lam::run
