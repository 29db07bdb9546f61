// shortest_plan (planner.hpp): A* over touching relations with the states as bit sets.

#include <algorithm>
#include <cstdint>
#include <functional>
#include <map>
#include <queue>
#include <unordered_map>

#include "lam/core/planner.hpp"

namespace lam {

namespace {

using Bits = std::vector<std::uint64_t>;

struct BitsHash {
  std::size_t operator()(const Bits& b) const {
    std::size_t h = 1469598103934665603ull;
    for (std::uint64_t w : b) h = (h ^ w) * 1099511628211ull;
    return h;
  }
};

/// The unordered object pairs, numbered.
class Pairs {
 public:
  explicit Pairs(const PlanningProblem& p) {
    names_ = p.objects;
    if (std::find(names_.begin(), names_.end(), p.hand) == names_.end()) names_.push_back(p.hand);
    for (std::size_t i = 0; i < names_.size(); ++i) index_[names_[i]] = static_cast<int>(i);
    words_ = (names_.size() * names_.size() / 2 + 63) / 64 + 1;
  }
  std::size_t words() const { return words_; }
  /// The pair's number, or -1 when either is no object of the problem.
  int of(const std::string& a, const std::string& b) const {
    const auto ia = index_.find(a), ib = index_.find(b);
    if (ia == index_.end() || ib == index_.end() || a == b) return -1;
    const int i = std::min(ia->second, ib->second), j = std::max(ia->second, ib->second);
    return j * (j - 1) / 2 + i;
  }
  Bits bits(const RelationalState& s) const {
    Bits out(words_, 0);
    for (const auto& [a, b] : s.pairs())
      if (const int k = of(a, b); k >= 0) set(out, k, true);
    return out;
  }
  static bool test(const Bits& b, int k) { return (b[k / 64] >> (k % 64)) & 1u; }
  static void set(Bits& b, int k, bool on) {
    if (on)
      b[k / 64] |= std::uint64_t{1} << (k % 64);
    else
      b[k / 64] &= ~(std::uint64_t{1} << (k % 64));
  }

 private:
  std::vector<std::string> names_;
  std::unordered_map<std::string, int> index_;
  std::size_t words_ = 1;
};

/// A grounded step as the pairs it needs touching and apart, and those it sets.
struct CompiledStep {
  PlanStep step;
  std::vector<int> touching, apart, add, remove;
};

/// The literal's objects for a step: its parameters' objects, the hand for the manipulator, a
/// name of no object for a role the step does not bind.
std::string object_of(const std::string& role, const PlanStep& step, const std::string& hand) {
  if (role == "manipulator") return hand;
  for (const auto& [r, o] : step.bindings)
    if (r == role) return o;
  return {};
}

std::optional<CompiledStep> compile(const PlanningProblem& p, const Pairs& pairs, const PlannerAction& a, PlanStep step) {
  CompiledStep c{std::move(step), {}, {}, {}, {}};
  const auto bound = [&](const std::string& o) {
    return std::any_of(c.step.bindings.begin(), c.step.bindings.end(), [&](const auto& b) { return b.second == o; });
  };
  for (const Literal& l : a.preconditions) {
    if (l.a == kOtherObject || l.b == kOtherObject) {
      const std::string of = object_of(l.a == kOtherObject ? l.b : l.a, c.step, p.hand);
      if (of.empty() || !p.movable(of)) continue;  // nothing to say of a fixed object
      for (const std::string& o : p.objects)
        if (p.movable(o) && !bound(o) && o != of)
          if (const int k = pairs.of(o, of); k >= 0) (l.touching ? c.touching : c.apart).push_back(k);
      continue;
    }
    const int k = pairs.of(object_of(l.a, c.step, p.hand), object_of(l.b, c.step, p.hand));
    if (k < 0) {
      if (l.touching) return std::nullopt;  // an object that is not there never touches
      continue;
    }
    (l.touching ? c.touching : c.apart).push_back(k);
  }
  for (const Literal& l : a.effects)
    if (const int k = pairs.of(object_of(l.a, c.step, p.hand), object_of(l.b, c.step, p.hand)); k >= 0)
      (l.touching ? c.add : c.remove).push_back(k);
  return c;
}

/// The smallest number of vertices that touch every edge, exactly: a leaf's neighbour is in some
/// smallest cover; otherwise the busiest vertex is in it, or all its neighbours are.
int vertex_cover(std::vector<std::pair<int, int>> edges) {
  const auto without = [](std::vector<std::pair<int, int>> e, const std::vector<int>& vertices) {
    std::erase_if(e, [&](const auto& x) {
      return std::find(vertices.begin(), vertices.end(), x.first) != vertices.end() ||
             std::find(vertices.begin(), vertices.end(), x.second) != vertices.end();
    });
    return e;
  };
  int taken = 0;
  for (;;) {
    if (edges.empty()) return taken;
    std::map<int, int> degree;
    for (const auto& [a, b] : edges) ++degree[a], ++degree[b];
    const auto leaf = std::find_if(edges.begin(), edges.end(), [&](const auto& e) { return degree[e.first] == 1 || degree[e.second] == 1; });
    if (leaf == edges.end()) {
      const int v = std::max_element(degree.begin(), degree.end(), [](const auto& x, const auto& y) { return x.second < y.second; })->first;
      std::vector<int> neighbours;
      for (const auto& [a, b] : edges)
        if (a == v || b == v) neighbours.push_back(a == v ? b : a);
      return taken + std::min(1 + vertex_cover(without(edges, {v})),
                              static_cast<int>(neighbours.size()) + vertex_cover(without(edges, neighbours)));
    }
    const int v = degree[leaf->first] == 1 ? leaf->second : leaf->first;
    edges = without(std::move(edges), {v});
    ++taken;
  }
}

/// The most goal pairs one step of the action can change need this many vertices to cover:
/// the cover of the pairs its effects change, over its roles (an effect its preconditions
/// already ask for changes nothing; those with the hand count only when the goal names it).
int action_cover(const PlannerAction& a, bool with_hand) {
  std::map<std::string, int> id;
  std::vector<std::pair<int, int>> edges;
  for (const Literal& l : a.effects) {
    if (!with_hand && (l.a == "manipulator" || l.b == "manipulator")) continue;
    if (has_literal(a.preconditions, l)) continue;  // it changes nothing
    const int x = id.try_emplace(l.a, static_cast<int>(id.size())).first->second;
    const int y = id.try_emplace(l.b, static_cast<int>(id.size())).first->second;
    edges.emplace_back(x, y);
  }
  return vertex_cover(std::move(edges));
}

struct Node {
  Bits state;
  int g = 0;
  int parent = -1;
  int step = -1;  ///< into the compiled steps
};

}  // namespace

std::optional<std::vector<PlanStep>> shortest_plan(const PlanningProblem& p, int max_length, SearchStats* stats) {
  const Pairs pairs(p);
  // Every grounded step, bucketed by the first pair it needs touching, so that a state looks
  // only at the steps whose first such pair it has.
  std::vector<CompiledStep> steps;
  for (const PlannerAction& a : p.actions)
    for (PlanStep& s : groundings(p, a))
      if (auto c = compile(p, pairs, a, std::move(s))) steps.push_back(std::move(*c));
  std::unordered_map<int, std::vector<int>> by_pair;
  std::vector<int> unconditional;
  for (std::size_t i = 0; i < steps.size(); ++i)
    (steps[i].touching.empty() ? unconditional : by_pair[steps[i].touching.front()]).push_back(static_cast<int>(i));
  if (stats) stats->steps = steps.size();

  struct Goal {
    int pair;
    bool touching;
    std::pair<int, int> objects;  ///< the pair's two objects, by their numbers
  };
  std::vector<Goal> goal;
  bool goal_names_hand = false;
  for (const Literal& l : p.goal) {
    goal_names_hand = goal_names_hand || l.a == p.hand || l.b == p.hand;
    const int k = pairs.of(l.a, l.b);
    if (k < 0) {
      if (l.touching) return std::nullopt;
      continue;
    }
    int j = 1;  // k = j (j - 1) / 2 + i with i < j
    while ((j + 1) * j / 2 <= k) ++j;
    goal.push_back({k, l.touching, {k - j * (j - 1) / 2, j}});
  }
  int per_step = 1;
  for (const PlannerAction& a : p.actions) per_step = std::max(per_step, action_cover(a, goal_names_hand));
  // h: the goal pairs still wrong, as edges between their objects, take a vertex cover of them;
  // one step covers at most per_step of its vertices. Admissible, so A* stays optimal.
  const auto heuristic = [&](const Bits& s) {
    std::vector<std::pair<int, int>> wrong;
    for (const Goal& g : goal)
      if (Pairs::test(s, g.pair) != g.touching) wrong.push_back(g.objects);
    const int cover = vertex_cover(std::move(wrong));
    return (cover + per_step - 1) / per_step;
  };
  std::vector<std::pair<Bits, Bits>> failed;
  for (const auto& [from, to] : p.failed) failed.emplace_back(pairs.bits(from), pairs.bits(to));

  std::vector<Node> nodes{{pairs.bits(p.initial), 0, -1, -1}};
  std::unordered_map<Bits, int, BitsHash> best_g{{nodes[0].state, 0}};
  // Lowest f first; then the deepest; then the first made (the problem's order).
  using Entry = std::tuple<int, int, int>;  // f, -g, node
  std::priority_queue<Entry, std::vector<Entry>, std::greater<>> open;
  open.emplace(heuristic(nodes[0].state), 0, 0);
  while (!open.empty()) {
    const auto [f, minus_g, id] = open.top();
    open.pop();
    const Node node = nodes[id];
    if (best_g.at(node.state) < node.g) continue;  // reached more cheaply since
    if (std::all_of(goal.begin(), goal.end(), [&](const Goal& g) { return Pairs::test(node.state, g.pair) == g.touching; })) {
      std::vector<PlanStep> plan;
      for (int n = id; nodes[n].parent >= 0; n = nodes[n].parent) plan.push_back(steps[nodes[n].step].step);
      std::reverse(plan.begin(), plan.end());
      return plan;
    }
    if (node.g >= max_length) continue;
    if (stats) ++stats->expanded;
    const auto try_step = [&](int k) {
      const CompiledStep& c = steps[k];
      for (int t : c.touching)
        if (!Pairs::test(node.state, t)) return;
      for (int t : c.apart)
        if (Pairs::test(node.state, t)) return;
      Bits next = node.state;
      for (int t : c.add) Pairs::set(next, t, true);
      for (int t : c.remove) Pairs::set(next, t, false);
      if (std::find(failed.begin(), failed.end(), std::pair{node.state, next}) != failed.end()) return;
      if (stats) ++stats->generated;
      const int g = node.g + 1;
      const auto seen = best_g.find(next);
      if (seen != best_g.end() && seen->second <= g) return;
      const int h = heuristic(next);
      if (g + h > max_length) return;
      best_g[next] = g;
      nodes.push_back({std::move(next), g, id, k});
      open.emplace(g + h, -g, static_cast<int>(nodes.size()) - 1);
    };
    for (int k : unconditional) try_step(k);
    // The bucket of each pair the state has, in the order of the steps (the problem's order).
    std::vector<int> candidates;
    for (std::size_t w = 0; w < node.state.size(); ++w)
      for (std::uint64_t bits = node.state[w]; bits; bits &= bits - 1) {
        const int pair = static_cast<int>(w * 64 + static_cast<std::size_t>(__builtin_ctzll(bits)));
        if (const auto it = by_pair.find(pair); it != by_pair.end()) candidates.insert(candidates.end(), it->second.begin(), it->second.end());
      }
    std::sort(candidates.begin(), candidates.end());
    for (int k : candidates) try_step(k);
  }
  return std::nullopt;
}

}  // namespace lam
