#include "lam/core/role_binding.hpp"

namespace lam {

std::map<Role, std::string> complete_roles(const ActionDef& action, std::map<Role, std::string> roles,
                                           const RestsOn& rests_on) {
  // Twice: a support found in the first pass may be declared the same as another role.
  for (int pass = 0; pass < 2; ++pass) {
    for (const RoleDecl& d : action.roles) {
      if (!d.same_as) continue;
      if (roles.count(d.role) && !roles.count(*d.same_as)) roles[*d.same_as] = roles.at(d.role);
      if (!roles.count(d.role) && roles.count(*d.same_as)) roles[d.role] = roles.at(*d.same_as);
    }
    for (const RoleDecl& d : action.roles) {
      if (!is_support(d.role) || roles.count(d.role)) continue;
      const auto supported = roles.find(*supported_by(d.role));
      if (supported == roles.end()) continue;
      if (std::optional<std::string> under = rests_on(supported->second)) roles[d.role] = *under;
    }
  }
  return roles;
}

}  // namespace lam
