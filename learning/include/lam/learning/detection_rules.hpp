#pragma once
// Which relation-detection rules (thesis 2.1.2.2, Table 2.3) a learned SEC's rows need, read off
// the sensors at each change the recording shows: the hand comes to touch an object as the grasp
// sensor fires (rule 1) or as the wrist feels a contact (2), and leaves it as they stop (3, 4);
// an object set down on another by the hand holding it, with a force (5) or without (6), lifted
// off it (7); and where the hand holds nothing, vision (8, 9).

#include <vector>

#include "lam/core/action.hpp"
#include "lam/core/sec.hpp"
#include "lam/learning/recording.hpp"

namespace lam::learning {

/// How long before or after a relation changes a sensor's change counts as its cause (s).
inline constexpr double kRuleWindow = 0.3;

/// The rules of each row that changes; rows that never change get none (they are judged by vision).
std::vector<RowRules> detection_rules(const Recording& recording, const SecMatrix& sec, const std::vector<double>& column_start);

}  // namespace lam::learning
