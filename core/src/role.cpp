#include "lam/core/role.hpp"

namespace lam {

std::string_view role_name(Role role) {
  switch (role) {
    case Role::manipulator: return "manipulator";
    case Role::tool: return "tool";
    case Role::main: return "main";
    case Role::primary: return "primary";
    case Role::secondary: return "secondary";
    case Role::main_support: return "main_support";
    case Role::primary_support: return "primary_support";
    case Role::secondary_support: return "secondary_support";
    case Role::load: return "load";
  }
  return "?";
}

std::optional<Role> role_from_name(std::string_view name) {
  for (Role role : kAllRoles) {
    if (role_name(role) == name) return role;
  }
  return std::nullopt;
}

std::optional<Role> supported_by(Role support) {
  switch (support) {
    case Role::main_support: return Role::main;
    case Role::primary_support: return Role::primary;
    case Role::secondary_support: return Role::secondary;
    default: return std::nullopt;
  }
}

std::string to_string(const RolePair& pair) {
  return std::string(role_name(pair.a)) + ", " + std::string(role_name(pair.b));
}

}  // namespace lam
