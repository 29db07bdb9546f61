#include "lam/core/engine.hpp"

#include <functional>
#include <map>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "fixtures.hpp"

namespace lam {
namespace {

using ::testing::HasSubstr;
using test::rels;

/// A world that plays a script: each primitive takes a number of ticks, and when it finishes (or
/// at a given tick) the relations change as the script says. Recovery takes a few ticks and may
/// rearrange the scene, as a person moving objects would.
class ScriptedWorld : public ExecutionWorld {
 public:
  explicit ScriptedWorld(std::vector<Rel> initial) : relations_(std::move(initial)) {}

  /// When the n-th started primitive (0-based) has run `ticks` ticks, set the relations.
  void on_primitive(int n, int ticks, std::vector<Rel> after) { script_[n] = {ticks, std::move(after)}; }
  /// At the given world tick, set the relations (a fault: someone moves an object).
  void at_tick(int tick, std::vector<Rel> after) { faults_[tick] = std::move(after); }
  /// What the new perception shows after the k-th recovery.
  void after_recovery(int k, std::vector<Rel> scene) { reperceived_[k] = std::move(scene); }

  std::vector<Rel> relations() override { return relations_; }
  void start_primitive(const PrimitiveCall& call) override {
    started.push_back(call.name);
    running_ = static_cast<int>(started.size()) - 1;
    ticks_ = 0;
  }
  PrimitiveStatus tick_primitive(double) override {
    ++tick_;
    if (auto f = faults_.find(tick_); f != faults_.end()) relations_ = f->second;
    ++ticks_;
    auto it = script_.find(running_);
    const int duration = it == script_.end() ? 3 : it->second.first;
    if (ticks_ < duration) return PrimitiveStatus::running();
    if (it != script_.end()) relations_ = it->second.second;
    return PrimitiveStatus::done();
  }
  void stop_primitive() override { ++stops; }
  void idle(double) override {
    ++tick_;
    if (auto f = faults_.find(tick_); f != faults_.end()) relations_ = f->second;
  }
  void start_recovery(bool open_hand) override {
    hand_opened.push_back(open_hand);
    recovery_ticks_ = 0;
  }
  bool tick_recovery(double) override { return ++recovery_ticks_ >= 5; }
  void reperceive() override {
    if (auto it = reperceived_.find(reperceptions++); it != reperceived_.end()) relations_ = it->second;
  }

  std::vector<std::string> started;
  std::vector<bool> hand_opened;
  int stops = 0;
  int reperceptions = 0;

 private:
  std::vector<Rel> relations_;
  std::map<int, std::pair<int, std::vector<Rel>>> script_;
  std::map<int, std::vector<Rel>> faults_, reperceived_;
  int running_ = -1, ticks_ = 0, tick_ = 0, recovery_ticks_ = 0;
};

/// A world whose second primitive cannot be done at all (its target is out of reach).
class ImpossibleWorld : public ScriptedWorld {
 public:
  using ScriptedWorld::ScriptedWorld;
  PrimitiveStatus tick_primitive(double dt) override {
    if (started.size() == 2) return PrimitiveStatus::impossible("out of reach");
    return ScriptedWorld::tick_primitive(dt);
  }
};

// Put on top's rows: R1 manip-main, R2, R3 (don't care), R4 main-secondary, R5 main-primary,
// R6 primary-secondary, R8 main-secondary_support (= R5).
const std::vector<Rel> kColumn1 = rels("N NN N T T T");
const std::vector<Rel> kColumn2 = rels("T NN N T T T");
const std::vector<Rel> kColumn3 = rels("T NN N N T N");
const std::vector<Rel> kColumn4 = rels("T NN T N T N");
const std::vector<Rel> kColumn5 = rels("N NN T N T N");

/// The nominal put on top: grasp (the third primitive of column 1), lift, place, release.
void script_nominal(ScriptedWorld& w, int first = 0) {
  w.on_primitive(first + 2, 3, kColumn2);
  w.on_primitive(first + 3, 3, kColumn3);
  w.on_primitive(first + 4, 3, kColumn4);
  w.on_primitive(first + 5, 3, kColumn5);
}

void run(ActionExecutor& e, int max_ticks = 1000) {
  for (int k = 0; k < max_ticks && !e.finished(); ++k) e.tick(0.001);
}

TEST(Engine, ANominalRunSucceedsAndProducesTheDefinedSec) {
  const ActionDef a = test::put_on_top();
  ScriptedWorld w(kColumn1);
  script_nominal(w);
  ActionExecutor e(a, w);
  EXPECT_EQ(e.state(), EngineState::Initialize);
  run(e);
  EXPECT_EQ(e.state(), EngineState::Success);
  EXPECT_EQ(e.current_column(), 5);
  EXPECT_EQ(e.retries(), 0);
  // The last step's arm_move away runs while the end state settles.
  EXPECT_EQ(w.started, (std::vector<std::string>{"hand_preshape", "arm_move", "hand_grasp", "arm_move", "arm_move",
                                                 "hand_release", "arm_move"}));
  EXPECT_TRUE(compare_sec(a.sec, extract_sec(e.observed())).equal);
}

TEST(Engine, ReachingTheNextColumnEndsTheRunningPrimitiveAtOnce) {
  const ActionDef a = test::put_on_top();
  ScriptedWorld w(kColumn1);
  script_nominal(w);
  w.on_primitive(3, 3, kColumn3);  // the lift reaches column 3 as it ends…
  w.on_primitive(4, 2, kColumn4);  // …and the move to secondary reaches column 4 after 2 of 3 ticks
  ActionExecutor e(a, w, EngineConfig{3, 0.0});
  run(e);
  ASSERT_EQ(e.state(), EngineState::Success);
  // Each reached column stopped the primitive that reached it, and without settling the last
  // step's arm_move away never starts.
  EXPECT_EQ(w.started.back(), "hand_release");
  EXPECT_EQ(w.stops, 4);
}

TEST(Engine, TheEndStateMustHoldWhileTheSceneSettles) {
  const ActionDef a = test::put_on_top();
  ScriptedWorld w(kColumn1);
  script_nominal(w);
  // Released, the object rolls off the box: main stops touching secondary 10 ticks later.
  w.on_primitive(5, 3, kColumn5);
  ActionExecutor settled(a, w);
  run(settled);
  ASSERT_EQ(settled.state(), EngineState::Success);

  ScriptedWorld rolling(kColumn1);
  script_nominal(rolling);
  rolling.at_tick(12 + 10, rels("N NN N N T N"));
  ActionExecutor e(a, rolling);
  run(e);
  EXPECT_EQ(e.state(), EngineState::Failure);
  EXPECT_THAT(e.failure_reason(), HasSubstr("the end state did not hold"));
  EXPECT_THAT(e.failure_reason(), HasSubstr("relation 'main, secondary' became N (column 5 expects T)"));
}

TEST(Engine, TheHandMayLetGoWhileTheSceneSettles) {
  const ActionDef a = test::put_on_top();
  ScriptedWorld w(kColumn1);
  script_nominal(w);
  w.at_tick(12 + 10, rels("T NN T N T N"));  // a fingertip brushes the released object
  ActionExecutor e(a, w);
  run(e);
  EXPECT_EQ(e.state(), EngineState::Success);
  EXPECT_TRUE(compare_sec(a.sec, extract_sec(e.observed())).equal);
}

TEST(Engine, AnImpossiblePrimitiveFailsTheActionWithoutRetries) {
  const ActionDef a = test::put_on_top();
  ImpossibleWorld w(kColumn1);
  ActionExecutor e(a, w);
  run(e);
  EXPECT_EQ(e.state(), EngineState::Failure);
  EXPECT_EQ(e.retries(), 0);
  EXPECT_THAT(e.failure_reason(), HasSubstr("column 1: out of reach (not retried"));
}

TEST(Engine, WithoutASettlingTimeTheLastColumnIsASuccessAtOnce) {
  const ActionDef a = test::put_on_top();
  ScriptedWorld rolling(kColumn1);
  script_nominal(rolling);
  rolling.at_tick(12 + 10, rels("N NN N N T N"));
  ActionExecutor e(a, rolling, EngineConfig{3, 0.0});
  run(e);
  EXPECT_EQ(e.state(), EngineState::Success);
}

TEST(Engine, TheActionDoesNotStartWhenTheSceneDoesNotMatchTheFirstColumn) {
  const ActionDef a = test::put_on_top();
  ScriptedWorld w(rels("N NN T T T T"));  // main already touches secondary
  ActionExecutor e(a, w);
  run(e);
  EXPECT_EQ(e.state(), EngineState::Failure);
  EXPECT_THAT(e.failure_reason(), HasSubstr("action put_on_top: the scene does not match the first column: "
                                            "relation 'main, secondary' is T, column 1 expects N"));
  EXPECT_TRUE(w.started.empty());
}

TEST(Engine, AMissedGraspIsRecoveredByRetryingFromColumn1) {
  // Figure 4.1: the apple is moved while the hand approaches; the grasp closes on nothing.
  const ActionDef a = test::put_on_top();
  ScriptedWorld w(kColumn1);
  script_nominal(w, 3);  // the first three primitives change nothing; the retry works
  w.after_recovery(0, kColumn1);
  ActionExecutor e(a, w);
  run(e);
  ASSERT_EQ(e.state(), EngineState::Success) << e.failure_reason();
  ASSERT_EQ(e.retries(), 1);
  EXPECT_EQ(e.recoveries()[0].column, 1);
  EXPECT_EQ(e.recoveries()[0].resumed_at, 1);
  EXPECT_THAT(e.recoveries()[0].cause, HasSubstr("the primitives of column 1 ended before the relations reached "
                                                 "column 2: relation 'manipulator, main' is N, column 2 expects T"));
  EXPECT_EQ(w.hand_opened, (std::vector<bool>{true}));  // the hand holds nothing: open it
  EXPECT_EQ(w.reperceptions, 1);
}

TEST(Engine, AFailureAfterRecoveriesNamesTheFirstTrysCauseWhenItDiffers) {
  // The first try's cause is often the one that says why (a blade that never met the board); the
  // last may be what the retries did (the knife sawn loose). The reason gives both.
  const ActionDef a = test::put_on_top();
  ScriptedWorld w(kColumn1);  // the first try's three primitives change nothing: the grasp missed
  w.after_recovery(0, kColumn1);
  w.on_primitive(5, 3, kColumn2);  // the second try grasps…
  w.on_primitive(6, 3, kColumn1);  // …and loses the apple as it lifts
  ActionExecutor e(a, w, EngineConfig{1, 0.5});
  run(e);
  ASSERT_EQ(e.state(), EngineState::Failure);
  EXPECT_THAT(e.failure_reason(), HasSubstr("relation 'manipulator, main' changed to N in column 2"));
  EXPECT_THAT(e.failure_reason(), HasSubstr("(after 1 recoveries; the first try failed: the primitives of column 1 "
                                            "ended before the relations reached column 2"));
}

TEST(Engine, AFailureAfterRecoveriesWithTheSameCauseEachTimeSaysItOnce) {
  const ActionDef a = test::put_on_top();
  ScriptedWorld w(kColumn1);  // no primitive changes anything: the grasp misses on every try
  w.after_recovery(0, kColumn1);
  ActionExecutor e(a, w, EngineConfig{1, 0.5});
  run(e);
  ASSERT_EQ(e.state(), EngineState::Failure);
  EXPECT_THAT(e.failure_reason(), ::testing::EndsWith("column 2 expects T (after 1 recoveries)"));
}

TEST(Engine, AnObjectTakenFromTheHandIsAnErrorAndIsRecovered) {
  // Figure 4.4: after the grasp the apple is taken out of the hand.
  const ActionDef a = test::put_on_top();
  ScriptedWorld w(kColumn1);
  w.on_primitive(2, 3, kColumn2);
  w.on_primitive(3, 50, kColumn3);  // the lift is slow…
  w.at_tick(30, kColumn1);          // …and someone takes the apple out of the hand meanwhile
  w.after_recovery(0, kColumn1);
  script_nominal(w, 4);
  ActionExecutor e(a, w);
  run(e);
  ASSERT_EQ(e.state(), EngineState::Success) << e.failure_reason();
  ASSERT_EQ(e.retries(), 1);
  EXPECT_EQ(e.recoveries()[0].column, 2);
  EXPECT_EQ(e.recoveries()[0].resumed_at, 1);
  EXPECT_THAT(e.recoveries()[0].cause, HasSubstr("relation 'manipulator, main' changed to N in column 2"));
  EXPECT_EQ(w.hand_opened, (std::vector<bool>{true}));
}

TEST(Engine, AMovedTargetIsRecoveredWithoutLettingGo) {
  // Figure 4.2: the board is moved away just before the apple is placed; the hand keeps it.
  const ActionDef a = test::put_on_top();
  ScriptedWorld w(kColumn1);
  w.on_primitive(2, 3, kColumn2);
  w.on_primitive(3, 3, kColumn3);
  w.on_primitive(4, 3, kColumn3);  // placing finds no board: nothing changes
  w.after_recovery(0, kColumn3);   // new perception: still holding the apple in the air
  w.on_primitive(5, 3, kColumn4);  // the retried placement works
  w.on_primitive(6, 3, kColumn5);
  ActionExecutor e(a, w);
  run(e);
  ASSERT_EQ(e.state(), EngineState::Success) << e.failure_reason();
  ASSERT_EQ(e.retries(), 1);
  EXPECT_EQ(e.recoveries()[0].column, 3);
  EXPECT_EQ(e.recoveries()[0].resumed_at, 3);
  EXPECT_EQ(w.hand_opened, (std::vector<bool>{false}));  // the hand still holds the apple
}

TEST(Engine, AConstantRelationThatChangesIsAnError) {
  const ActionDef a = test::put_on_top();
  ScriptedWorld w(kColumn1);
  w.on_primitive(2, 3, kColumn2);
  w.on_primitive(3, 3, rels("T NN N N N N"));  // lifting main also lifts secondary off primary
  ActionExecutor e(a, w, EngineConfig{0});
  run(e);
  EXPECT_EQ(e.state(), EngineState::Failure);
  EXPECT_THAT(e.failure_reason(), HasSubstr("constant relation 'primary, secondary' changed to N in column 2"));
}

TEST(Engine, AnImpossibleActionFailsAfterTheRetryBound) {
  // Cutting a cup: the knife is grasped, but touching the cup never cuts it, whatever is retried.
  const ActionDef a = test::cut();
  ScriptedWorld w(rels("NNT"));
  for (int n = 0; n < 40; n += 4) w.on_primitive(n, 3, rels("TNT"));  // the grasp of the knife always works
  for (int k = 0; k < 10; ++k) w.after_recovery(k, rels("TNT"));    // and the hand keeps it
  ActionExecutor e(a, w);
  run(e, 10000);
  ASSERT_EQ(e.state(), EngineState::Failure);
  EXPECT_EQ(e.retries(), 3);
  EXPECT_THAT(e.failure_reason(), HasSubstr("action cut: the primitives of column 2 ended before the relations "
                                            "reached column 3: relation 'tool, main' is N, column 3 expects T "
                                            "(after 3 recoveries)"));
}

TEST(Engine, APrimitiveThatFailsIsAnErrorNamingIt) {
  class FailingWorld : public ScriptedWorld {
   public:
    using ScriptedWorld::ScriptedWorld;
    PrimitiveStatus tick_primitive(double dt) override {
      ScriptedWorld::tick_primitive(dt);
      return PrimitiveStatus::failed("the target is out of reach");
    }
  };
  const ActionDef a = test::put_on_top();
  FailingWorld w(kColumn1);
  ActionExecutor e(a, w, EngineConfig{0});
  run(e);
  ASSERT_EQ(e.state(), EngineState::Failure);
  EXPECT_THAT(e.failure_reason(), HasSubstr("hand_preshape failed in column 1: the target is out of reach"));
}

TEST(Engine, RelationsThatArriveBeforeTheirPrimitiveIsDoneAreAnError) {
  // The move to secondary (the 5th primitive started) reaches column 4 after 2 of 3 ticks, but
  // says it has not done its work yet, as an object pushed to a goal that slipped from under the
  // hand and left it early (thesis Figure 4.3). After the recovery the move gets there.
  class EarlyWorld : public ScriptedWorld {
   public:
    using ScriptedWorld::ScriptedWorld;
    std::optional<std::string> primitive_unfinished() const override {
      if (started.size() == 5) return "main is 8.0 cm from the goal";
      return std::nullopt;
    }
  };
  const ActionDef a = test::put_on_top();
  const auto script = [](ScriptedWorld& w) {
    w.on_primitive(2, 3, kColumn2);
    w.on_primitive(3, 3, kColumn3);
    w.on_primitive(4, 2, kColumn4);
    w.after_recovery(0, kColumn3);
    w.on_primitive(5, 3, kColumn4);
    w.on_primitive(6, 3, kColumn5);
  };
  EarlyWorld w(kColumn1);
  script(w);
  ActionExecutor e(a, w);
  run(e, 10000);
  ASSERT_EQ(e.state(), EngineState::Success) << e.failure_reason();
  ASSERT_EQ(e.recoveries().size(), 1u);
  EXPECT_EQ(e.recoveries()[0].cause, "the relations reached column 4 before arm_move was done: main is 8.0 cm from the goal");
  EXPECT_EQ(e.recoveries()[0].resumed_at, 3);

  EarlyWorld once(kColumn1);
  script(once);
  ActionExecutor refused(a, once, EngineConfig{0});
  run(refused, 10000);
  ASSERT_EQ(refused.state(), EngineState::Failure);
  EXPECT_THAT(refused.failure_reason(), HasSubstr("before arm_move was done: main is 8.0 cm from the goal"));
}

TEST(Engine, StatesHaveTheThesissNames) {
  EXPECT_EQ(engine_state_name(EngineState::CheckInitialRelations), "CheckInitialRelations");
  EXPECT_EQ(engine_state_name(EngineState::EvaluateRelations), "EvaluateRelations");
}

}  // namespace
}  // namespace lam
