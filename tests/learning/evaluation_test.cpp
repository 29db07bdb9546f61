// The ground truth of a recording (thesis 3.4.1, Figure 3.24): the primitives a run really
// performed, from its samples or its trace.csv, written to truth.json and read back; and a run's
// samples written as a recording, the sensor columns alone, read as one.

#include <gtest/gtest.h>

#include <filesystem>
#include <cmath>
#include <fstream>
#include <sstream>

#include "lam/learning/evaluation.hpp"
#include "lam/learning/recording.hpp"

namespace lam::learning {
namespace {

/// Three primitives over 0.4 s, as a run records them: a preshape and an arm_move to main in
/// column 1, then an arm_move to the goal in column 2.
Trace run() {
  Trace trace;
  for (int k = 0; k <= 40; ++k) {
    TraceSample s;
    s.t = k * 0.01;
    s.action = 1;
    s.column = k < 30 ? 1 : 2;
    s.primitive = k < 10 ? "hand_preshape" : "arm_move";
    s.primitive_target = k < 10 ? "" : k < 35 ? "main" : "goal";
    s.primitive_number = k < 10 ? 1 : k < 35 ? 2 : 3;
    s.ee.position = {0.4, 0.0, 0.3 - 0.002 * k};
    s.hand_q = {0.0, 0.1};
    s.objects["cup"].position = {0.5, 0.0, 0.05};
    s.relations[relation_key(kHand, "cup")] = k < 30 ? Rel::N : Rel::T;
    trace.add(std::move(s));
  }
  return trace;
}

TEST(Truth, TheRunsPrimitivesWithTheirColumnsAndTimesSurviveTruthJson) {
  const std::vector<TruePrimitive> truth = truth_of(run());
  ASSERT_EQ(truth.size(), 3u);
  EXPECT_EQ(truth[0].kind, "hand_preshape");
  EXPECT_EQ(truth[1].kind, "arm_move(main)");
  EXPECT_EQ(truth[1].column, 1);  // the column it started in
  EXPECT_NEAR(truth[1].t_start, 0.10, 1e-12);
  EXPECT_NEAR(truth[1].t_end, 0.34, 1e-12);
  EXPECT_EQ(truth[2].kind, "arm_move(secondary)");  // a goal is a place on the secondary object
  EXPECT_EQ(truth[2].column, 2);

  const std::filesystem::path path = std::filesystem::temp_directory_path() / "lam_truth_test.json";
  write_truth(path, truth, {{"operator", "kinesthetic"}});
  const std::vector<TruePrimitive> back = read_truth(path);
  ASSERT_EQ(back.size(), 3u);
  EXPECT_EQ(back[1].kind, "arm_move(main)");
  EXPECT_EQ(back[1].column, 1);
  EXPECT_NEAR(back[1].t_end, 0.34, 1e-9);
  EXPECT_EQ(back[2].kind, "arm_move(secondary)");
  std::ifstream in(path);
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_NE(text.find("\"operator\": \"kinesthetic\""), std::string::npos);
  std::filesystem::remove(path);
}

// Two roles of one object are one target: pick and place's move to its secondary, the table it
// was taken from, is found as a move to the primary, the same table.
TEST(Evaluation, ATargetIsTheObjectItsRoleNames) {
  const std::vector<TruePrimitive> truth{{"arm_move(secondary)", 3, 0.0, 1.0}, {"hand_release", 4, 1.0, 2.0}};
  LearnedPrimitive move;
  move.type = PrimitiveType::arm_move;
  move.target = "primary";
  move.column = 3;
  LearnedPrimitive release;
  release.type = PrimitiveType::hand_release;
  release.column = 4;
  RoleBinding roles;
  roles.objects = {{Role::manipulator, "hand"}, {Role::main, "apple"}, {Role::primary, "table"}, {Role::secondary, "table"}};
  EXPECT_EQ(evaluate(truth, {move, release}).correct, 1);  // by role names alone, the move is a miss
  const Evaluation e = evaluate(truth, {move, release}, &roles);
  EXPECT_EQ(e.correct, 2);
  EXPECT_DOUBLE_EQ(e.accuracy(), 1.0);
  roles.objects[Role::secondary] = "tray";
  EXPECT_EQ(evaluate(truth, {move, release}, &roles).correct, 1);  // another object is another target
}

TEST(Truth, ARunsTraceCsvGivesTheSameTruthAsItsSamples) {
  const std::filesystem::path path = std::filesystem::temp_directory_path() / "lam_truth_trace.csv";
  {
    std::ofstream out(path);
    run().write_csv(out);
  }
  const std::vector<TruePrimitive> from_csv = truth_from_trace(path), from_samples = truth_of(run());
  ASSERT_EQ(from_csv.size(), from_samples.size());
  for (std::size_t i = 0; i < from_csv.size(); ++i) {
    EXPECT_EQ(from_csv[i].kind, from_samples[i].kind);
    EXPECT_EQ(from_csv[i].column, from_samples[i].column);
    EXPECT_NEAR(from_csv[i].t_start, from_samples[i].t_start, 1e-9);
  }
  std::filesystem::remove(path);
}

// The library turns a held spoon towards the bowl with an arm_move to a new heading; what the
// hand did is a turn where it was, and the truth names it so (thesis 3.2.3.2: under 5 cm, over
// 15°). A move that also goes somewhere stays a move.
TEST(Truth, AnArmMoveThatOnlyTurnsTheHandIsAnArmRotate) {
  auto turning = [](double degrees, double metres) {
    Trace trace;
    for (int k = 0; k <= 20; ++k) {
      TraceSample s;
      s.t = k * 0.01;
      s.action = 1;
      s.column = 1;
      s.primitive = "arm_move";
      s.primitive_target = "tool";
      s.primitive_number = 1;
      s.ee.position = {0.4 + metres * k / 20, 0.0, 0.3};
      s.ee.orientation = Eigen::AngleAxisd(degrees * M_PI / 180 * k / 20, Eigen::Vector3d::UnitZ());
      trace.add(std::move(s));
    }
    return trace;
  };
  EXPECT_EQ(truth_of(turning(30, 0.01)).at(0).kind, "arm_rotate");
  EXPECT_EQ(truth_of(turning(30, 0.08)).at(0).kind, "arm_move(tool)");
  EXPECT_EQ(truth_of(turning(10, 0.0)).at(0).kind, "arm_move(tool)");
  const std::filesystem::path path = std::filesystem::temp_directory_path() / "lam_truth_turn.csv";
  {
    std::ofstream out(path);
    turning(30, 0.01).write_csv(out);
  }
  EXPECT_EQ(truth_from_trace(path).at(0).kind, "arm_rotate");
  std::filesystem::remove(path);
}

TEST(Truth, TheSensorColumnsAloneAreARecordingAndHoldNoTruth) {
  std::stringstream csv;
  run().write_csv(csv, Trace::Columns::sensors);
  const std::string header = csv.str().substr(0, csv.str().find('\n'));
  for (const char* engine : {"action", "column", "primitive", "goal_x", "primitive_target", "primitive_number"})
    EXPECT_EQ(("," + header + ",").find(std::string(",") + engine + ","), std::string::npos) << engine;
  const Recording r = read_recording(csv, "rec.csv");
  EXPECT_EQ(r.size(), 41u);

  const std::filesystem::path path = std::filesystem::temp_directory_path() / "lam_truth_sensors.csv";
  std::ofstream(path) << csv.str();
  EXPECT_THROW(truth_from_trace(path), std::runtime_error);
  std::filesystem::remove(path);
}

}  // namespace
}  // namespace lam::learning
