// Completing the roles an invocation or an instruction leaves out (core/role_binding.hpp).

#include "lam/core/role_binding.hpp"

#include <gtest/gtest.h>

namespace lam {
namespace {

/// put_on_top's roles (thesis Figure 2.2): the secondary's support is the primary.
ActionDef put_on_top() {
  ActionDef a;
  a.id = "put_on_top";
  a.roles = {{Role::manipulator, {}}, {Role::main, {}}, {Role::primary, {}}, {Role::secondary, {}},
             {Role::secondary_support, Role::primary}};
  return a;
}

RestsOn on(std::map<std::string, std::string> under) {
  return [under](const std::string& object) -> std::optional<std::string> {
    const auto it = under.find(object);
    return it == under.end() ? std::nullopt : std::optional<std::string>(it->second);
  };
}

TEST(RoleBinding, ARoleDeclaredTheSameSharesItsObject) {
  const auto roles = complete_roles(put_on_top(), {{Role::main, "apple1"}, {Role::primary, "table"}, {Role::secondary, "box1"}},
                                    on({}));
  EXPECT_EQ(roles.at(Role::secondary_support), "table");
}

TEST(RoleBinding, EitherWayRound) {
  // Named as the support, the role it is declared the same as takes the object too.
  const auto roles = complete_roles(put_on_top(), {{Role::main, "apple1"}, {Role::secondary_support, "table"}}, on({}));
  EXPECT_EQ(roles.at(Role::primary), "table");
}

TEST(RoleBinding, ASupportIsWhatItsObjectRestsOnAndThenSharesItsObject) {
  // The secondary's support found from what the box rests on, then the primary declared the
  // same as it: the second pass.
  const auto roles = complete_roles(put_on_top(), {{Role::main, "apple1"}, {Role::secondary, "box1"}}, on({{"box1", "table"}}));
  EXPECT_EQ(roles.at(Role::secondary_support), "table");
  EXPECT_EQ(roles.at(Role::primary), "table");
}

TEST(RoleBinding, WhatNothingTellsStaysUnbound) {
  const auto roles = complete_roles(put_on_top(), {{Role::main, "apple1"}, {Role::secondary, "box1"}}, on({}));
  EXPECT_FALSE(roles.count(Role::primary));
  EXPECT_FALSE(roles.count(Role::secondary_support));
  EXPECT_EQ(roles.size(), 2u);
}

TEST(RoleBinding, NamedRolesAreKept) {
  const auto roles = complete_roles(put_on_top(),
                                    {{Role::main, "apple1"}, {Role::primary, "table"}, {Role::secondary, "box1"},
                                     {Role::secondary_support, "table"}},
                                    on({{"box1", "board1"}}));
  EXPECT_EQ(roles.at(Role::secondary_support), "table");
}

}  // namespace
}  // namespace lam
