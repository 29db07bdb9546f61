#pragma once
// What a trace sample says of the scene (docs/output.md, trace.csv): every object as perceived,
// and the relation of every object pair, the hand included — the action's own rows as the
// relation monitor detects them, the other pairs from vision.

#include <vector>

#include "lam/core/perception.hpp"
#include "lam/core/trace.hpp"
#include "relation_monitor.hpp"

namespace lam::run {

void record_scene(TraceSample& sample, const std::vector<PerceivedObject>& now, const Perception& perception,
                  const RelationMonitor& monitor);

}  // namespace lam::run
