#include "lam/core/rules.hpp"

#include <algorithm>

namespace lam {

namespace {

/// For rules 5–7 O_i is the object the hand holds, O_j the other one.
struct Held {
  bool any = false;
  double manip_to_other = 1e9;
};
Held held(const RelationInput& in) {
  if (in.manip_a == Rel::T) return {true, in.manip_distance_b};
  if (in.manip_b == Rel::T) return {true, in.manip_distance_a};
  return {};
}

bool fires(int rule, const RelationInput& in, const RuleThresholds& d) {
  const SensorFlags& f = in.flags;
  const Held h = held(in);
  switch (rule) {
    case 1: return in.manip_distance_b < d.d11 && f.grasped;
    case 2: return in.manip_distance_b < d.d21 && f.contact_z;
    case 3: return !f.grasped;
    case 4: return !f.contact_z;
    case 5: return in.object_distance < d.d51 && h.any && h.manip_to_other < d.d52 && f.contact_z && f.grasped;
    case 6: return in.object_distance < d.d61 && h.any && h.manip_to_other < d.d62 && f.grasped;
    case 7: return in.object_distance > d.d71 && h.any && h.manip_to_other > d.d72 && f.grasped;
    case 8: return in.object_distance < d.d81;
    case 9: return in.object_distance > d.d91;
    default: return false;
  }
}

/// Rules 1, 2, 5, 6, 8 detect N→T; 3, 4, 7, 9 detect T→N.
bool makes_touching(int rule) { return rule == 1 || rule == 2 || rule == 5 || rule == 6 || rule == 8; }

}  // namespace

Rel vision_relation(double object_distance, double threshold) {
  return object_distance < threshold ? Rel::T : Rel::N;
}

Rel apply_rules(Rel current, std::span<const int> rules, const RelationInput& in, const RuleThresholds& d) {
  if (current == Rel::A || current == Rel::Any) return current;
  static constexpr std::array kVision{8, 9};
  const std::span<const int> used = rules.empty() ? std::span<const int>(kVision) : rules;
  for (int rule : used) {
    if (makes_touching(rule) == (current == Rel::N) && fires(rule, in, d))
      return current == Rel::N ? Rel::T : Rel::N;
  }
  return current;
}

}  // namespace lam
