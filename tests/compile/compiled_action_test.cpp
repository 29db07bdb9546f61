// The compiled action (thesis 3.3.2; docs/compilation.md): the template with each primitive's
// parameters from its best candidate, written as .act that loads.

#include "lam/compile/compiled_action.hpp"

#include <gtest/gtest.h>

#include "compile_fixtures.hpp"

namespace lam::compile {
namespace {

using testing::action;
using testing::executed;
using testing::library;

dsl::LoadResult load(const std::string& text) {
  dsl::LoadOptions options;
  return dsl::load_source("import \"std.act\"\n" + text, "compiled.act", options);
}

std::string messages(const dsl::LoadResult& r) {
  std::string out;
  for (const auto& d : r.diagnostics) out += d.message + "\n";
  return out;
}

TEST(CompiledAction, EveryLibraryActionWrittenWithoutADatabaseLoadsAsItself) {
  const AdtDatabase empty;
  for (const ActionDef& a : library().ontology.actions()) {
    const CompiledAction c = compile_action(a, a.id + "_compiled", {}, {}, empty, library().classes);
    const std::string text = action_text(c, empty);
    const dsl::LoadResult loaded = load(text);
    ASSERT_TRUE(loaded.ok()) << a.id << ":\n" << text << messages(loaded);
    const ActionDef* back = loaded.program.ontology.find(a.id + "_compiled");
    ASSERT_NE(back, nullptr);
    EXPECT_EQ(to_string(back->sec), to_string(a.sec)) << a.id;
    EXPECT_EQ(back->category, a.category) << a.id;
    ASSERT_EQ(back->steps.size(), a.steps.size()) << a.id;
    for (std::size_t s = 0; s < a.steps.size(); ++s) {
      ASSERT_EQ(back->steps[s].size(), a.steps[s].size()) << a.id;
      for (std::size_t i = 0; i < a.steps[s].size(); ++i)
        EXPECT_EQ(call_text(back->steps[s][i]), call_text(a.steps[s][i])) << a.id;
    }
    ASSERT_EQ(back->rules.size(), a.rules.size()) << a.id;
    ASSERT_EQ(back->roles.size(), a.roles.size()) << a.id;
    EXPECT_EQ(back->params.size(), a.params.size()) << a.id;
    EXPECT_NE(text.find("# the template's own: no candidate in the database"), std::string::npos);
  }
}

TEST(CompiledAction, APrimitiveTakesItsBestCandidatesParametersAndSaysFromWhere) {
  adt::ActionDataTable put = executed(action("put_on_top"), {{Role::main, "glass_bottle"}, {Role::primary, "kitchen_table"}});
  put.chunks[0].primitives[1].arguments = "target = main, offset = (0, 0.01, 0.2) m, duration = 2 s";
  AdtDatabase db;
  db.add(put, "db/01_put_on_top.xml");
  const RoleClasses classes{{Role::main, "glass_bottle"}, {Role::primary, "kitchen_table"}, {Role::secondary, "plate_white"}};
  const CompiledAction c = compile_action(action("shake"), "shake_compiled",
                                          {{Role::main, "bottle1"}, {Role::primary, "table"}, {Role::secondary, "plate1"}},
                                          classes, db, library().classes);
  const Replacement& approach = c.steps[0][1];
  ASSERT_EQ(approach.chosen, 0);
  EXPECT_EQ(approach.call, "arm_move(target = main, offset = (0, 0.01, 0.2) m, duration = 2 s)");
  EXPECT_EQ(approach.candidates[0].level, 6);
  const std::string text = action_text(c, db);
  EXPECT_NE(text.find("arm_move(target = main, offset = (0, 0.01, 0.2) m, duration = 2 s),  # from put_on_top in "
                      "db/01_put_on_top.xml (column 1, primitive 2), level 6: main + primary"),
            std::string::npos)
      << text;
  const dsl::LoadResult loaded = load(text);
  ASSERT_TRUE(loaded.ok()) << text << messages(loaded);
  EXPECT_EQ(invocation_text(c), "shake_compiled(main = bottle1, primary = table, secondary = plate1)");
  // The periodic motion has no candidate but shake's own.
  EXPECT_EQ(c.steps[2][0].chosen, -1);
  EXPECT_EQ(c.steps[2][0].call, c.steps[2][0].template_call);
}

TEST(CompiledAction, PassingOverCandidatesReachesTheNextAndFinallyTheTemplates) {
  AdtDatabase db;
  adt::ActionDataTable first = executed(action("put_on_top"), {{Role::main, "glass_bottle"}});
  first.chunks[0].primitives[1].arguments = "target = main, offset = (0, 0, 0.3) m";
  adt::ActionDataTable second = executed(action("drop"), {{Role::main, "glass_bottle"}});
  second.chunks[0].primitives[1].arguments = "target = main, offset = (0, 0, 0.25) m";
  db.add(first, "first.xml");
  db.add(second, "second.xml");
  const ActionDef& shake = action("shake");
  const RoleClasses classes{{Role::main, "glass_bottle"}};
  EXPECT_EQ(compile_action(shake, "s", {}, classes, db, library().classes, {{{1, 2}, 1}}).steps[0][1].call,
            "arm_move(target = main, offset = (0, 0, 0.25) m)");
  const CompiledAction all_tried = compile_action(shake, "s", {}, classes, db, library().classes, {{{1, 2}, 2}});
  EXPECT_EQ(all_tried.steps[0][1].chosen, -1);
  EXPECT_EQ(all_tried.steps[0][1].call, "arm_move(target = main, offset = (0, 0, 0.1 m))");
  EXPECT_EQ(all_tried.steps[0][1].alternatives, 3);
  EXPECT_NE(action_text(all_tried, db).find("# the template's own: every candidate's parameters were tried"),
            std::string::npos);
}

TEST(CompiledAction, TheNextParametersAreTheNextDistinctOnes) {
  // Three executions, two with the template's very parameters: after the first fails, the
  // second distinct set is the template's, and there is no third.
  AdtDatabase db;
  adt::ActionDataTable other = executed(action("put_on_top"), {{Role::main, "glass_bottle"}});
  other.chunks[0].primitives[1].arguments = "target = main, offset = (0, 0, 0.3) m";
  db.add(executed(action("shake"), {{Role::main, "glass_bottle"}}), "same1.xml");
  db.add(executed(action("shake"), {{Role::main, "glass_bottle"}}), "same2.xml");
  db.add(other, "other.xml");
  const ActionDef& shake = action("shake");
  const RoleClasses classes{{Role::main, "glass_bottle"}};
  const Replacement first = compile_action(shake, "s", {}, classes, db, library().classes).steps[0][1];
  EXPECT_EQ(first.candidates.size(), 3u);
  EXPECT_EQ(first.alternatives, 2);  // shake's own parameters (twice, and the template's), put_on_top's
  EXPECT_EQ(first.call, "arm_move(target = main, offset = (0, 0, 0.1 m))");
  const Replacement second = compile_action(shake, "s", {}, classes, db, library().classes, {{{1, 2}, 1}}).steps[0][1];
  EXPECT_EQ(second.call, "arm_move(target = main, offset = (0, 0, 0.3) m)");
  EXPECT_EQ(second.chosen, 2);
}

TEST(CompiledAction, ACandidateNamingARoleTheTemplateLacksIsNone) {
  adt::ActionDataTable stir = executed(action("put_on_top"), {{Role::main, "glass_bottle"}});
  stir.chunks[1].primitives[0].arguments = "target = primary, over = tool, offset = (0, 0, 0.15) m";
  AdtDatabase db;
  db.add(stir, "tool.xml");
  const ActionDef& shake = action("shake");
  const CompiledAction c = compile_action(shake, "s", {}, {{Role::main, "glass_bottle"}}, db, library().classes);
  EXPECT_TRUE(c.steps[1][0].candidates.empty());
  // Named inside a frame or axes of two objects, as the library writes it, the same.
  for (const char* arguments : {"target = primary, from = over(tool), offset = (0, 0, 0.15) m",
                                "target = primary, axes = line(base, tool), offset = (0, 0, 0.15) m"}) {
    stir.chunks[1].primitives[0].arguments = arguments;
    AdtDatabase with_form;
    with_form.add(stir, "tool.xml");
    EXPECT_TRUE(compile_action(shake, "s", {}, {{Role::main, "glass_bottle"}}, with_form, library().classes)
                    .steps[1][0].candidates.empty()) << arguments;
  }
}

TEST(CompiledAction, AFailureRetriesItsColumnAndTheOneThatMadeALostRelation) {
  const ActionDef& push = action("push_apart");
  EXPECT_EQ(steps_to_retry(push, 1, "the primitives of column 1 ended before the relations reached column 2"),
            (std::vector<std::size_t>{0}));
  // The hand let go during the push (column 2): the grasp of step 1 made that relation.
  EXPECT_EQ(steps_to_retry(push, 2, "action push_apart: relation 'manipulator, main' changed to N in column 2: column 2 "
                                    "expects T and column 3 expects T"),
            (std::vector<std::size_t>{1, 0}));
  // The end state did not hold: the last step's release.
  const ActionDef& insert = action("insert");
  EXPECT_EQ(steps_to_retry(insert, 5, "the end state did not hold: within 0.5 s of reaching column 5, relation 'main, "
                                      "secondary' became N (column 5 expects T)"),
            (std::vector<std::size_t>{3}));
  EXPECT_TRUE(steps_to_retry(insert, 0, "").empty());
  // The end reached by another way: the hand left main in column 3 before the objects parted.
  EXPECT_EQ(steps_to_retry(push, 4, "action push_apart: the relations reached its last column, but not through its SEC "
                                    "(row 'manipulator, main', column 3: expected T, observed N)"),
            (std::vector<std::size_t>{2, 1}));
}

TEST(CompiledAction, ArgumentsSplitAtTopLevelCommas) {
  EXPECT_EQ(split_arguments("target = main, offset = (0, 0, 0.1) m, name = \"a, b\""),
            (std::vector<std::pair<std::string, std::string>>{
                {"target", "main"}, {"offset", "(0, 0, 0.1) m"}, {"name", "\"a, b\""}}));
  EXPECT_EQ(target_of("a = (0, 0, 4 cm), omega = 12 rad/s"), "");
  EXPECT_TRUE(split_arguments("").empty());
}

}  // namespace
}  // namespace lam::compile
