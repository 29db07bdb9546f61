#pragma once
// Which actions of a library a learned SEC is (thesis 2.1.1.2: an action is its SEC): those whose
// every defined row, its roles resolved to the learned roles' objects, is matched by the learned
// relation of the same two objects, and whose declared role identities (`secondary = primary`)
// hold among the objects found.

#include <vector>

#include "lam/core/ontology.hpp"
#include "lam/learning/demonstration.hpp"

namespace lam::learning {

std::vector<const ActionDef*> matching_actions(const Ontology& library, const RoleBinding& roles, const SecMatrix& sec);

}  // namespace lam::learning
