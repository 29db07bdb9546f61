#include "fault_scheduler.hpp"

namespace lam::run {

void FaultScheduler::apply_due(int action, int column, double time) {
  for (std::size_t f = 0; f < faults_.size(); ++f) {
    const Fault& fault = faults_[f];
    if (fired_.count(f)) continue;
    const bool due = fault.when.time ? time >= *fault.when.time
                                     : fault.when.action == action && (!fault.when.column || *fault.when.column == column);
    if (!due) continue;
    fired_.insert(f);
    simulation_->apply_fault(fault.operation);
    applied_.push_back({time, action, column, to_string(fault.operation)});
  }
}

}  // namespace lam::run
