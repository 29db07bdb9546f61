// Demonstrations combined by vote (thesis 3.2.4, Table 3.3, Figure 3.19).

#include "lam/learning/combination.hpp"

#include <gtest/gtest.h>

namespace lam::learning {
namespace {

LearnedPrimitive primitive(const std::string& kind, int column) {
  LearnedPrimitive p;
  p.column = column;
  if (kind.starts_with("arm_move(")) {
    p.type = PrimitiveType::arm_move;
    p.target = kind.substr(9, kind.size() - 10);
  } else if (kind == "hand_preshape") {
    p.type = PrimitiveType::hand_preshape;
  } else if (kind == "hand_grasp") {
    p.type = PrimitiveType::hand_grasp;
  } else {
    p.type = PrimitiveType::hand_release;
  }
  return p;
}

/// Table 3.3: per state and demonstration, the counts of arm_move(main), arm_move(primary),
/// arm_move(secondary), hand_preshape, hand_grasp, hand_release.
const int kTable33[4][6][6] = {
    {{2, 2, 0, 3, 1, 0}, {2, 0, 0, 0, 1, 0}, {2, 1, 0, 1, 1, 0}, {3, 0, 0, 1, 1, 0}, {4, 0, 0, 2, 1, 0}, {1, 1, 0, 0, 1, 0}},
    {{0, 0, 1, 0, 0, 0}, {0, 0, 1, 0, 0, 0}, {0, 0, 1, 1, 0, 0}, {0, 1, 1, 0, 0, 0}, {0, 0, 1, 0, 0, 0}, {0, 0, 1, 1, 0, 0}},
    {{0, 1, 1, 0, 0, 0}, {0, 0, 1, 0, 0, 0}, {0, 0, 2, 0, 0, 0}, {0, 0, 2, 0, 0, 0}, {0, 0, 2, 0, 0, 0}, {0, 0, 1, 0, 0, 0}},
    {{0, 1, 2, 1, 0, 1}, {0, 0, 1, 0, 0, 1}, {0, 0, 2, 2, 0, 1}, {0, 1, 2, 1, 0, 1}, {0, 1, 2, 1, 0, 1}, {0, 0, 1, 1, 0, 1}},
};
const char* kKinds[6] = {"arm_move(main)", "arm_move(primary)", "arm_move(secondary)", "hand_preshape", "hand_grasp",
                         "hand_release"};

std::vector<Demonstration> table_3_3() {
  std::vector<Demonstration> demos(6);
  for (int d = 0; d < 6; ++d) {
    demos[d].path = "demo" + std::to_string(d + 1);
    demos[d].roles.objects = {{Role::manipulator, "hand"}, {Role::main, "bottle"}};
    demos[d].roles.principal = {Role::manipulator, Role::main};
    demos[d].sec = SecMatrix({{{Role::manipulator, Role::main}, {Rel::N, Rel::T, Rel::T, Rel::T, Rel::N}}});
    // The order within a column as Figure 3.19 has it: preshape, moves, grasp; release, moves, preshape.
    for (int c = 0; c < 4; ++c) {
      const std::array<int, 6> order = c < 3 ? std::array{3, 0, 1, 2, 4, 5} : std::array{5, 0, 1, 2, 3, 4};
      for (int k : order)
        for (int n = 0; n < kTable33[c][d][k]; ++n) demos[d].primitives.push_back(primitive(kKinds[k], c + 1));
    }
  }
  return demos;
}

std::vector<std::string> kinds(const std::vector<LearnedPrimitive>& column) {
  std::vector<std::string> out;
  for (const LearnedPrimitive& p : column)
    if (out.empty() || out.back() != p.kind()) out.push_back(p.kind());
  return out;
}

TEST(Combination, Table3_3sVoteKeepsThePrimitivesOfFigure3_19) {
  const CombinedAction a = combine(table_3_3());
  ASSERT_EQ(a.columns.size(), 4u);
  using V = std::vector<std::string>;
  EXPECT_EQ(kinds(a.columns[0]), (V{"hand_preshape", "arm_move(main)", "hand_grasp"}));
  EXPECT_EQ(kinds(a.columns[1]), (V{"arm_move(secondary)"}));
  EXPECT_EQ(kinds(a.columns[2]), (V{"arm_move(secondary)"}));
  EXPECT_EQ(kinds(a.columns[3]), (V{"hand_release", "arm_move(secondary)", "hand_preshape"}));
}

TEST(Combination, AKeptPrimitiveComesAsOftenAsMostRecordingsHaveIt) {
  const CombinedAction a = combine(table_3_3());
  // Column 1's arm_move(main): 2, 2, 2, 3, 4, 1 times; column 3's arm_move(secondary): three
  // recordings once, three twice (of equally common counts, the smaller).
  int main_moves = 0, secondary_moves = 0;
  for (const LearnedPrimitive& p : a.columns[0]) main_moves += p.kind() == "arm_move(main)";
  for (const LearnedPrimitive& p : a.columns[2]) secondary_moves += p.kind() == "arm_move(secondary)";
  EXPECT_EQ(main_moves, 2);
  EXPECT_EQ(secondary_moves, 1);
  // arm_move(primary) in column 4 is in 3 of 6 recordings: not more than half.
  for (const Vote& v : a.votes)
    if (v.column == 4 && v.kind == "arm_move(primary)") {
      EXPECT_EQ(v.kept, 0);
    }
}

TEST(Combination, OffsetsAreAveragedInTheTargetsFrame) {
  std::vector<Demonstration> demos = table_3_3();
  demos.resize(2);
  for (int d = 0; d < 2; ++d)
    for (LearnedPrimitive& p : demos[d].primitives)
      if (p.column == 2) p.offset = {0, 0, d == 0 ? 0.10 : 0.20};
  const CombinedAction a = combine(demos);
  ASSERT_EQ(a.columns[1].size(), 1u);
  EXPECT_NEAR(a.columns[1][0].offset.z(), 0.15, 1e-12);
}

// A recording with one more arm_move(main) than the kept two (an approach split by a
// hesitation) is left out of their averages: its second one is not the others' second.
TEST(Combination, RepeatedPrimitivesAreAveragedOverTheRecordingsThatHaveAsMany) {
  std::vector<Demonstration> demos(3);
  for (int d = 0; d < 3; ++d) {
    demos[d].path = "demo" + std::to_string(d + 1);
    demos[d].roles.objects = {{Role::manipulator, "hand"}, {Role::main, "bottle"}};
    demos[d].roles.principal = {Role::manipulator, Role::main};
    demos[d].sec = SecMatrix({{{Role::manipulator, Role::main}, {Rel::N, Rel::T}}});
    const std::vector<double> ends = d == 0 ? std::vector<double>{0.12, 0.10, 0.02} : std::vector<double>{0.11, 0.02};
    for (double z : ends) {
      demos[d].primitives.push_back(primitive("arm_move(main)", 1));
      demos[d].primitives.back().offset = {0, 0, z};
    }
  }
  const CombinedAction a = combine(demos);
  ASSERT_EQ(a.columns[0].size(), 2u);  // two, as most recordings have
  EXPECT_NEAR(a.columns[0][0].offset.z(), 0.11, 1e-12);  // the approach
  EXPECT_NEAR(a.columns[0][1].offset.z(), 0.02, 1e-12);  // the descent, not (0.10 + 0.02 + 0.02) / 3
}

TEST(Combination, AColumnWhereNoPrimitiveHasAMajorityKeepsTheCommonest) {
  std::vector<Demonstration> demos = table_3_3();
  demos.resize(3);
  // Column 2: each recording moves towards another object.
  for (int d = 0; d < 3; ++d) {
    std::erase_if(demos[d].primitives, [](const LearnedPrimitive& p) { return p.column == 2; });
    demos[d].primitives.push_back(primitive(d == 0 ? "arm_move(primary)" : "arm_move(secondary)", 2));
  }
  demos[2].primitives.back() = primitive("arm_move(main)", 2);
  const CombinedAction a = combine(demos);
  ASSERT_EQ(a.columns[1].size(), 3u);  // one each, none a majority: all stand
  EXPECT_FALSE(a.notes.empty());
}

TEST(Combination, ARecordingOfAnotherSecIsLeftOut) {
  std::vector<Demonstration> demos = table_3_3();
  demos[5].sec = SecMatrix({{{Role::manipulator, Role::main}, {Rel::N, Rel::T, Rel::N}}});
  const CombinedAction a = combine(demos);
  EXPECT_FALSE(a.used[5]);
  EXPECT_EQ(a.sec.columns(), 5u);
  ASSERT_EQ(a.notes.size(), 1u);
  EXPECT_NE(a.notes[0].find("demo6"), std::string::npos);
}

}  // namespace
}  // namespace lam::learning
