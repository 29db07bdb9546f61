#include "role_binder.hpp"

namespace lam::run {

std::map<Role, std::string> bind_roles(const ActionDef& action, const Invocation& invocation, const Perception& perception) {
  std::map<Role, std::string> out = invocation.roles;
  for (const RoleDecl& d : action.roles) {
    if (d.role == Role::manipulator || out.count(d.role)) continue;
    const Role canonical = action.canonical(d.role);
    if (canonical != d.role && out.count(canonical)) {
      out[d.role] = out[canonical];
    } else if (is_support(d.role)) {
      auto object = out.find(*supported_by(d.role));
      if (object == out.end()) continue;
      if (auto support = perception.support_of(object->second)) out[d.role] = *support;
    }
  }
  // A role declared the same as a support that was inferred afterwards.
  for (const RoleDecl& d : action.roles) {
    if (d.same_as && !out.count(d.role) && out.count(*d.same_as)) out[d.role] = out[*d.same_as];
  }
  return out;
}

}  // namespace lam::run
