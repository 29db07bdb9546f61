#include "relation_monitor.hpp"

namespace lam::run {

double point_distance(const Eigen::Vector3d& p, const PerceivedObject& o) {
  return ((p - o.position).cwiseAbs() - o.extent).cwiseMax(0.0).norm();
}

const PerceivedObject* find(const std::vector<PerceivedObject>& picture, const std::string& name) {
  for (const PerceivedObject& o : picture) {
    if (o.name == name) return &o;
  }
  return nullptr;
}

RelationMonitor::RelationMonitor(const ActionDef& action, const std::map<Role, std::string>& objects,
                                 const RuleThresholds& thresholds)
    : d_(thresholds) {
  auto object_of = [&](Role role) {
    if (role == Role::manipulator) return std::string(kHand);
    auto it = objects.find(role);
    return it == objects.end() ? std::string() : it->second;
  };
  for (const SecRow& r : action.sec.rows()) rows_.push_back({r.pair, object_of(r.pair.a), object_of(r.pair.b)});
  for (const Row& r : rows_) {
    std::vector<int> rules;
    for (const Row& o : rows_) {
      const bool same = (o.a == r.a && o.b == r.b) || (o.a == r.b && o.b == r.a);
      const RowRules* own = action.rules_for(o.pair);
      if (same && own) rules.insert(rules.end(), own->rules.begin(), own->rules.end());
    }
    std::vector<int> with_vision = rules;
    with_vision.insert(with_vision.end(), {8, 9});
    pair_rules_.push_back(std::move(rules));
    pair_rules_with_vision_.push_back(std::move(with_vision));
  }
}

void RelationMonitor::from_vision(const std::vector<PerceivedObject>& picture, const Perception& perception,
                                  const Eigen::Vector3d& ee, const std::function<bool()>& grasped) {
  std::vector<Rel> out;
  for (const Row& r : rows_) {
    const PerceivedObject* a = r.a == kHand ? nullptr : find(picture, r.a);
    const PerceivedObject* b = find(picture, r.b);
    if ((!a && r.a != kHand) || !b) {
      out.push_back(Rel::A);
    } else if (r.a == kHand) {
      out.push_back(grasped() && point_distance(ee, *b) < d_.d11 ? Rel::T : Rel::N);
    } else {
      out.push_back(vision_relation(perception.surface_distance(r.a, r.b), d_.d81));
    }
  }
  relations_ = std::move(out);
}

Rel RelationMonitor::hand_relation(const std::string& object) const {
  for (std::size_t i = 0; i < rows_.size(); ++i) {
    if (rows_[i].a == kHand && rows_[i].b == object) return relations_[i];
  }
  return Rel::N;
}

void RelationMonitor::update(const std::vector<PerceivedObject>& now, const Perception& perception,
                             const Eigen::Vector3d& ee, const SensorFlags& flags) {
  auto exists = [&](const std::string& o) { return o == kHand || find(now, o) != nullptr; };
  for (std::size_t i = 0; i < rows_.size(); ++i) {
    const Row& r = rows_[i];
    if (!exists(r.a) || !exists(r.b)) {
      relations_[i] = Rel::A;
      continue;
    }
    if (relations_[i] == Rel::A) relations_[i] = Rel::N;  // it came back
    RelationInput input;
    input.flags = flags;
    const PerceivedObject* a = r.a == kHand ? nullptr : find(now, r.a);
    const PerceivedObject* b = find(now, r.b);
    input.manip_distance_a = a ? point_distance(ee, *a) : 0.0;
    input.manip_distance_b = b ? point_distance(ee, *b) : 1e9;
    if (r.a == kHand) {
      input.object_distance = input.manip_distance_b;  // vision sees the hand as an object too
    } else {
      input.object_distance = perception.surface_distance(r.a, r.b);
      input.manip_a = hand_relation(r.a);
      input.manip_b = hand_relation(r.b);
    }
    const bool by_vision_too = vision_too_ && r.a != kHand && !pair_rules_[i].empty();
    relations_[i] = apply_rules(relations_[i], by_vision_too ? pair_rules_with_vision_[i] : pair_rules_[i], input, d_);
  }
}

}  // namespace lam::run
