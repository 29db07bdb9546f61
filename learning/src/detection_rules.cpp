#include "lam/learning/detection_rules.hpp"

#include <algorithm>
#include <set>

namespace lam::learning {

namespace {

/// Samples within the window around time `at`.
struct Window {
  std::size_t from = 0, to = 0, at = 0;
};

Window around(const std::vector<double>& t, double at) {
  Window w;
  w.from = static_cast<std::size_t>(std::lower_bound(t.begin(), t.end(), at - kRuleWindow) - t.begin());
  w.at = std::min(static_cast<std::size_t>(std::lower_bound(t.begin(), t.end(), at) - t.begin()), t.size() - 1);
  w.to = std::min(static_cast<std::size_t>(std::upper_bound(t.begin(), t.end(), at + kRuleWindow) - t.begin()), t.size() - 1);
  return w;
}

bool rises(const std::vector<bool>& flag, const Window& w) {
  for (std::size_t i = std::max<std::size_t>(w.from, 1); i <= w.to; ++i)
    if (!flag[i - 1] && flag[i]) return true;
  return false;
}
bool falls(const std::vector<bool>& flag, const Window& w) {
  for (std::size_t i = std::max<std::size_t>(w.from, 1); i <= w.to; ++i)
    if (flag[i - 1] && !flag[i]) return true;
  return false;
}
bool any(const std::vector<bool>& flag, const Window& w) {
  for (std::size_t i = w.from; i <= w.to; ++i)
    if (flag[i]) return true;
  return false;
}

}  // namespace

std::vector<RowRules> detection_rules(const Recording& r, const SecMatrix& sec, const std::vector<double>& column_start) {
  std::vector<RowRules> out;
  for (const SecRow& row : sec.rows()) {
    const bool hand = row.pair.involves(Role::manipulator);
    std::set<int> rules;
    for (std::size_t c = 1; c < row.values.size() && c < column_start.size(); ++c) {
      const Rel before = row.values[c - 1], after = row.values[c];
      if (before == after) continue;
      const Window w = around(r.t, column_start[c]);
      const bool holding = r.grasped[w.at] || any(r.grasped, w);
      if (hand && before == Rel::N && after == Rel::T) {
        if (rises(r.grasped, w)) rules.insert(1);
        else if (any(r.contact_z, w)) rules.insert(2);
      } else if (hand && before == Rel::T && after == Rel::N) {
        if (falls(r.grasped, w)) rules.insert(3);
        else if (falls(r.contact_z, w)) rules.insert(4);
      } else if (!hand && before == Rel::N && after == Rel::T) {
        rules.insert(holding ? (any(r.contact_z, w) ? 5 : 6) : 8);
      } else if (!hand && before == Rel::T && after == Rel::N) {
        rules.insert(holding ? 7 : 9);
      }
    }
    if (!rules.empty()) out.push_back({row.pair, {rules.begin(), rules.end()}});
  }
  return out;
}

}  // namespace lam::learning
