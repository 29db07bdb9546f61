#include "lam/learning/demonstration.hpp"

#include <algorithm>

#include <fmt/format.h>

#include "lam/core/role_inference.hpp"
#include "lam/core/trace.hpp"
#include "lam/learning/arm_primitives.hpp"
#include "lam/learning/detection_rules.hpp"
#include "lam/learning/hand_primitives.hpp"

namespace lam::learning {

namespace {

/// The order roles are written in, and the order in which they claim an object as principal.
constexpr std::array kRoleOrder = {Role::manipulator, Role::main,         Role::primary,
                                   Role::secondary,   Role::tool,         Role::load,
                                   Role::main_support, Role::primary_support, Role::secondary_support};

/// Columns of a set of relation series: a new column where any of them changes, with the time
/// it begins (thesis 2.1.1.2: repeated columns dropped).
struct Columns {
  std::vector<std::vector<Rel>> values;  ///< per series, per column
  std::vector<double> start;
};

Columns columns_of(const std::vector<double>& t, const std::vector<std::vector<Rel>>& series) {
  Columns c;
  c.values.resize(series.size());
  for (std::size_t i = 0; i < t.size(); ++i) {
    bool changed = i == 0;
    for (std::size_t k = 0; k < series.size() && !changed; ++k) changed = series[k][i] != c.values[k].back();
    if (!changed) continue;
    for (std::size_t k = 0; k < series.size(); ++k) c.values[k].push_back(series[k][i]);
    c.start.push_back(t[i]);
  }
  return c;
}

}  // namespace

Role RoleBinding::principal_of(Role role) const {
  const auto it = objects.find(role);
  if (it == objects.end()) return role;
  for (Role p : principal)
    if (objects.at(p) == it->second) return p;
  return role;
}

std::vector<Rel> debounce(const std::vector<double>& t, const std::vector<Rel>& values, double min_duration) {
  std::vector<Rel> out = values;
  std::size_t i = 0;
  while (i < out.size()) {
    std::size_t j = i;
    while (j + 1 < out.size() && out[j + 1] == out[i]) ++j;
    // A short run between two others is a flicker; one at either end of the recording is kept.
    const bool inner = i > 0 && j + 1 < out.size();
    if (inner && t[j + 1] - t[i] < min_duration) std::fill(out.begin() + static_cast<std::ptrdiff_t>(i),
                                                           out.begin() + static_cast<std::ptrdiff_t>(j) + 1, out[i - 1]);
    i = j + 1;
  }
  return out;
}

Demonstration analyse(const Recording& r, const LearningParams& params, const std::vector<GraspPosture>& postures) {
  Demonstration d;
  d.path = r.path;
  d.duration = r.t.back() - r.t.front();
  const std::string where = r.path.string();

  // Every pair's relation, flickers removed, over the columns where any of them changes.
  std::vector<std::vector<Rel>> series;
  for (const RelationTrack& track : r.relations) series.push_back(debounce(r.t, track.values, params.relation_debounce));
  const Columns all = columns_of(r.t, series);
  if (all.start.size() < 2) throw RecordingError(fmt::format("{}: no touching relation changes: nothing was done", where));

  // The roles, from the relation changes alone (thesis 3.2.2); heights say which of two
  // touching objects is the support.
  std::vector<ObjectPairRelations> pairs;
  for (std::size_t k = 0; k < r.relations.size(); ++k) pairs.push_back({r.relations[k].a, r.relations[k].b, all.values[k]});
  std::map<std::string, double> heights;
  for (const ObjectTrack& o : r.objects) {
    for (const auto& p : o.pose)
      if (p) {
        heights[o.name] = (*p)[2];
        break;
      }
  }
  heights[kHand] = r.ee.front().position.z();
  InferredRoles inferred = infer_roles(pairs, heights);
  d.role_notes = inferred.notes;
  if (!inferred.objects.count(Role::main))
    throw RecordingError(fmt::format("{}: {}", where, inferred.notes.empty() ? "no roles found" : inferred.notes.front()));
  d.roles.objects = inferred.objects;
  for (Role role : kRoleOrder) {
    const auto it = d.roles.objects.find(role);
    if (it == d.roles.objects.end()) continue;
    const bool taken = std::any_of(d.roles.principal.begin(), d.roles.principal.end(),
                                   [&](Role p) { return d.roles.objects.at(p) == it->second; });
    if (!taken) d.roles.principal.push_back(role);
  }

  // The SEC: the relations between the roles' objects, with the times its columns begin.
  std::vector<RolePair> rows;
  std::vector<std::vector<Rel>> row_series;
  for (std::size_t i = 0; i < d.roles.principal.size(); ++i) {
    for (std::size_t j = i + 1; j < d.roles.principal.size(); ++j) {
      const Role a = d.roles.principal[i], b = d.roles.principal[j];
      const std::string& oa = d.roles.objects.at(a);
      const std::string& ob = d.roles.objects.at(b);
      for (std::size_t k = 0; k < r.relations.size(); ++k) {
        const RelationTrack& track = r.relations[k];
        // Where a tool lies before it is taken up and after it is put down is not part of what it
        // does (the spoon's table, which the bowl stands on too).
        if ((a == Role::tool || b == Role::tool) && all.values[k].front() == Rel::T) continue;
        if ((track.a == oa && track.b == ob) || (track.a == ob && track.b == oa)) {
          rows.push_back({a, b});
          row_series.push_back(series[k]);
        }
      }
    }
  }
  const Columns sec = columns_of(r.t, row_series);
  std::vector<SecRow> sec_rows;
  for (std::size_t k = 0; k < rows.size(); ++k) sec_rows.push_back({rows[k], sec.values[k]});
  d.sec = SecMatrix(std::move(sec_rows));
  d.column_start = sec.start;
  d.rules = detection_rules(r, d.sec, d.column_start);

  // The primitives, each in the column it starts in; the last column is the state the action
  // ends in and has none of its own: what starts there finishes the column before. A motion
  // starts where it first moves faster than the threshold, seen half a filter window early
  // (the filter is centred).
  std::vector<TargetObject> targets;
  for (Role role : d.roles.principal) {
    // The thesis's targets are main, primary and secondary (3.2.3.2); a support (the table) is
    // where things are, and its centre is no place to go to.
    if (role == Role::manipulator || is_support(role)) continue;
    if (const ObjectTrack* track = r.object(d.roles.objects.at(role))) targets.push_back({std::string(role_name(role)), track});
  }
  d.primitives = find_arm_primitives(r, targets, params, &d.arm_segmentation);
  for (LearnedPrimitive& p : find_hand_primitives(r, params, postures, &d.hand_segmentation))
    d.primitives.push_back(std::move(p));
  std::stable_sort(d.primitives.begin(), d.primitives.end(),
                   [](const LearnedPrimitive& a, const LearnedPrimitive& b) { return a.t_start < b.t_start; });
  // A motion the change of column cut short (the relations changed while it still went on, and
  // it ended soon after: a push that parted two objects, a reach that touched) was going further:
  // the learned goal lies a little past where it stopped, or the action's motion would stop short
  // of the change.
  const SegmentationTrace& arm = d.arm_segmentation;
  auto speed_at = [&](double t) {
    const auto i = static_cast<std::size_t>(std::lower_bound(arm.t.begin(), arm.t.end(), t) - arm.t.begin());
    return i < arm.speed.size() ? arm.speed[i] : 0.0;
  };
  // A periodic motion cut short so (a saw that went on until the blade met the board) lasts as
  // long again: the change ends it in a run as it did in the demonstration, and a cut that takes
  // a few strokes more is not left unfinished.
  for (LearnedPrimitive& p : d.primitives) {
    const bool moves = p.type == PrimitiveType::arm_move && p.target != "free" && p.displacement.norm() > 0.0;
    if (!moves && p.type != PrimitiveType::arm_move_periodic) continue;
    const bool cut = std::any_of(d.column_start.begin() + 1, d.column_start.end(), [&](double t) {
      return t > p.t_start && t <= p.t_end && p.t_end - t <= params.cut_window && speed_at(t) > params.arm_speed;
    });
    if (!cut) continue;
    if (moves) p.offset += p.displacement.normalized() * params.carry_on;
    else p.t_end += p.t_end - p.t_start;
  }
  const int last = std::max(1, static_cast<int>(d.column_start.size()) - 1);
  for (LearnedPrimitive& p : d.primitives) {
    const double starts = std::min(p.t_onset + params.filter_window / 2, p.t_end);
    const auto after = std::upper_bound(d.column_start.begin(), d.column_start.end(), starts);
    p.column = std::clamp(static_cast<int>(after - d.column_start.begin()), 1, last);
  }
  // A column no motion starts in, ended by a relation that changed while the hand only began to
  // move (a knife lifted out of a cut leaves the board under it before it is faster than the
  // threshold), is the start of the motion that follows at once: the action needs it there, or
  // its column would wait forever; the motion goes on in the next column, as the library writes
  // a motion that passes two changes.
  for (int c = 1; c < last; ++c) {
    const bool empty = std::none_of(d.primitives.begin(), d.primitives.end(), [&](const LearnedPrimitive& p) { return p.column == c; });
    if (!empty) continue;
    const auto next = std::find_if(d.primitives.begin(), d.primitives.end(), [&](const LearnedPrimitive& p) {
      return p.column == c + 1 && p.type == PrimitiveType::arm_move;
    });
    if (next == d.primitives.end() || next->t_start - d.column_start[static_cast<std::size_t>(c)] > params.slow_start) continue;
    LearnedPrimitive begun = *next;
    begun.column = c;
    d.primitives.insert(next, std::move(begun));
  }
  return d;
}

}  // namespace lam::learning
