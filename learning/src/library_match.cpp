#include "lam/learning/library_match.hpp"

#include <algorithm>
#include <optional>
#include <string>

namespace lam::learning {

namespace {

std::optional<std::string> object_of(const ActionDef& a, const RoleBinding& roles, Role role) {
  if (auto it = roles.objects.find(role); it != roles.objects.end()) return it->second;
  if (auto it = roles.objects.find(a.canonical(role)); it != roles.objects.end()) return it->second;
  return std::nullopt;
}

bool matches_action(const ActionDef& a, const RoleBinding& roles, const SecMatrix& sec) {
  for (const RoleDecl& d : a.roles) {
    if (!d.same_as) continue;
    const auto x = object_of(a, roles, d.role), y = object_of(a, roles, *d.same_as);
    if (roles.objects.count(d.role) && roles.objects.count(*d.same_as) && x != y) return false;
  }
  // The learned roles that name distinct objects must stay distinct in the library's action.
  for (Role p : roles.principal)
    for (Role q : roles.principal)
      if (p != q && a.has_role(p) && a.has_role(q) && a.canonical(p) == a.canonical(q)) return false;
  for (const SecRow& row : a.sec.rows()) {
    if (std::all_of(row.values.begin(), row.values.end(), [](Rel v) { return v == Rel::Any; })) continue;
    const auto x = object_of(a, roles, row.pair.a), y = object_of(a, roles, row.pair.b);
    if (!x || !y || *x == *y) return false;
    const SecRow* learned = nullptr;
    for (const SecRow& l : sec.rows()) {
      const std::string& la = roles.objects.at(l.pair.a);
      const std::string& lb = roles.objects.at(l.pair.b);
      if ((la == *x && lb == *y) || (la == *y && lb == *x)) learned = &l;
    }
    if (!learned || learned->values.size() != row.values.size()) return false;
    for (std::size_t c = 0; c < row.values.size(); ++c)
      if (!matches(row.values[c], learned->values[c])) return false;
  }
  return !a.sec.rows().empty();
}

}  // namespace

std::vector<const ActionDef*> matching_actions(const Ontology& library, const RoleBinding& roles, const SecMatrix& sec) {
  std::vector<const ActionDef*> out;
  for (const ActionDef& a : library.actions())
    if (matches_action(a, roles, sec)) out.push_back(&a);
  return out;
}

std::string kind_of(const PrimitiveCall& call) {
  if (call.name != "arm_move") return call.name;
  return "arm_move(" + call.symbol("target", "free") + ")";
}

std::vector<ColumnComparison> compare_primitives(const ActionDef& library_action,
                                                 const std::vector<std::vector<LearnedPrimitive>>& learned) {
  std::vector<ColumnComparison> out;
  const std::size_t columns = std::max(library_action.steps.size(), learned.size());
  for (std::size_t c = 0; c < columns; ++c) {
    ColumnComparison row;
    row.column = static_cast<int>(c) + 1;
    if (c < library_action.steps.size())
      for (const PrimitiveCall& call : library_action.steps[c]) row.library.push_back(kind_of(call));
    if (c < learned.size())
      for (const LearnedPrimitive& p : learned[c]) row.learned.push_back(p.kind());
    std::vector<std::string> reached = row.library;
    for (std::string& k : reached)
      if (k == "arm_move(goal)") k = "arm_move(secondary)";
    row.same = reached == row.learned;
    out.push_back(std::move(row));
  }
  return out;
}

}  // namespace lam::learning
