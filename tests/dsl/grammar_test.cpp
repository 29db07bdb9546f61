// Every construct of the .act grammar (docs/dsl.md), parsed and lowered to the core model.

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "lam/dsl/load.hpp"

namespace lam::dsl {
namespace {

using ::testing::HasSubstr;

LoadResult load(std::string_view text) {
  LoadOptions options;
  options.act_path = {"actions", "robots"};
  return load_source(text, "test.act", options);
}

std::string all_diagnostics(const LoadResult& r) {
  std::string out;
  for (const Diagnostic& d : r.diagnostics) out += format(d);
  return out;
}

constexpr std::string_view kPoke = R"(
// a comment in the other style
action tap "Tap" aka dab, touch {   # title and aliases
  category with_main_support / main_only
  roles manipulator, main, main_support
  sec {
    manipulator, main  : N T N; main, main_support : T T T
  }
  primitives {
    1: hand_preshape(power), arm_move(main, offset = (0, 0, 8 cm)),
       arm_move(main, offset = (4 cm, -3cm, 0), yaw = 90 deg, duration = 1500 ms)
    2: arm_move(free)
  }
  rules {
    manipulator, main  : 2, 4
    main, main_support : 8, 9
  }
  pre { !touching(main, manipulator) }
  effect { touching(main, main_support) }
  param shift = (1, 2, 3) mm
  param speed = 0.5 m/s
}
)";

TEST(Grammar, AnActionWithEveryItem) {
  const LoadResult r = load(kPoke);
  ASSERT_TRUE(r.ok()) << all_diagnostics(r);
  const ActionDef* a = r.program.ontology.find("dab");
  ASSERT_NE(a, nullptr);
  EXPECT_EQ(a->id, "tap");
  EXPECT_EQ(a->title, "Tap");
  EXPECT_EQ(a->aliases, (std::vector<std::string>{"dab", "touch"}));
  EXPECT_EQ(a->category, (std::vector<std::string>{"with_main_support", "main_only"}));
  ASSERT_EQ(a->roles.size(), 3u);
  EXPECT_EQ(a->sec.rows().size(), 2u);
  EXPECT_EQ(to_string(a->sec), "manipulator, main : N T N\nmain, main_support : T T T\n");
  ASSERT_EQ(a->steps.size(), 2u);
  ASSERT_EQ(a->steps[0].size(), 3u);
  EXPECT_EQ(a->steps[0][0].arg("shape")->symbol()->name, "power");
  const Vector& offset = *a->steps[0][1].arg("offset")->vector();
  EXPECT_DOUBLE_EQ(offset.elements[2].value, 0.08);  // 8 cm in metres
  const Vector& mixed = *a->steps[0][2].arg("offset")->vector();
  EXPECT_DOUBLE_EQ(mixed.elements[0].value, 0.04);
  EXPECT_DOUBLE_EQ(mixed.elements[1].value, -0.03);  // "-3cm": a unit directly after the number
  EXPECT_EQ(mixed.elements[2].dimension, Dimension::none);
  EXPECT_NEAR(a->steps[0][2].arg("yaw")->quantity()->value, 1.5707963, 1e-6);
  EXPECT_DOUBLE_EQ(a->steps[0][2].arg("duration")->quantity()->value, 1.5);
  ASSERT_NE(a->rules_for({Role::main_support, Role::main}), nullptr);
  EXPECT_EQ(a->rules_for({Role::manipulator, Role::main})->rules, (std::vector<int>{2, 4}));
  EXPECT_EQ(a->pre, (std::vector<Literal>{{false, "main", "manipulator"}}));
  EXPECT_EQ(a->effect, (std::vector<Literal>{{true, "main", "main_support"}}));
  const Vector& shift = *a->params.at("shift").vector();  // a unit after the parenthesis
  EXPECT_DOUBLE_EQ(shift.elements[2].value, 0.003);
  EXPECT_EQ(a->params.at("speed").quantity()->dimension, Dimension::velocity);
}

TEST(Grammar, ClassesRobotsScenesTasksAndGoals) {
  const LoadResult r = load(R"(
class fruit { grasp = power; friction = 0.6 }
class plum : fruit { shape = sphere(radius = 2.5 cm); mass = 40 g; color = "purple \"dark\"" }
class tray { shape = box(size = (30, 20, 2) cm); mass = 1 kg }
class kitchen_table { shape = box(size = (1.6 m, 1.2 m, 4 cm)) }
robot arm_bot {
  arm = some_arm(urdf = "arm.urdf")
  base = (0, 0, 0.1)
  preshape = power(q = (60, -30, 30) deg)
  d11 = 6 cm
}
action tap {
  category with_main_support / main_only
  roles manipulator, main, main_support
  sec { manipulator, main : N T N
        main, main_support : T T T }
  primitives { 1: arm_move(main)
               2: arm_move(goal) }
  param shift = (1 cm, 0, 0)
}
scene fruit_bowl {
  robot arm_bot at (0, 0, 0)
  object p1 : plum at (0.5, 0.1) yaw 30 deg { mass = 50 g }
  object t1 : tray at (0.4, -0.2, 0.01)
  noise = 2 mm
  seed = 4
}
task snack in fruit_bowl {
  tap(main = p1, goal = (0.5, 0.2))
  tap(main = p1, main_support = t1, shift = (0, 1 cm, 0))
  fault when action 1 column 2 : move(p1, by = (5 cm, 0, 0))
  fault when time 2.5 s : snatch()
  fault when action 2 : remove(p1)
}
goal eaten in fruit_bowl { !touching(p1, t1); touching(p1, table) }
)");
  ASSERT_TRUE(r.ok()) << all_diagnostics(r);
  const Program& p = r.program;
  EXPECT_TRUE(p.classes.is_a("plum", "fruit"));
  EXPECT_EQ(p.classes.property("plum", "grasp")->symbol()->name, "power");  // inherited
  EXPECT_EQ(p.classes.property("plum", "color")->text()->text, "purple \"dark\"");
  EXPECT_DOUBLE_EQ(p.classes.property("tray", "shape")->call()->arg("size")->vector()->elements[0].value, 0.3);
  const RobotDecl& robot = p.robots.at("arm_bot");
  EXPECT_EQ(robot.preshapes(), (std::vector<std::string>{"power"}));
  EXPECT_EQ(robot.property("arm")->call()->arg("urdf")->text()->text, "arm.urdf");

  const Scene& scene = p.scenes.at("fruit_bowl");
  EXPECT_EQ(scene.robot, "arm_bot");
  ASSERT_EQ(scene.objects.size(), 3u);  // p1, t1 and the implicit table
  EXPECT_EQ(scene.objects[0].at, (std::vector<double>{0.5, 0.1}));
  EXPECT_NEAR(*scene.objects[0].yaw, 0.5235988, 1e-6);
  EXPECT_DOUBLE_EQ(scene.objects[0].overrides.at("mass").quantity()->value, 0.05);
  EXPECT_EQ(scene.objects[2].name, "table");
  EXPECT_DOUBLE_EQ(scene.objects[2].at[2], -0.02);  // its top face at z = 0
  EXPECT_DOUBLE_EQ(scene.properties.at("noise").quantity()->value, 0.002);

  const Task& task = *p.find_task("snack");
  ASSERT_EQ(task.invocations.size(), 2u);
  EXPECT_EQ(task.invocations[0].roles.at(Role::main), "p1");
  EXPECT_TRUE(task.invocations[0].params.count("goal"));
  EXPECT_EQ(task.invocations[1].roles.at(Role::main_support), "t1");
  ASSERT_EQ(task.faults.size(), 3u);
  EXPECT_EQ(task.faults[0].when.action, 1);
  EXPECT_EQ(task.faults[0].when.column, 2);
  EXPECT_EQ(task.faults[0].operation.name, "move");
  EXPECT_DOUBLE_EQ(*task.faults[1].when.time, 2.5);
  EXPECT_FALSE(task.faults[2].when.column);
  ASSERT_EQ(p.goals.size(), 1u);
  EXPECT_EQ(p.goals[0].literals, (std::vector<Literal>{{false, "p1", "t1"}, {true, "p1", "table"}}));
}

TEST(Grammar, TwoRolesBoundToOneObjectMustHaveAgreeingRows) {
  const LoadResult r = load(R"(
import "std.act"
scene s { object a : red_apple at (0.5, 0); object b : box at (0.6, 0.3) }
task ok in s { pick_and_place(main = a, primary = table, secondary = table, goal = (0.5, 0.2)) }
task wrong in s { pick_and_place(main = a, primary = table, secondary = b) }
task same in s { put_on_top(main = a, primary = table, secondary = table) }
)");
  const std::string text = all_diagnostics(r);
  EXPECT_THAT(text, HasSubstr("test.act:5:61: error: pick_and_place declares primary and secondary the same "
                              "object, but they are bound to table and b"));
  EXPECT_THAT(text, HasSubstr("test.act:6:56: error: primary and secondary are both bound to table, but row "
                              "'primary, secondary' relates them"));
  EXPECT_EQ(error_count(r.diagnostics), 2u) << text;
}

TEST(Grammar, SupportRolesMayBeLeftOutButOthersMayNot) {
  const LoadResult r = load(R"(
import "std.act"
scene s { object k : yellow_knife at (0.4, 0.2); object c : cucumber at (0.5, 0) }
task t in s { cut(tool = k, main = c); cut(main = c) }
)");
  EXPECT_EQ(error_count(r.diagnostics), 1u) << all_diagnostics(r);
  EXPECT_THAT(all_diagnostics(r), HasSubstr("test.act:4:40: error: cut needs the role bound: tool"));
}

TEST(Grammar, PreconditionsAddedToAnActionDefinedElsewhere) {
  // What lamrun plan --learn writes; the item may come before the action's own file is read.
  const LoadResult r = load(R"(
pre put_on_top { !touching(other, secondary); !touching(main, secondary) }
import "std.act"
pre put_on_top { !touching(other, secondary) }
)");
  ASSERT_TRUE(r.ok()) << all_diagnostics(r);
  const ActionDef* put = r.program.ontology.find("put_on_top");
  ASSERT_NE(put, nullptr);
  // The action's own `pre` has none; one said twice is there once.
  EXPECT_EQ(put->pre, (std::vector<Literal>{{false, "other", "secondary"}, {false, "main", "secondary"}}));
}

TEST(Diagnostics, TheFormatIsPathLineColumnThenTheLineAndACaret) {
  const Diagnostic d{Diagnostic::Severity::error, "a.act", 3, 7, "unknown role 'mian'", "  ab\tmian, x : N"};
  EXPECT_EQ(format(d), "a.act:3:7: error: unknown role 'mian'\n  ab\tmian, x : N\n    \t ^\n");
  const Diagnostic whole{Diagnostic::Severity::error, "missing.act", 0, 0, "cannot open the file", {}};
  EXPECT_EQ(format(whole), "missing.act: error: cannot open the file\n");
}

TEST(Diagnostics, ColumnsCountCharactersNotBytes) {
  const LoadResult r = load("# é\nclass ü { mass = 1 kg }\nclass x { colr = 1 }\n");
  ASSERT_EQ(r.diagnostics.size(), 2u) << all_diagnostics(r);
  EXPECT_EQ(r.diagnostics[0].line, 2);
  EXPECT_EQ(r.diagnostics[0].column, 7);  // after "class ", at the ü
  EXPECT_EQ(r.diagnostics[1].line, 3);
  EXPECT_EQ(r.diagnostics[1].column, 11);
}

}  // namespace
}  // namespace lam::dsl
