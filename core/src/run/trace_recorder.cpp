#include "trace_recorder.hpp"

#include <algorithm>

namespace lam::run {

void record_scene(TraceSample& s, const std::vector<PerceivedObject>& now, const Perception& perception,
                  const RelationMonitor& monitor) {
  for (const PerceivedObject& o : now) s.objects[o.name] = {o.position, o.yaw.value_or(0.0), o.top};
  std::vector<std::string> names;
  for (const auto& [name, o] : s.objects) names.push_back(name);
  for (std::size_t i = 0; i < names.size(); ++i) {
    s.relations[{kHand, names[i]}] = Rel::N;
    for (std::size_t j = i + 1; j < names.size(); ++j)
      s.relations[{names[i], names[j]}] = vision_relation(perception.surface_distance(names[i], names[j]), monitor.thresholds().d81);
  }
  const auto& rows = monitor.rows();
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const auto& [a, b] = std::minmax(rows[i].a, rows[i].b);
    const std::pair<std::string, std::string> key =
        rows[i].a == kHand ? std::pair{std::string(kHand), rows[i].b} : std::pair{a, b};
    if (s.relations.count(key)) s.relations[key] = monitor.relations()[i];
  }
}

}  // namespace lam::run
