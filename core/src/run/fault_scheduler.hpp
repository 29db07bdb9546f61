#pragma once
// A task's faults (thesis chapter 4's disturbances; docs/dsl.md): each fires once, the first time
// it is due — at its simulated time, or when the engine works in its column of its invocation —
// through the world's simulation control.

#include <set>
#include <vector>

#include "lam/core/simulation_control.hpp"
#include "lam/core/task.hpp"
#include "lam/core/task_runner.hpp"

namespace lam::run {

class FaultScheduler {
 public:
  /// `simulation` may be null only when there are no faults.
  FaultScheduler(const std::vector<Fault>& faults, SimulationControl* simulation) : faults_(faults), simulation_(simulation) {}

  /// Applies the faults due while the engine works in `column` of invocation `action` (1-based;
  /// 0: only the timed faults) at simulated `time`.
  void apply_due(int action, int column, double time);
  /// The faults applied so far, in order.
  const std::vector<AppliedFault>& applied() const { return applied_; }

 private:
  const std::vector<Fault>& faults_;
  SimulationControl* simulation_;
  std::set<std::size_t> fired_;
  std::vector<AppliedFault> applied_;
};

}  // namespace lam::run
