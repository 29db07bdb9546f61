#include "lam/learning/combination.hpp"

#include <algorithm>
#include <map>
#include <stdexcept>

#include <fmt/format.h>

namespace lam::learning {

namespace {

/// What two recordings must share to be combined: the SEC with its rows, and the role names.
std::string signature(const Demonstration& d) {
  std::string s = to_string(d.sec) + "|";
  for (Role role : d.roles.principal) s += std::string(role_name(role)) + ",";
  return s;
}

std::vector<const LearnedPrimitive*> in_column(const Demonstration& d, int column) {
  std::vector<const LearnedPrimitive*> out;
  for (const LearnedPrimitive& p : d.primitives)
    if (p.column == column) out.push_back(&p);
  return out;
}

/// The most common of the non-zero counts; of equally common ones, the smaller.
int mode(const std::vector<int>& counts) {
  std::map<int, int> how_often;
  for (int c : counts)
    if (c > 0) ++how_often[c];
  int best = 0, seen = 0;
  for (const auto& [count, times] : how_often)
    if (times > seen) best = count, seen = times;
  return best;
}

/// The i-th of the `kept` primitives of `kind`, averaged over the recordings that have exactly
/// `kept` of them: only there is the i-th one the same motion in each (a recording with one more,
/// a reach split by a hesitation, would put an approach beside a descent).
LearnedPrimitive average(const std::vector<std::vector<const LearnedPrimitive*>>& per_recording, const std::string& kind,
                         int occurrence, int kept) {
  std::vector<const LearnedPrimitive*> found;
  for (const auto& column : per_recording) {
    std::vector<const LearnedPrimitive*> of_kind;
    for (const LearnedPrimitive* p : column)
      if (p->kind() == kind) of_kind.push_back(p);
    if (static_cast<int>(of_kind.size()) == kept) found.push_back(of_kind[static_cast<std::size_t>(occurrence)]);
  }
  if (found.empty()) return {};
  auto most = [&](auto member) {  // what most of them say (the grasp type most of them took)
    std::map<std::string, int> said;
    for (const LearnedPrimitive* p : found) ++said[p->*member];
    return std::max_element(said.begin(), said.end(), [](auto& a, auto& b) { return a.second < b.second; })->first;
  };
  // Offsets from one frame only: a lift measured over where main was is not one from the target's centre.
  const std::string over = most(&LearnedPrimitive::over);
  std::erase_if(found, [&](const LearnedPrimitive* p) { return p->over != over; });
  LearnedPrimitive out = *found.front();
  const double n = static_cast<double>(found.size());
  Eigen::Vector3d offset = Eigen::Vector3d::Zero(), axis = Eigen::Vector3d::Zero(), amplitude = Eigen::Vector3d::Zero(),
                  cosine = Eigen::Vector3d::Zero();
  double angle = 0.0, omega = 0.0, duration = 0.0;
  int initial = 0;
  for (const LearnedPrimitive* p : found) {
    offset += p->offset;
    axis += p->axis * p->angle;
    angle += p->angle;
    amplitude += p->amplitude;
    cosine += p->cosine;
    omega += p->omega;
    duration += p->t_end - p->t_start;
    initial += p->initial ? 1 : 0;
  }
  out.offset = offset / n;
  out.axis = axis.norm() > 0.0 ? axis.normalized() : out.axis;
  out.angle = angle / n;
  out.amplitude = amplitude / n;
  out.cosine = cosine / n;
  out.omega = omega / n;
  out.initial = 2 * initial > static_cast<int>(found.size());
  out.shape = most(&LearnedPrimitive::shape);
  out.t_start = 0.0;
  out.t_end = duration / n;
  return out;
}

}  // namespace

CombinedAction combine(const std::vector<Demonstration>& demos) {
  if (demos.empty()) throw std::invalid_argument("combine: no demonstration");
  CombinedAction out;
  // The majority's SEC and roles; the first recording's where none has a majority.
  std::map<std::string, int> agree;
  for (const Demonstration& d : demos) ++agree[signature(d)];
  std::string majority = signature(demos.front());
  for (const auto& [s, n] : agree)
    if (n > agree[majority]) majority = s;
  const Demonstration* reference = nullptr;
  for (const Demonstration& d : demos) {
    const bool same = signature(d) == majority;
    out.used.push_back(same);
    if (same && !reference) reference = &d;
    if (!same)
      out.notes.push_back(fmt::format("{}: left out, its SEC or roles differ from the other recordings':\n{}",
                                      d.path.string(), to_string(d.sec)));
  }
  out.roles = reference->roles;
  out.sec = reference->sec;
  const std::size_t used = static_cast<std::size_t>(std::count(out.used.begin(), out.used.end(), true));

  for (const SecRow& row : out.sec.rows()) {
    std::map<int, std::size_t> seen;
    for (std::size_t i = 0; i < demos.size(); ++i) {
      if (!out.used[i]) continue;
      for (const RowRules& r : demos[i].rules)
        if (r.pair.same_as(row.pair))
          for (int rule : r.rules) ++seen[rule];
    }
    RowRules kept{row.pair, {}};
    for (const auto& [rule, n] : seen)
      if (2 * n > used) kept.rules.push_back(rule);
    if (!kept.rules.empty()) out.rules.push_back(std::move(kept));
  }

  const int columns = std::max(1, static_cast<int>(out.sec.columns()) - 1);
  for (int c = 1; c <= columns; ++c) {
    std::vector<std::vector<const LearnedPrimitive*>> per_recording;
    for (std::size_t i = 0; i < demos.size(); ++i) per_recording.push_back(out.used[i] ? in_column(demos[i], c) : std::vector<const LearnedPrimitive*>{});
    // Table 3.3: the kinds in this column, in the order they first appear.
    std::vector<std::string> kinds;
    for (const auto& column : per_recording)
      for (const LearnedPrimitive* p : column)
        if (std::find(kinds.begin(), kinds.end(), p->kind()) == kinds.end()) kinds.push_back(p->kind());
    std::map<std::string, int> kept;
    const std::size_t first_vote = out.votes.size();
    std::size_t most = 0;  // the recordings that have the commonest kind
    for (const std::string& kind : kinds) {
      Vote v{c, kind, {}, 0};
      std::size_t having = 0;
      for (const auto& column : per_recording) {
        const int n = static_cast<int>(std::count_if(column.begin(), column.end(), [&](auto* p) { return p->kind() == kind; }));
        v.counts.push_back(n);
        having += n > 0 ? 1 : 0;
      }
      if (2 * having > used) v.kept = mode(v.counts);
      if (v.kept > 0) kept[kind] = v.kept;
      most = std::max(most, having);
      out.votes.push_back(std::move(v));
    }
    // Every change of column needs a primitive: where none has a majority, the commonest ones
    // stand (a column the recordings disagree on).
    if (kept.empty() && most > 0) {
      for (std::size_t k = first_vote; k < out.votes.size(); ++k) {
        Vote& v = out.votes[k];
        if (static_cast<std::size_t>(std::count_if(v.counts.begin(), v.counts.end(), [](int n) { return n > 0; })) != most) continue;
        v.kept = mode(v.counts);
        kept[v.kind] = v.kept;
      }
      out.notes.push_back(fmt::format("column {}: no primitive is in more than half of the recordings; kept the ones "
                                      "{} of {} have", c, most, used));
    }
    // The order: that of a recording that has exactly the kept primitives, else of first
    // appearance, each kind's repetitions together.
    std::vector<std::string> order;
    for (const auto& column : per_recording) {
      std::map<std::string, int> have;
      std::vector<std::string> sequence;
      for (const LearnedPrimitive* p : column)
        if (kept.count(p->kind())) {
          ++have[p->kind()];
          sequence.push_back(p->kind());
        }
      if (have == kept) {
        order = sequence;
        break;
      }
    }
    if (order.empty())
      for (const std::string& kind : kinds)
        for (int i = 0; i < (kept.count(kind) ? kept.at(kind) : 0); ++i) order.push_back(kind);
    std::vector<LearnedPrimitive> primitives;
    std::map<std::string, int> occurrence;
    for (const std::string& kind : order)
      primitives.push_back(average(per_recording, kind, occurrence[kind]++, kept.count(kind) ? kept.at(kind) : 1));
    for (LearnedPrimitive& p : primitives) p.column = c;
    out.columns.push_back(std::move(primitives));
  }
  return out;
}

}  // namespace lam::learning
