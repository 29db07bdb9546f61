// Lowering checks a primitive's arguments by their parameters' kinds, not by the primitive's name
// (docs/plugins.md): a plugin primitive with a frame or a grasp-type parameter is checked as
// arm_move's `from` and hand_preshape's `shape` are.

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "error_lines.hpp"
#include "lam/dsl/load.hpp"

namespace lam::dsl {
namespace {

using ::testing::ElementsAre;
using ::testing::HasSubstr;

/// A plugin's primitive: `wave(style = GRASP TYPE, at = FRAME)`.
PrimitiveSignature wave() {
  ParamSpec style = make_param("style", ParamKind::grasp_type, Dimension::none, "the hand's posture");
  ParamSpec at = make_param("at", ParamKind::frame, Dimension::none, "where on the target");
  at.default_value = Value{Symbol{"center"}};
  return {"wave", "wave at an object", {make_param("target", ParamKind::role), style, at}};
}

/// The errors of an action whose first column is `column`, run on the apple by the task, as
/// "LINE:COL: MESSAGE". The apple's class is `apple_class`.
std::vector<std::string> errors(const std::string& column, const std::string& apple_class = "red_apple") {
  LoadOptions options;
  options.act_path = {"actions", "robots"};
  options.primitives.add(wave());
  const std::string text =
      "import \"std.act\"\n"
      "class flicked_apple : red_apple { grasp = flick }\n"
      "action greet {\n"
      "  category with_main_support / main_only\n"
      "  roles manipulator, main, main_support\n"
      "  sec {\n    manipulator, main : N T N\n    main, main_support : T T T\n  }\n"
      "  primitives {\n    1: " + column + "\n    2: arm_move(free)\n  }\n"
      "}\n"
      "scene s {\n  robot lwr_sdh\n  object apple : " + apple_class + " at (0.5, 0)\n}\n"
      "task t in s {\n  greet(main = apple)\n}\n";
  const LoadResult r = load_source(text, "greet.act", options);
  return error_lines(r);
}

TEST(ParameterKinds, AGraspTypeParameterIsCheckedAgainstTheRobotWhereItIsWritten) {
  EXPECT_THAT(errors("wave(main, style = power)"), ElementsAre());
  const auto e = errors("wave(main, style = karate)");
  ASSERT_EQ(e.size(), 1u);
  EXPECT_THAT(e[0], HasSubstr("11:19: grasp type 'karate' is not one of robot lwr_sdh's"));
}

TEST(ParameterKinds, AGraspTypeParameterLeftOutIsTheHandledObjectsClassGrasp) {
  // red_apple's class grasp is one lwr_sdh has: nothing to say.
  EXPECT_THAT(errors("wave(main)"), ElementsAre());
  const auto e = errors("wave(main)", "flicked_apple");
  ASSERT_EQ(e.size(), 1u);
  EXPECT_THAT(e[0], HasSubstr("greet grasps apple with its grasp type 'flick', which robot lwr_sdh does not declare"));
}

TEST(ParameterKinds, AFrameParameterNamesAFrameOfTheShapesOrOfAClass) {
  EXPECT_THAT(errors("wave(main, at = top)"), ElementsAre());
  EXPECT_THAT(errors("wave(main, at = handle)"), ElementsAre());
  const auto e = errors("wave(main, at = rim)");
  ASSERT_EQ(e.size(), 1u);
  EXPECT_THAT(e[0], HasSubstr("11:19: 'at' must be a frame: center, top, bottom"));
  EXPECT_THAT(errors("wave(main, at = 3 cm)").at(0), HasSubstr("'at' must be a frame, not a number"));
}

}  // namespace
}  // namespace lam::dsl
