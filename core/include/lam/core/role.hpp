#pragma once
// Object roles (thesis Table 2.1) and the pair of roles a SEC row relates.

#include <array>
#include <optional>
#include <string>
#include <string_view>

namespace lam {

/// The roles an object can play in an action. `free` is not a role: it is a target of arm_move.
enum class Role {
  manipulator,
  tool,
  main,
  primary,
  secondary,
  main_support,
  primary_support,
  secondary_support,
  load,
};

inline constexpr std::array kAllRoles = {
    Role::manipulator,  Role::tool,         Role::main,
    Role::primary,      Role::secondary,    Role::main_support,
    Role::primary_support, Role::secondary_support, Role::load,
};

std::string_view role_name(Role role);
std::optional<Role> role_from_name(std::string_view name);

/// The supported object of a support role (main_support → main, …); nothing for other roles.
std::optional<Role> supported_by(Role support);
constexpr bool is_support(Role role) {
  return role == Role::main_support || role == Role::primary_support ||
         role == Role::secondary_support;
}

/// An unordered pair of roles: the relation R(a, b) is symmetric.
struct RolePair {
  Role a = Role::manipulator;
  Role b = Role::main;

  bool involves(Role role) const { return a == role || b == role; }
  /// The role paired with `role` in this pair; `role` must be one of the two.
  Role other(Role role) const { return a == role ? b : a; }
  bool same_as(const RolePair& o) const {
    return (a == o.a && b == o.b) || (a == o.b && b == o.a);
  }
  bool operator==(const RolePair&) const = default;
};

/// "manipulator, main" — the way rows are written in `.act` files and reports.
std::string to_string(const RolePair& pair);

}  // namespace lam
