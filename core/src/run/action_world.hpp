#pragma once
// One invocation running on a backend, as the execution engine sees it (thesis 2.3.2): it starts,
// ticks and stops primitives on the action's context, moves the arm through a recovery, takes new
// pictures, and after every tick has the relation monitor detect the relations and the trace
// record a sample when one is due. It uses only the robot's hardware and perception.

#include <map>
#include <memory>
#include <optional>
#include <string>

#include "action_context.hpp"
#include "lam/core/action_record.hpp"
#include "lam/core/engine.hpp"
#include "lam/core/task_runner.hpp"
#include "recovery_motion.hpp"
#include "relation_monitor.hpp"

namespace lam::run {

class ActionWorld : public ExecutionWorld {
 public:
  /// `next_sample`: when the trace takes its next sample, shared by the task's invocations.
  ActionWorld(Bindings bindings, Backend& backend, const PrimitiveFactory& primitives, const SensorSet& sensors,
              const RunSettings& settings, Trace* trace, int index, double& next_sample);

  // ExecutionWorld
  std::vector<Rel> relations() override { return monitor_.relations(); }
  void start_primitive(const PrimitiveCall& call) override;
  PrimitiveStatus tick_primitive(double dt) override;
  void stop_primitive() override;
  std::optional<std::string> primitive_unfinished() const override;
  void start_recovery(bool open_hand) override;
  bool tick_recovery(double dt) override;
  void reperceive() override;
  void enter_column(int column) override;
  void idle(double dt) override { advance(dt); }
  void start_settling() override { monitor_.also_by_vision(true); }
  std::string explain(std::size_t row) const override;

  /// What the arm is doing: the running primitive, "(recovery)", "(retract)", or nothing.
  const std::string& primitive_name() const { return primitive_name_; }
  /// One more trace sample, from a new picture, and the scene as the action ends.
  void sample();
  /// What the action did so far, column by column (its action data table's stuff).
  const ActionRecord& action_record() const { return action_record_; }
  /// The hand rises straight up by `height` over `duration` (thesis 2.1.1: "then it retracts and
  /// the action ends"): between two actions of a task, so that the next one does not start among
  /// the objects the last one left, nor preshape the hand around what it just let go. It rises
  /// at least `clearance` above the tallest object, so that the next action's first move, which
  /// sets off from here, passes over a bottle standing near.
  void retract(double height, double clearance, double duration);

 private:
  std::shared_ptr<Primitive> primitive(const std::string& name);
  bool contact_z() const { return sensors_.contact_z->read(backend_.arm(), backend_.hand()); }
  /// One control tick of the world: step, picture, relations, maybe a trace sample.
  void advance(double dt);
  void record(const std::vector<PerceivedObject>& now);
  ColumnEntry snapshot(int column) const;
  /// Closes the primitive the record has open, if any, with how it ended.
  void finish_primitive(const char* ended);

  ActionContext context_;
  Backend& backend_;
  const PrimitiveFactory& primitives_;
  const SensorSet& sensors_;
  const RunSettings& settings_;
  Trace* trace_;
  int index_;
  double& next_sample_;
  RelationMonitor monitor_;
  RecoveryMotion recovery_;
  std::map<std::string, std::shared_ptr<Primitive>> cache_;
  std::shared_ptr<Primitive> running_;
  std::string primitive_name_;
  std::string primitive_target_;  ///< the running primitive's target argument, if it has one
  int primitive_number_ = 0;      ///< primitives started so far in this action
  Eigen::Quaterniond start_orientation_ = Eigen::Quaterniond::Identity();  ///< the hand's, as the action began
  int column_ = 1;
  ActionRecord action_record_;
};

}  // namespace lam::run
