#include "lam/compile/scene_analysis.hpp"

#include <fmt/format.h>

#include "lam/core/role_binding.hpp"

namespace lam::compile {
namespace {

/// How the instruction names a role, for the message when it is missing.
std::string how_to_name(Role role) {
  switch (role) {
    case Role::primary: return "'from the …' (or 'away from the …')";
    case Role::secondary: return "'onto the …' or 'into the …'";
    case Role::tool: return "'with the …'";
    default: return "it";
  }
}

}  // namespace

std::vector<std::map<Role, std::string>> bind_instruction(const Instruction& instruction, const Ontology& ontology,
                                                          SceneFacts facts) {
  std::vector<std::map<Role, std::string>> out;
  for (const ParsedAction& parsed : instruction.actions) {
    const ActionDef& a = *ontology.find(parsed.action);
    std::map<Role, std::string> roles = parsed.roles;
    const RestsOn rests_on = [&](const std::string& object) -> std::optional<std::string> {
      const auto it = facts.rests_on.find(object);
      return it == facts.rests_on.end() ? std::nullopt : std::optional<std::string>(it->second);
    };
    const bool lifts_main = a.category.empty() || a.category.front() != "with_main_support";
    if (a.has_role(Role::primary) && !roles.count(Role::primary) && lifts_main && roles.count(Role::main)) {
      if (std::optional<std::string> under = rests_on(roles.at(Role::main))) roles[Role::primary] = *under;
    }
    roles = complete_roles(a, std::move(roles), rests_on);
    for (const RoleDecl& d : a.roles) {
      if (d.role == Role::manipulator || is_support(d.role) || roles.count(d.role)) continue;
      throw BindingError(fmt::format("{} ({}) needs a {}: name it with {}{}", a.id, parsed.verb, role_name(d.role),
                                     how_to_name(d.role),
                                     d.role == Role::primary && !lifts_main
                                         ? ""
                                         : fmt::format(" (nothing was seen under {})",
                                                       roles.count(Role::main) ? roles.at(Role::main) : "main")));
    }
    // Where main is afterwards: on the secondary, for an action that sets it down there.
    if (lifts_main && roles.count(Role::secondary) && roles.count(Role::main))
      facts.rests_on[roles.at(Role::main)] = roles.at(Role::secondary);
    out.push_back(std::move(roles));
  }
  return out;
}

std::map<Role, std::string> invoked_roles(const ActionDef& action, const std::map<Role, std::string>& bound) {
  std::map<Role, std::string> out;
  for (const RoleDecl& d : action.roles) {
    if (d.role == Role::manipulator || is_support(d.role) || d.same_as) continue;
    if (const auto it = bound.find(d.role); it != bound.end()) out[d.role] = it->second;
  }
  return out;
}

}  // namespace lam::compile
