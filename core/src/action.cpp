#include "lam/core/action.hpp"

namespace lam {

bool ActionDef::has_role(Role role) const {
  for (const RoleDecl& d : roles) {
    if (d.role == role) return true;
  }
  return false;
}

Role ActionDef::canonical(Role role) const {
  // Follow same_as links; the bound stops a cycle (which validation reports) from looping.
  for (std::size_t hops = 0; hops < roles.size(); ++hops) {
    const RoleDecl* decl = nullptr;
    for (const RoleDecl& d : roles) {
      if (d.role == role) decl = &d;
    }
    if (!decl || !decl->same_as) return role;
    role = *decl->same_as;
  }
  return role;
}

const RowRules* ActionDef::rules_for(const RolePair& pair) const {
  for (const RowRules& r : rules) {
    if (r.pair.same_as(pair)) return &r;
  }
  return nullptr;
}

}  // namespace lam
