#include "lam/compile/ranking.hpp"

#include <algorithm>
#include <array>
#include <optional>

#include <fmt/format.h>

#include "lam/core/object_model.hpp"

namespace lam::compile {
namespace {

/// A shape's kind and its three sizes, largest first.
struct ShapeSize {
  std::string kind;
  std::array<double, 3> size{};
};

std::optional<ShapeSize> shape_size(const std::string& cls, const ClassLibrary& library) {
  if (!library.find(cls)) return std::nullopt;
  const std::optional<ObjectShape> shape = class_shape(cls, library);
  if (!shape) return std::nullopt;
  const Eigen::Vector3d size = 2.0 * shape->half_extents();
  ShapeSize out{std::string(shape->name()), {size.x(), size.y(), size.z()}};
  std::sort(out.size.begin(), out.size.end(), std::greater<>());
  return out;
}

std::string category_of(const std::string& cls, const ClassLibrary& library) {
  std::string c = cls;
  for (const ObjectClass* k = library.find(c); k && !k->parent.empty(); k = library.find(c)) c = k->parent;
  return c;
}

/// The thesis's list for focus main: whether the level asks for the same action, and which of
/// main, primary and secondary must be the same.
struct LevelNeeds {
  bool action, main, primary, secondary;
};
constexpr std::array<LevelNeeds, 10> kLevels = {{
    {true, true, true, true},    // 1 same action, main, primary and secondary
    {true, true, false, true},   // 2 same action, main, secondary
    {true, true, true, false},   // 3 same action, main, primary
    {true, true, false, false},  // 4 same action, main
    {false, true, false, true},  // 5 same main and secondary
    {false, true, true, false},  // 6 same main and primary
    {false, true, false, false}, // 7 same main
    {true, false, false, true},  // 8 same action, secondary
    {true, false, true, false},  // 9 same action, primary
    {true, false, false, false}, // 10 same action
}};

bool manipulator_changes_covered(const std::vector<SecChange>& desired, const std::vector<SecChange>& candidate) {
  bool any_manipulator = false;
  for (const SecChange& c : desired) {
    if (c.first != "manipulator" && c.second != "manipulator") continue;
    any_manipulator = true;
    if (std::find(candidate.begin(), candidate.end(), c) == candidate.end()) return false;
  }
  if (any_manipulator) return true;
  if (desired.empty()) return candidate.empty();
  for (const SecChange& c : desired)
    if (std::find(candidate.begin(), candidate.end(), c) != candidate.end()) return true;
  return false;
}

/// Whether every role an example's arguments name (besides its target) is one of the template's.
bool roles_known(const PrimitiveExample& e, const ActionDef& action) {
  for (Role role : e.roles_named)
    if (!action.has_role(role)) return false;
  return true;
}

std::string role_class(const adt::ActionDataTable& t, Role role) {
  const auto it = t.objects.find(role);
  return it == t.objects.end() ? std::string() : it->second.cls;
}

}  // namespace

Role focus_of(const std::string& target) {
  if (target == "primary") return Role::primary;
  if (target == "secondary") return Role::secondary;
  return Role::main;
}

std::vector<adt::SecLine> sec_lines(const ActionDef& action) {
  std::vector<adt::SecLine> out;
  for (const SecRow& row : action.sec.rows()) {
    adt::SecLine line{std::string(role_name(row.pair.a)), std::string(role_name(row.pair.b)), {}};
    for (Rel r : row.values) line.entries.emplace_back(1, to_char(r));
    out.push_back(std::move(line));
  }
  return out;
}

std::vector<std::vector<DesiredPrimitive>> desired_primitives(const ActionDef& action) {
  const std::vector<adt::SecLine> sec = sec_lines(action);
  std::vector<std::vector<DesiredPrimitive>> out;
  for (std::size_t s = 0; s < action.steps.size(); ++s) {
    std::vector<DesiredPrimitive> step;
    std::map<std::pair<std::string, std::string>, int> seen;
    for (std::size_t i = 0; i < action.steps[s].size(); ++i) {
      const PrimitiveCall& call = action.steps[s][i];
      DesiredPrimitive d;
      d.column = static_cast<int>(s) + 1;
      d.index = static_cast<int>(i) + 1;
      d.name = call.name;
      d.target = call.symbol("target");
      d.ordinal = ++seen[{d.name, d.target}];
      d.context = changes_at(sec, d.column);
      step.push_back(std::move(d));
    }
    out.push_back(std::move(step));
  }
  return out;
}

int class_similarity(const std::string& a, const std::string& b, const ClassLibrary& library) {
  if (a.empty() || b.empty()) return a == b ? 3 : 0;
  if (a == b) return 3;
  if (!library.find(a) || !library.find(b)) return 0;
  if (category_of(a, library) == category_of(b, library)) return 2;
  const auto sa = shape_size(a, library), sb = shape_size(b, library);
  if (!sa || !sb || sa->kind != sb->kind) return 0;
  for (std::size_t i = 0; i < 3; ++i) {
    const double lo = std::min(sa->size[i], sb->size[i]), hi = std::max(sa->size[i], sb->size[i]);
    if (lo <= 0 || hi / lo > 1.5) return 0;
  }
  return 1;
}

int thesis_level(bool same_action, bool same_main, bool same_primary, bool same_secondary, Role focus) {
  // For a primitive aimed at primary (secondary), main and that role trade places in the list.
  bool m = same_main, p = same_primary, s = same_secondary;
  if (focus == Role::primary) std::swap(m, p);
  if (focus == Role::secondary) std::swap(m, s);
  for (std::size_t i = 0; i < kLevels.size(); ++i) {
    const LevelNeeds& n = kLevels[i];
    if ((!n.action || same_action) && (!n.main || m) && (!n.primary || p) && (!n.secondary || s))
      return static_cast<int>(i) + 1;
  }
  return 0;
}

std::string level_text(int level, Role focus) {
  if (level >= 31 || level < 1) return "type, argument and context";
  const int tier = (level - 1) / 10;
  const LevelNeeds& n = kLevels[static_cast<std::size_t>((level - 1) % 10)];
  // The list's main slot names the focus role, and the focus role's slot names main.
  std::string main = "main", primary = "primary", secondary = "secondary";
  if (focus == Role::primary) std::swap(main, primary);
  if (focus == Role::secondary) std::swap(main, secondary);
  std::string out = n.action ? "action" : "";
  const auto add = [&](bool need, const std::string& what) {
    if (need) out += (out.empty() ? "" : " + ") + what;
  };
  const std::vector<std::pair<bool, std::string>> parts = {{n.main, main}, {n.primary, primary}, {n.secondary, secondary}};
  for (const auto& [need, what] : parts) add(need, what);
  if (tier == 1) return "category: " + out;
  if (tier == 2) return "shape: " + out;
  return out;
}

std::vector<OntologyCandidate> ontology_candidates(const DesiredPrimitive& desired, const Ontology& ontology) {
  std::vector<OntologyCandidate> out;
  for (const ActionDef& a : ontology.actions()) {
    for (const auto& step : desired_primitives(a)) {
      for (const DesiredPrimitive& p : step) {
        if (p.name != desired.name || p.target != desired.target || p.ordinal != desired.ordinal) continue;
        if (!manipulator_changes_covered(desired.context, p.context)) continue;
        out.push_back({a.id, p.column, p.index});
      }
    }
  }
  return out;
}

bool same_action(const std::string& adt_action, const std::string& action) {
  if (adt_action == action) return true;
  const std::string prefix = action + "_compiled";
  return adt_action.compare(0, prefix.size(), prefix) == 0 &&
         adt_action.find_first_not_of("0123456789_", prefix.size()) == std::string::npos;
}

CandidateRanker::CandidateRanker(const ActionDef& action, RoleClasses classes, const AdtDatabase& db,
                                 const ClassLibrary& library)
    : action_(action), classes_(std::move(classes)), db_(db), library_(library), tables_(db.tables().size()) {}

int CandidateRanker::similarity(const std::string& desired, const std::string& other) {
  const auto key = std::make_pair(desired, other);
  if (const auto it = pairs_.find(key); it != pairs_.end()) return it->second;
  return pairs_[key] = class_similarity(desired, other, library_);
}

const std::array<int, 4>& CandidateRanker::similarities(std::size_t table) {
  std::optional<std::array<int, 4>>& cached = tables_[table];
  if (!cached) {
    const adt::ActionDataTable& t = db_.tables()[table].table;
    const std::array<Role, 4> roles = {Role::main, Role::primary, Role::secondary, Role::tool};
    std::array<int, 4> sim{};
    for (std::size_t i = 0; i < roles.size(); ++i) {
      const auto it = classes_.find(roles[i]);
      sim[i] = similarity(it == classes_.end() ? std::string() : it->second, role_class(t, roles[i]));
    }
    cached = sim;
  }
  return *cached;
}

std::vector<Candidate> CandidateRanker::rank(const DesiredPrimitive& desired) {
  const Role focus = focus_of(desired.target);
  std::vector<Candidate> out;
  for (const PrimitiveExample& e : db_.examples(desired.name, desired.target)) {
    if (e.ordinal != desired.ordinal) continue;
    if (!manipulator_changes_covered(desired.context, e.context)) continue;
    if (!roles_known(e, action_)) continue;
    const bool act = same_action(db_.tables()[e.table].table.name, action_.id);
    const std::array<int, 4>& sim = similarities(e.table);
    Candidate c{&e, 31, sim[0] + sim[1] + sim[2] + sim[3]};
    for (int tier = 0; tier < 3; ++tier) {
      const int need = 3 - tier;
      const int level = thesis_level(act, sim[0] >= need, sim[1] >= need, sim[2] >= need, focus);
      if (level > 0) {
        c.level = tier * 10 + level;
        break;
      }
    }
    out.push_back(c);
  }
  std::stable_sort(out.begin(), out.end(), [](const Candidate& a, const Candidate& b) {
    if (a.level != b.level) return a.level < b.level;
    return a.closeness > b.closeness;
  });
  return out;
}

std::vector<Candidate> rank_candidates(const DesiredPrimitive& desired, const ActionDef& action,
                                       const RoleClasses& classes, const AdtDatabase& db,
                                       const ClassLibrary& library) {
  return CandidateRanker(action, classes, db, library).rank(desired);
}

}  // namespace lam::compile
