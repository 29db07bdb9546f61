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

/// A library primitive as the learner names what it finds: "arm_move(main)", "hand_grasp".
std::string kind_of(const PrimitiveCall& call);

/// How the learned primitives of one SEC column differ from a library action's (thesis 3.2.4,
/// the comparison of Figure 3.19 with Figure 2.2): the kinds in order, each side.
struct ColumnComparison {
  int column = 0;  ///< 1-based: the primitives of the transition from this column to the next
  std::vector<std::string> learned, library;
  /// The same kinds in the same order, a library arm_move(goal) taken as arm_move(secondary):
  /// the goal is a place on the secondary object, which is what a learner can find.
  bool same = false;
};
/// Per transition of the library action, the learned primitives beside its own; `learned`
/// holds the learned primitives by column (CombinedAction::columns).
std::vector<ColumnComparison> compare_primitives(const ActionDef& library_action,
                                                 const std::vector<std::vector<LearnedPrimitive>>& learned);

}  // namespace lam::learning
