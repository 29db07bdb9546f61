#pragma once
// Several demonstrations of one action combined into one description (thesis 3.2.4, Table 3.3,
// Figure 3.19): per SEC column, a primitive is kept when more than half of the recordings have
// it, as many times as most of those have it; its parameters (offsets in the target's frame,
// angles, durations) are averaged over the recordings. A row's detection rule is kept when more
// than half of the recordings show it. A column where no primitive has a majority keeps the
// commonest, since every change of column needs one.

#include <string>
#include <vector>

#include "lam/learning/demonstration.hpp"

namespace lam::learning {

/// One line of Table 3.3: how often a kind of primitive appears in one column of each recording.
struct Vote {
  int column = 0;
  std::string kind;
  std::vector<int> counts;  ///< per recording (0 for one left out)
  int kept = 0;             ///< how many times the combined action has it
};

struct CombinedAction {
  RoleBinding roles;
  SecMatrix sec;
  std::vector<std::vector<LearnedPrimitive>> columns;  ///< per SEC column with primitives, in order
  std::vector<RowRules> rules;     ///< per row, the detection rules more than half the recordings show
  std::vector<Vote> votes;
  std::vector<bool> used;          ///< per recording: its SEC and roles agreed with the majority's
  std::vector<std::string> notes;  ///< recordings left out, and why
};

/// Combines the demonstrations. Recordings whose SEC or roles differ from the majority's are
/// left out (the thesis combines demonstrations of the same SEC and roles). Throws
/// std::invalid_argument on an empty list.
CombinedAction combine(const std::vector<Demonstration>& demonstrations);

}  // namespace lam::learning
