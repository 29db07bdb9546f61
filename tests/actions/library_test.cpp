// The action library (actions/): every standard action (docs/dsl.md), valid, with the thesis's SECs.

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "lam/core/category.hpp"
#include "lam/core/fsm.hpp"
#include "lam/core/planning.hpp"
#include "lam/core/validation.hpp"
#include "lam/dsl/load.hpp"

namespace lam {
namespace {

const dsl::LoadResult& library() {
  static const dsl::LoadResult result = [] {
    dsl::LoadOptions options;
    options.act_path = {"actions", "robots"};
    options.with_std = true;
    return dsl::load_files({}, options);
  }();
  return result;
}
const Ontology& ontology() { return library().program.ontology; }
const ActionDef& action(std::string_view id) {
  const ActionDef* a = ontology().find(id);
  if (!a) throw std::runtime_error("no action " + std::string(id));
  return *a;
}
std::string sec_of(std::string_view id) { return to_string(action(id).sec); }

TEST(Library, LoadsWithoutAnyDiagnostic) {
  std::string text;
  for (const auto& d : library().diagnostics) text += dsl::format(d);
  EXPECT_TRUE(library().diagnostics.empty()) << text;
}

TEST(Library, HasEveryActionOfTheContract) {
  for (const char* id :
       {"pick_and_place", "push_with_grasp", "push_by_holding", "poke", "put_on_top", "take_down", "push_apart",
        "push_together", "cut", "stir", "rotate", "cut_away", "chop", "push_from_to", "punch", "flick",
        "break_off", "pick_apart", "load", "pipette", "unload", "pour", "drop", "shake", "screw", "unscrew",
        "insert", "invert", "align", "put_over", "lay"}) {
    ASSERT_NE(ontology().find(id), nullptr) << id;
    EXPECT_EQ(ontology().find(id)->id, id);
  }
  EXPECT_EQ(ontology().actions().size(), 31u);
  EXPECT_EQ(ontology().find("push")->id, "push_with_grasp");
  EXPECT_EQ(ontology().find("press")->id, "poke");
}

TEST(Library, EveryActionSatisfiesTheOntologysConstraints) {
  for (const ActionDef& a : ontology().actions()) {
    for (const Violation& v : validate_action(a)) ADD_FAILURE() << v.message;
    EXPECT_NE(find_category(a.category), nullptr) << a.id << " is outside Table 2.5's tree";
    EXPECT_EQ(a.steps.size() + 1, a.sec.columns()) << a.id;
  }
}

TEST(Library, PutOnTopIsFigure2_2) {
  EXPECT_EQ(sec_of("put_on_top"),
            "manipulator, main : N T T T N\n"
            "manipulator, secondary : * * * * *\n"
            "manipulator, primary : * * * * *\n"
            "main, secondary : N N N T T\n"
            "main, primary : T T N N N\n"
            "primary, secondary : T T T T T\n"
            "main, secondary_support : T T N N N\n");
}

TEST(Library, PutOnTopR5AndR8CoincideThroughRoleAliasing) {
  const ActionDef& a = action("put_on_top");
  EXPECT_EQ(a.canonical(Role::secondary_support), Role::primary);
  const auto& r5 = a.sec.rows()[a.sec.find({Role::main, Role::primary})];
  const auto& r8 = a.sec.rows()[a.sec.find({Role::main, Role::secondary_support})];
  EXPECT_EQ(r5.values, r8.values);
}

TEST(Library, TakeDownR4AndR7CoincideThroughRoleAliasing) {
  const ActionDef& a = action("take_down");
  EXPECT_EQ(a.canonical(Role::primary_support), Role::secondary);
  const auto& r4 = a.sec.rows()[a.sec.find({Role::main, Role::secondary})];
  const auto& r7 = a.sec.rows()[a.sec.find({Role::main, Role::primary_support})];
  EXPECT_EQ(r4.values, r7.values);
}

TEST(Library, PushWithGraspPokeAndPushByHoldingShareOneSecButNotTheirPrimitives) {
  // Thesis Figure 2.3: the same SEC, different primitives and parameters.
  EXPECT_EQ(sec_of("push_with_grasp"), sec_of("poke"));
  EXPECT_EQ(sec_of("push_with_grasp"), sec_of("push_by_holding"));
  auto primitives = [](std::string_view id) {
    std::string out;
    for (const auto& step : action(id).steps)
      for (const PrimitiveCall& c : step) out += to_string(c) + ";";
    return out;
  };
  EXPECT_NE(primitives("push_with_grasp"), primitives("poke"));
  EXPECT_NE(primitives("push_with_grasp"), primitives("push_by_holding"));
  EXPECT_NE(primitives("poke"), primitives("push_by_holding"));
  // Push with grasp grasps (rules 1, 3); poke and push by holding only touch (rules 2, 4).
  EXPECT_EQ(action("push_with_grasp").rules_for({Role::manipulator, Role::main})->rules, (std::vector<int>{1, 3}));
  EXPECT_EQ(action("push_by_holding").rules_for({Role::manipulator, Role::main})->rules, (std::vector<int>{2, 4}));
}

TEST(Library, DetectionRulesAreThoseOfTable2_4) {
  const ActionDef& pot = action("put_on_top");
  EXPECT_EQ(pot.rules_for({Role::main, Role::secondary})->rules, (std::vector<int>{5}));
  EXPECT_EQ(pot.rules_for({Role::main, Role::primary})->rules, (std::vector<int>{7}));
  EXPECT_EQ(pot.rules_for({Role::primary, Role::secondary})->rules, (std::vector<int>{8, 9}));
  EXPECT_EQ(action("take_down").rules_for({Role::main, Role::primary_support})->rules, (std::vector<int>{5}));
  EXPECT_EQ(action("stir").rules_for({Role::tool, Role::main})->rules, (std::vector<int>{6, 9}));
  EXPECT_EQ(action("cut").rules_for({Role::tool, Role::main})->rules, (std::vector<int>{5, 9}));
}

TEST(Library, AppendixASecsAreKept) {
  EXPECT_EQ(sec_of("poke"), "manipulator, main : N T N\nmain, main_support : T T T\n");
  EXPECT_EQ(sec_of("rotate"), "manipulator, main : N T N\nmain, main_support : T T T\n");
  EXPECT_EQ(sec_of("shake"),  // Figure 3.23
            "manipulator, main : N T T T N\nmain, primary : T T N N N\nmain, secondary : N N N T T\n"
            "primary, secondary : T T T T T\nmain, secondary_support : T T N N N\n");
  const auto& rotate = action("rotate").steps;
  EXPECT_EQ(rotate[1][0].name, "arm_rotate");  // Appendix A: arm_rotate, hand_release, arm_move(free)
  EXPECT_EQ(rotate[1][2].arg("target")->symbol()->name, "free");
}

TEST(Library, ToolActionsGraspTheToolAndPutItDown) {
  for (std::string_view id : {"cut", "stir", "chop", "cut_away"}) {
    const ActionDef& a = action(id);
    ASSERT_TRUE(a.uses_tool()) << id;
    EXPECT_EQ(to_string(a.sec.rows()[0].pair), "manipulator, tool") << id;
    EXPECT_EQ(a.sec.rows()[0].values.front(), Rel::N) << id;
    EXPECT_EQ(a.sec.rows()[0].values.back(), Rel::N) << id;
  }
  // Cutting saws back and forth while pressing (arm_exert), with Figure 2.7a's stroke (its
  // (8 mm, -10 mm) is 1.3 cm long) and frequency, along the blade.
  const auto& saw = action("cut").steps[2];
  EXPECT_EQ(saw[0].name, "arm_exert");
  EXPECT_EQ(saw[1].name, "arm_move_periodic");
  EXPECT_DOUBLE_EQ(saw[1].arg("omega")->quantity()->value, 1.8);
  EXPECT_DOUBLE_EQ(saw[1].arg("a")->vector()->elements[0].value, 0.013);
  EXPECT_EQ(saw[1].arg("along")->symbol()->name, "tool");
  // Through, the blade meets what main lies on before it is lifted out of the cut.
  EXPECT_EQ(sec_of("cut"),
            "manipulator, tool : N T T T T T N\ntool, main : N N T T T N N\n"
            "tool, main_support : N N N T N N N\nmain, main_support : T T T T T T T\n");
  // Stirring takes the spoon by its handle, lifts it straight up before it carries it over main
  // (so that it meets main only from above), tips its head down 60°, goes in 4 cm under main's
  // rim by a guarded move that fails unless the spoon got 1 cm in (Table B.10: a spoon too big
  // for the cup), and circles there with Figure 2.7b's parameters.
  const auto& stir = action("stir").steps;
  EXPECT_EQ(stir[0][1].arg("from")->symbol()->name, "handle");
  EXPECT_EQ(stir[1][0].arg("target")->symbol()->name, "tool");
  EXPECT_EQ(stir[1][0].arg("pose")->symbol()->name, "initial");
  ASSERT_EQ(stir[1][2].name, "arm_rotate");
  EXPECT_DOUBLE_EQ(stir[1][2].arg("angle")->quantity()->value, 60 * M_PI / 180);
  EXPECT_EQ(stir[1][2].arg("along")->symbol()->name, "tool");
  EXPECT_EQ(stir[2][0].name, "arm_move");
  EXPECT_DOUBLE_EQ(stir[2][0].arg("offset")->vector()->elements[2].value, -0.04);
  EXPECT_DOUBLE_EQ(stir[2][0].arg("max_force")->quantity()->value, 5.0);
  EXPECT_DOUBLE_EQ(stir[2][0].arg("enter")->quantity()->value, 0.01);
  ASSERT_EQ(stir[2][1].name, "arm_move_periodic");
  const auto& circle = stir[2][1];
  EXPECT_DOUBLE_EQ(circle.arg("b")->vector()->elements[0].value, 0.03);
  EXPECT_DOUBLE_EQ(circle.arg("a")->vector()->elements[1].value, -0.05);
  EXPECT_DOUBLE_EQ(circle.arg("omega")->quantity()->value, 1.0);
}

TEST(Library, CategoriesFollowTable2_5) {
  auto sub = [](std::string_view id) { return category_to_string(action(id).category); };
  EXPECT_EQ(sub("poke"), "with_main_support / main_only");
  EXPECT_EQ(sub("push_apart"), "with_main_support / with_primary");
  EXPECT_EQ(sub("push_together"), "with_main_support / with_secondary");
  EXPECT_EQ(sub("push_from_to"), "with_main_support / with_primary_and_secondary");
  EXPECT_EQ(sub("put_on_top"), "without_main_support / primary_is_secondary_support");
  EXPECT_EQ(sub("take_down"), "without_main_support / primary_support_is_secondary");
  EXPECT_EQ(sub("pick_and_place"), "without_main_support / primary_is_secondary");
  EXPECT_EQ(sub("pour"), "with_load / unloading");
  EXPECT_EQ(sub("pipette"), "with_load / loading");
}

TEST(Library, OperatorsOfTheLibraryPutOnTopAndTakeDown) {
  EXPECT_EQ(to_string(make_operator(action("put_on_top"))),
            "operatorPutOnTop(main, primary, secondary, secondary_support) :\n"
            "  Precondition:\n"
            "    !touching(manipulator, main)\n"
            "    !touching(main, secondary)\n"
            "    touching(main, primary)\n"
            "    touching(primary, secondary)\n"
            "    touching(main, secondary_support)\n"
            "  Effect:\n"
            "    !touching(manipulator, main)\n"
            "    touching(main, secondary)\n"
            "    !touching(main, primary)\n"
            "    touching(primary, secondary)\n"
            "    !touching(main, secondary_support)\n");
  EXPECT_EQ(make_operator(action("take_down")).parameters,
            (std::vector<std::string>{"main", "primary", "secondary", "primary_support"}));
}

TEST(Library, TheStandardRobotDeclaresThePreshapesTheLibraryUses) {
  const RobotDecl& robot = library().program.robots.at("lwr_sdh");
  const auto shapes = robot.preshapes();
  for (const ActionDef& a : ontology().actions()) {
    for (const auto& step : a.steps) {
      for (const PrimitiveCall& c : step) {
        if (c.name != "hand_preshape" || !c.arg("shape")) continue;
        EXPECT_THAT(shapes, ::testing::Contains(c.arg("shape")->symbol()->name)) << a.id;
      }
    }
  }
  for (const char* d : {"d11", "d21", "d51", "d52", "d61", "d62", "d71", "d72", "d81", "d91"})
    EXPECT_NE(robot.property(d), nullptr) << d;
}

}  // namespace
}  // namespace lam
