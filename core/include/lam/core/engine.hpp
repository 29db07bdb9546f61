#pragma once
// The action execution engine (thesis 2.3.2, Figure 2.14; error handling of 4.1).
//
// Each control tick the engine reads the real relations of the action's rows, compares them
// with the SEC and drives the primitives:
//   - the relations reach the next column: the running primitive ends at once, on to that column;
//   - a relation takes a value that neither the current nor the next column allows, or a constant
//     relation changes: Error;
//   - a primitive finishes and nothing changed: the next primitive; none left: Error.
// Once the last column is reached the engine keeps observing for a settling time while the step
// that reached it runs on (the hand opening further, the arm moving away): a relation between
// objects that falls back meanwhile (a released object rolling off) fails the action, since its
// end state did not hold; the hand's own relations may change as it lets go.
// Error stops everything, opens the hand unless it still holds what it should, retracts, asks for
// a new perception and goes to EvaluateRelations, which resumes from the last column the relations
// match or fails. A primitive's failure that no recovery can mend (a target out of reach) fails
// the action at once. Recoveries are bounded; every failure names the action, the column, the
// relation and the expected and observed values.
//
// The engine decides; an ExecutionWorld carries out (a backend with its primitives, drivers and
// perception, or a test double).

#include <optional>
#include <string>
#include <vector>

#include "lam/core/action.hpp"
#include "lam/core/primitive_runtime.hpp"
#include "lam/core/sec_extraction.hpp"

namespace lam {

enum class EngineState {
  Initialize,
  CheckInitialRelations,
  GoToNextColumn,
  SelectPrimitive,
  ExecutePrimitive,
  Settle,
  Error,
  EvaluateRelations,
  Failure,
  Success,
};

std::string_view engine_state_name(EngineState state);

/// The world an action runs in, as the engine sees it.
class ExecutionWorld {
 public:
  virtual ~ExecutionWorld() = default;
  /// The detected relation of every SEC row of the action, in row order.
  virtual std::vector<Rel> relations() = 0;
  virtual void start_primitive(const PrimitiveCall& call) = 0;
  /// Advances the running primitive by dt.
  virtual PrimitiveStatus tick_primitive(double dt) = 0;
  /// Ends the running primitive now (its relations were reached, or an error stops it).
  virtual void stop_primitive() = 0;
  /// Why the running primitive may not be cut short by the next column's relations (see
  /// Primitive::unfinished); nothing when it may.
  virtual std::optional<std::string> primitive_unfinished() const { return std::nullopt; }
  /// Starts the recovery motion of thesis 4.1: open the hand if asked, retract to a safe pose.
  virtual void start_recovery(bool open_hand) = 0;
  /// Advances the recovery motion; true once it is complete.
  virtual bool tick_recovery(double dt) = 0;
  /// Takes a new picture of the scene (perception) before the relations are evaluated again.
  virtual void reperceive() = 0;
  /// The engine now works in this column (1-based): at the start, after each change of column,
  /// and where it resumes after a recovery. Forces exerted for a transition end here.
  virtual void enter_column(int column) { (void)column; }
  /// Advances the world by dt with no primitive running (the robot holds still).
  virtual void idle(double dt) { (void)dt; }
  /// The end state is being watched from now on: relations between objects are judged by vision
  /// as well as by the action's rules (a rule that only detects touching would never see a
  /// released object roll off).
  virtual void start_settling() {}
  /// Why row `row`'s relation is not what a column expects, in words naming the objects (an
  /// object not seen, one that rests on nothing or fell off the table); "" when nothing is known.
  virtual std::string explain(std::size_t row) const {
    (void)row;
    return {};
  }
};

struct EngineConfig {
  int max_retries = 3;  ///< recoveries before the action fails
  double settle_time = 0.5;  ///< s the last column must hold after it is reached
};

/// One recovery: where the error happened, why, and the column execution resumed from.
struct Recovery {
  int column = 0;  ///< 1-based
  std::string cause;
  int resumed_at = 0;  ///< 1-based
};

class ActionExecutor {
 public:
  ActionExecutor(const ActionDef& action, ExecutionWorld& world, EngineConfig config = {});

  /// One control tick of dt seconds. Does nothing once the action succeeded or failed.
  void tick(double dt);
  bool finished() const { return state_ == EngineState::Success || state_ == EngineState::Failure; }

  EngineState state() const { return state_; }
  int current_column() const { return column_ + 1; }  ///< 1-based, as the thesis counts
  /// The primitive being executed, or nullptr.
  const PrimitiveCall* current_primitive() const;
  int retries() const { return static_cast<int>(recoveries_.size()); }
  const std::vector<Recovery>& recoveries() const { return recoveries_; }
  const std::string& failure_reason() const { return failure_; }
  /// Every tick's relations, for extracting the SEC the run produced.
  /// The relations as monitored, one sample a tick, of the pass that succeeded (or the last one).
  const RelationSeries& observed() const { return observed_; }

 private:
  void observe(const std::vector<Rel>& u);
  bool matches_column(const std::vector<Rel>& u, std::size_t column) const;
  std::optional<std::string> unexpected_change(const std::vector<Rel>& u) const;
  std::string mismatch(const std::vector<Rel>& u, std::size_t column) const;
  void fail(std::string reason);
  void error(std::string cause);

  const ActionDef& action_;
  ExecutionWorld& world_;
  EngineConfig config_;
  EngineState state_ = EngineState::Initialize;
  std::size_t column_ = 0;     // 0-based current column
  std::size_t primitive_ = 0;  // index in the current step
  bool primitive_running_ = false;
  std::string pending_cause_;
  int error_column_ = 0;
  double settle_left_ = 0;  // s of settling still to observe
  std::size_t settle_step_ = 0;  // the step whose primitives go on while settling
  std::vector<Recovery> recoveries_;
  std::string failure_;
  RelationSeries observed_;
  /// Per column, where in observed_ the action first reached it (npos: not yet): a recovery that
  /// resumes at a column drops what was observed since, so the extracted SEC is that of the pass
  /// that succeeded.
  std::vector<std::size_t> column_entered_;
};

}  // namespace lam
