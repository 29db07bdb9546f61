#include "lam/core/role_inference.hpp"

#include <algorithm>
#include <set>

namespace lam {

namespace {

bool n_t_n(const std::vector<Rel>& v) {
  return v.size() >= 3 && v.front() == Rel::N && v.back() == Rel::N &&
         std::find(v.begin(), v.end(), Rel::T) != v.end();
}
bool changes(const std::vector<Rel>& v, Rel from, Rel to) {
  for (std::size_t i = 1; i < v.size(); ++i) {
    if (v[i - 1] == from && v[i] == to) return true;
  }
  return false;
}
bool constant_t(const std::vector<Rel>& v) {
  return !v.empty() && std::all_of(v.begin(), v.end(), [](Rel r) { return r == Rel::T; });
}
bool involves(const ObjectPairRelations& r, const std::string& o) { return r.a == o || r.b == o; }
const std::string& other(const ObjectPairRelations& r, const std::string& o) {
  return r.a == o ? r.b : r.a;
}

const std::vector<Rel>* relation(const std::vector<ObjectPairRelations>& relations, const std::string& a,
                                 const std::string& b) {
  for (const auto& r : relations)
    if ((r.a == a && r.b == b) || (r.a == b && r.b == a)) return &r.values;
  return nullptr;
}

/// The object a held object is used on, as a tool: its relation with the held object goes N…T…N,
/// the manipulator holds the held object whenever they touch, and never touches it itself. Of
/// several, the one touched first (the cucumber the knife cuts, not the board the blade meets
/// below it), then the longest. Empty when the held object is no tool (it is put somewhere, or
/// touches only what it lies on).
std::string acted_on_by(const std::vector<ObjectPairRelations>& relations, const std::string& manipulator,
                        const std::string& held) {
  const std::vector<Rel>* holding = relation(relations, manipulator, held);
  if (!holding) return {};
  std::string best;
  std::size_t best_first = 0, best_length = 0;
  for (const auto& r : relations) {
    if (!involves(r, held)) continue;
    const std::string& o = other(r, held);
    if (o == manipulator || !n_t_n(r.values) || r.values.size() != holding->size()) continue;
    if (const std::vector<Rel>* touched = relation(relations, manipulator, o);
        touched && std::find(touched->begin(), touched->end(), Rel::T) != touched->end())
      continue;
    std::size_t first = r.values.size(), length = 0;
    bool held_throughout = true;
    for (std::size_t i = 0; i < r.values.size(); ++i) {
      if (r.values[i] != Rel::T) continue;
      first = std::min(first, i);
      ++length;
      held_throughout = held_throughout && (*holding)[i] == Rel::T;
    }
    if (!held_throughout) continue;
    if (best.empty() || first < best_first || (first == best_first && length > best_length)) {
      best = o;
      best_first = first;
      best_length = length;
    }
  }
  return best;
}

}  // namespace

InferredRoles infer_roles(const std::vector<ObjectPairRelations>& relations,
                          const std::map<std::string, double>& heights) {
  InferredRoles out;
  // Candidates for (manipulator, main): relations that go N…T…N.
  std::vector<const ObjectPairRelations*> ntn;
  for (const auto& r : relations) {
    if (n_t_n(r.values)) ntn.push_back(&r);
  }
  // The manipulator touches nothing at the start and at the end.
  auto free_at_ends = [&](const std::string& o) {
    return std::all_of(relations.begin(), relations.end(), [&](const ObjectPairRelations& r) {
      return !involves(r, o) || r.values.empty() ||
             (r.values.front() != Rel::T && r.values.back() != Rel::T);
    });
  };
  // Of the manipulator's N…T…N partners, main is the one that changes its contacts with the
  // others: leaving one and joining another most of all (the knife of the insert example, not
  // the table the hand also touched), else any change; an object that changes none (poked, or
  // pushed along its support) can still be main when it is the only partner.
  auto main_score = [&](const std::string& o, const std::string& m) {
    bool t_to_n = false, n_to_t = false;
    for (const auto& r : relations) {
      if (!involves(r, o) || other(r, o) == m) continue;
      t_to_n = t_to_n || changes(r.values, Rel::T, Rel::N);
      n_to_t = n_to_t || changes(r.values, Rel::N, Rel::T);
    }
    return (t_to_n && n_to_t ? 2 : 0) + (t_to_n || n_to_t ? 1 : 0);
  };
  std::string manipulator, main;
  int best = -1;
  for (const auto* r : ntn) {
    for (const auto& [m, x] : {std::pair{r->a, r->b}, std::pair{r->b, r->a}}) {
      // The thesis's test: an object whose other relations change cannot be the manipulator.
      if (!free_at_ends(m) || (free_at_ends(x) && main_score(m, x) > main_score(x, m))) continue;
      const int score = main_score(x, m);
      if (score > best) {
        best = score;
        manipulator = m;
        main = x;
      }
    }
  }
  if (main.empty()) {
    out.notes.push_back("no relation goes N…T…N between a free object and one that changes its "
                        "contacts: no manipulator and main object found");
    return out;
  }
  out.objects[Role::manipulator] = manipulator;
  out.notes.push_back(manipulator + " is the manipulator: its relation with " + main +
                      " goes N…T…N and it touches nothing at the start and the end");
  // With a tool, main is defined with regard to the tool (thesis Table 2.1): what the held object
  // touches and leaves while the manipulator holds it, and the manipulator itself never touches.
  std::string tool;
  if (const std::string acted_on = acted_on_by(relations, manipulator, main); !acted_on.empty()) {
    tool = main;
    main = acted_on;
    out.objects[Role::tool] = tool;
    out.notes.push_back(tool + " is the tool: held by " + manipulator + ", it touches " + main +
                        " and leaves it again");
    out.notes.push_back(main + " is the main object: its relation with the tool goes N…T…N");
  } else {
    out.notes.push_back(main + (best >= 2   ? " is the main object: it both leaves and joins other objects"
                                 : best == 1 ? " is the main object: it changes its contacts with other objects"
                                             : " is the main object: the only one the manipulator touches and lets go"));
  }
  out.objects[Role::main] = main;

  for (const auto& r : relations) {
    if (!involves(r, main)) continue;
    const std::string& o = other(r, main);
    if (o == manipulator || o == tool) continue;
    if (!out.objects.count(Role::primary) && r.values.front() == Rel::T && changes(r.values, Rel::T, Rel::N)) {
      out.objects[Role::primary] = o;
      out.notes.push_back(o + " is the primary object: main goes from T to N with it");
      // Put back where it came from (pick and place): the primary object is the secondary too.
      if (!out.objects.count(Role::secondary) && r.values.back() == Rel::T) {
        out.objects[Role::secondary] = o;
        out.notes.push_back(o + " is the secondary object too: main comes back to touch it");
      }
    } else if (!out.objects.count(Role::secondary) && r.values.back() == Rel::T &&
               changes(r.values, Rel::N, Rel::T)) {
      out.objects[Role::secondary] = o;
      out.notes.push_back(o + " is the secondary object: main goes from N to T with it");
    } else if (!out.objects.count(Role::main_support) && constant_t(r.values)) {
      out.objects[Role::main_support] = o;
      out.notes.push_back(o + " is the main support: it touches main throughout");
    }
  }
  // A support constantly touches its object and lies below it.
  auto support_of = [&](Role object, Role support) {
    auto it = out.objects.find(object);
    if (it == out.objects.end()) return;
    const std::string& o = it->second;
    for (const auto& r : relations) {
      if (!involves(r, o) || !constant_t(r.values)) continue;
      const std::string& s = other(r, o);
      if (s == main || s == manipulator || s == tool) continue;
      auto hs = heights.find(s), ho = heights.find(o);
      if (hs == heights.end() || ho == heights.end()) {
        out.notes.push_back(s + " constantly touches " + o + ", but without heights it is unknown "
                            "which one supports the other");
        continue;
      }
      if (hs->second < ho->second) {
        out.objects[support] = s;
        out.notes.push_back(s + " is the " + std::string(role_name(support)) + ": it constantly "
                            "touches " + o + " from below");
        return;
      }
    }
  };
  support_of(Role::primary, Role::primary_support);
  support_of(Role::secondary, Role::secondary_support);
  return out;
}

}  // namespace lam
