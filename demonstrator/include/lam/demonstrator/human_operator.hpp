#pragma once
// A simulated human operator demonstrating an action (docs/learning.md, "lamrun demonstrate";
// thesis 3.1). The operator knows the task — the action's primitives in their order, and where
// each motion is to end, as the primitive itself resolves it — but moves like a person: reaches
// of minimum-jerk submovements with via points, misses corrected, hesitations, tremor, small
// unnecessary motions, a preshape changed now and then, fingers moved at its own pace. What the
// primitive would have done with the arm is never replayed: only its goal is used.
//
// The engine runs the operator's primitives in place of the robot's, and still watches the
// relations: the recording is the run's own trace, and the primitives the operator meant to
// perform, with their columns and times, are the trace's engine columns (the ground truth of
// thesis Figure 3.24).

#include <memory>
#include <random>
#include <string>

#include "lam/core/primitive_runtime.hpp"
#include "lam/core/task_runner.hpp"
#include "lam/demonstrator/operator_model.hpp"

namespace lam::demonstrator {

class HumanOperator {
 public:
  /// `robot_primitives` makes the primitives the operator asks where to go (the standard ones).
  HumanOperator(OperatorModel model, unsigned seed, PrimitiveFactory robot_primitives);
  ~HumanOperator();
  HumanOperator(const HumanOperator&) = delete;
  HumanOperator& operator=(const HumanOperator&) = delete;

  /// The operator's way of performing the primitive of that name; nullptr when the robot's
  /// factory has no such primitive.
  std::shared_ptr<Primitive> primitive(const std::string& name);
  /// As a factory for run_task; it refers to this operator, which must outlive the run.
  PrimitiveFactory factory();

  const OperatorModel& model() const;

  struct State;

 private:
  std::shared_ptr<State> state_;
};

}  // namespace lam::demonstrator
