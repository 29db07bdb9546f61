// Candidates and their order (thesis 3.3.2, Tables 3.5 and 3.6; docs/compilation.md).

#include "lam/compile/ranking.hpp"

#include <set>

#include <gtest/gtest.h>

#include "compile_fixtures.hpp"

namespace lam::compile {
namespace {

using testing::action;
using testing::executed;
using testing::library;

RoleClasses classes(const std::string& main, const std::string& primary, const std::string& secondary) {
  return {{Role::main, main}, {Role::primary, primary}, {Role::secondary, secondary}};
}

const DesiredPrimitive& primitive(const ActionDef& a, int column, int index) {
  static std::vector<std::vector<DesiredPrimitive>> all;
  all = desired_primitives(a);
  return all.at(static_cast<std::size_t>(column - 1)).at(static_cast<std::size_t>(index - 1));
}

TEST(Ranking, TheFiveCandidatesOfTable3_6InTheThesissOrder) {
  // The shake of a bottle from the table onto a tray; the database of Table 3.6, added in an
  // order unlike the ranking's. Classes the library does not know are only the same as themselves.
  AdtDatabase db;
  db.add(executed(action("shake"), classes("measuring_beaker", "table", "table")), "kin10.xml");
  db.add(executed(action("put_on_top"), classes("bottle", "table", "cup")), "kin4a.xml");
  db.add(executed(action("drop"), classes("bottle", "tray", "box")), "vr7.xml");
  db.add(executed(action("put_on_top"), classes("bottle", "table", "cup")), "kin4b.xml");
  db.add(executed(action("put_on_top"), classes("bottle", "table", "jar")), "kin3.xml");
  const ActionDef& shake = action("shake");
  const DesiredPrimitive& preshape = primitive(shake, 1, 1);
  ASSERT_EQ(preshape.name, "hand_preshape");
  const ClassLibrary none;
  const std::vector<Candidate> ranked = rank_candidates(preshape, shake, classes("bottle", "table", "tray"), db, none);
  ASSERT_EQ(ranked.size(), 5u);
  std::vector<std::string> sources;
  std::vector<int> levels;
  for (const Candidate& c : ranked) {
    sources.push_back(db.tables()[c.example->table].source.string());
    levels.push_back(c.level);
  }
  EXPECT_EQ(levels, (std::vector<int>{6, 6, 6, 7, 9}));
  EXPECT_EQ(sources, (std::vector<std::string>{"kin4a.xml", "kin4b.xml", "kin3.xml", "vr7.xml", "kin10.xml"}));
  EXPECT_EQ(level_text(6, Role::main), "main + primary");
  EXPECT_EQ(level_text(7, Role::main), "main");
  EXPECT_EQ(level_text(9, Role::main), "action + primary");
}

TEST(Ranking, TheOntologysCandidatesForShakesApproachAreTable3_5s) {
  // Table 3.5's actions for Shake's arm_move(main) of column 1: put on top, shake, screw, unscrew,
  // insert, drop, put over, lay (and align with grasp, which lam's library does not have).
  const ActionDef& shake = action("shake");
  std::set<std::string> actions;
  for (const OntologyCandidate& c : ontology_candidates(primitive(shake, 1, 2), library().ontology)) {
    actions.insert(c.action);
    EXPECT_EQ(c.column, 1) << c.action;  // the grasp's column: the hand's relation to main N → T
  }
  for (const char* a : {"put_on_top", "shake", "screw", "unscrew", "insert", "drop", "put_over", "lay"})
    EXPECT_TRUE(actions.count(a)) << a;
  EXPECT_FALSE(actions.count("stir"));  // a tool action: its column 1 grasps the tool, not main
}

TEST(Ranking, ThesisLevelsInOrderAndWithPrimaryOrSecondaryFirst) {
  EXPECT_EQ(thesis_level(true, true, true, true, Role::main), 1);
  EXPECT_EQ(thesis_level(true, true, false, true, Role::main), 2);
  EXPECT_EQ(thesis_level(true, true, true, false, Role::main), 3);
  EXPECT_EQ(thesis_level(true, true, false, false, Role::main), 4);
  EXPECT_EQ(thesis_level(false, true, false, true, Role::main), 5);
  EXPECT_EQ(thesis_level(false, true, true, false, Role::main), 6);
  EXPECT_EQ(thesis_level(false, true, false, false, Role::main), 7);
  EXPECT_EQ(thesis_level(true, false, false, true, Role::main), 8);
  EXPECT_EQ(thesis_level(true, false, true, false, Role::main), 9);
  EXPECT_EQ(thesis_level(true, false, false, false, Role::main), 10);
  EXPECT_EQ(thesis_level(false, false, true, true, Role::main), 0);
  // Aimed at primary: the same primary counts as the same main does for the others.
  EXPECT_EQ(thesis_level(false, false, true, false, Role::primary), 7);
  EXPECT_EQ(thesis_level(false, true, false, false, Role::primary), 0);
  EXPECT_EQ(thesis_level(true, true, false, false, Role::primary), 9);
  EXPECT_EQ(thesis_level(false, false, false, true, Role::secondary), 7);
  EXPECT_EQ(level_text(7, Role::primary), "primary");
  EXPECT_EQ(level_text(3, Role::secondary), "action + secondary + primary");
}

TEST(Ranking, APrimitiveAimedAtPrimaryPrefersTheSamePrimary) {
  AdtDatabase db;
  db.add(executed(action("put_on_top"), classes("bottle", "shelf", "cup")), "same_main.xml");
  db.add(executed(action("put_on_top"), classes("jar", "table", "cup")), "same_primary.xml");
  const ActionDef& shake = action("shake");
  const DesiredPrimitive& lift = primitive(shake, 2, 1);
  ASSERT_EQ(lift.target, "primary");
  const std::vector<Candidate> ranked = rank_candidates(lift, shake, classes("bottle", "table", "tray"), db, ClassLibrary{});
  ASSERT_EQ(ranked.size(), 2u);
  EXPECT_EQ(db.tables()[ranked[0].example->table].source, "same_primary.xml");
  EXPECT_EQ(ranked[0].level, 7);
  EXPECT_EQ(ranked[1].level, 31);
}

TEST(Ranking, UnseenClassesFindCandidatesByCategoryThenByShape) {
  const ClassLibrary& lib = library().classes;
  AdtDatabase db;
  db.add(executed(action("put_on_top"), classes("orange_bucket", "kitchen_table", "plate_white")), "bucket.xml");
  db.add(executed(action("put_on_top"), classes("red_apple", "kitchen_table", "plate_white")), "apple.xml");
  db.add(executed(action("put_on_top"), classes("small_cube", "kitchen_table", "plate_white")), "cube.xml");
  EXPECT_EQ(class_similarity("green_apple", "green_apple", lib), 3);
  EXPECT_EQ(class_similarity("green_apple", "orange", lib), 2);     // round fruit
  EXPECT_EQ(class_similarity("yellow_cup", "orange_bucket", lib), 0);  // vessels of unlike sizes
  EXPECT_EQ(class_similarity("zucchini", "unknown_thing", lib), 0);
  const ActionDef& shake = action("shake");
  const std::vector<Candidate> ranked =
      rank_candidates(primitive(shake, 1, 2), shake, classes("green_apple", "kitchen_table", "green_plate"), db, lib);
  ASSERT_EQ(ranked.size(), 3u);
  EXPECT_EQ(db.tables()[ranked[0].example->table].source, "apple.xml");
  EXPECT_EQ(ranked[0].level, 15);  // the same category of main and of secondary
  EXPECT_EQ(level_text(15, Role::main), "category: main + secondary");
  EXPECT_EQ(ranked[1].level, 31);  // main of another category: only type, argument and context
}

TEST(Ranking, CandidatesShareTypeTargetOrdinalAndTheManipulatorsChange) {
  AdtDatabase db;
  db.add(executed(action("put_on_top"), classes("bottle", "table", "cup")), "put.xml");
  db.add(executed(action("push_with_grasp"), classes("bottle", "table", "")), "push.xml");
  const ActionDef& shake = action("shake");
  // Column 1's second arm_move(main) (the descent to the grasp) takes put_on_top's second, not its first.
  const DesiredPrimitive& descent = primitive(shake, 1, 3);
  ASSERT_EQ(descent.ordinal, 2);
  const std::vector<Candidate> ranked = rank_candidates(descent, shake, classes("bottle", "table", "tray"), db, ClassLibrary{});
  for (const Candidate& c : ranked) EXPECT_EQ(c.example->ordinal, 2);
  ASSERT_FALSE(ranked.empty());
  EXPECT_EQ(ranked[0].example->index, 3);
  // The release (manipulator, main: T → N) is no candidate for a grasp's column.
  for (const Candidate& c : rank_candidates(primitive(shake, 1, 1), shake, classes("bottle", "table", "tray"), db, ClassLibrary{}))
    EXPECT_EQ(c.example->column, 1);
}

TEST(Ranking, FailedActionsAndFailedPrimitivesGiveNoExamples) {
  AdtDatabase db;
  adt::ActionDataTable failed = executed(action("put_on_top"), classes("bottle", "table", "cup"));
  failed.outcome = "failure";
  db.add(failed, "failed.xml");
  adt::ActionDataTable cut_short = executed(action("put_on_top"), classes("bottle", "table", "cup"));
  cut_short.chunks[0].primitives[0].ended = "failed";
  db.add(cut_short, "cut_short.xml");
  EXPECT_TRUE(db.examples("hand_preshape", "").empty());
  EXPECT_EQ(db.examples("arm_move", "main").size(), 2u);
  EXPECT_TRUE(same_action("shake_compiled", "shake"));
  EXPECT_TRUE(same_action("shake_compiled_2", "shake"));
  EXPECT_FALSE(same_action("shake_compiledx", "shake"));
  EXPECT_FALSE(same_action("put_on_top", "shake"));
}

}  // namespace
}  // namespace lam::compile
