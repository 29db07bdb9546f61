// Scenes are checked before anything moves (docs/dsl.md, "Scenes are checked"): objects off the
// table, resting on another's edge, or beyond the reach of the robot the task runs on, and goals
// off the table or out of reach, each reported at the object's or the goal's line and column.

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "error_lines.hpp"
#include "lam/dsl/load.hpp"

namespace lam::dsl {
namespace {

using ::testing::HasSubstr;

/// The errors of a scene with these object lines and this task body, as "LINE:COL: MESSAGE".
std::vector<std::string> errors(const std::string& objects, const std::string& task = "",
                                const std::string& robot_line = "robot lwr_sdh") {
  LoadOptions options;
  options.act_path = {"actions", "robots"};
  const std::string text = "import \"std.act\"\nscene s {\n  " + robot_line + "\n" + objects + "}\n" +
                           (task.empty() ? "" : "task t in s {\n" + task + "}\n");
  const LoadResult r = load_source(text, "scene.act", options);
  return error_lines(r);
}

TEST(SceneChecks, AnObjectOffTheTableIsAnErrorAtItsPosition) {
  const auto e = errors("  object apple1 : red_apple at (2.0, 0)\n");
  ASSERT_EQ(e.size(), 1u);
  EXPECT_EQ(e[0], "4:32: apple1 at (2.00, 0.00) is off the table (its top spans x -0.30 to 1.30 m, y -0.60 to 0.60 m)");
}

TEST(SceneChecks, AnObjectOnAnotherSEdgeIsAnOverlapButStackingAndContainingAreMeant) {
  EXPECT_THAT(errors("  object a : green_apple at (0.5, 0.1)\n  object b : green_apple at (0.5, 0.14)\n").at(0),
              HasSubstr("5:29: b at (0.50, 0.14) overlaps a at (0.50, 0.10): it would rest on a's edge; move it 4.0 cm apart"));
  // On a ball it must sit on the crest; on a board anywhere over it; in a bucket inside its wall.
  EXPECT_EQ(errors("  object a : green_apple at (0.5, 0.1)\n  object b : small_cube at (0.5, 0.105)\n").size(), 0u);
  EXPECT_EQ(errors("  object board : cutting_board at (0.5, 0.1)\n  object c : cucumber at (0.5, 0.15)\n").size(), 0u);
  EXPECT_EQ(errors("  object bucket : orange_bucket at (0.5, 0.1)\n  object a : red_apple at (0.52, 0.1)\n").size(), 0u);
  EXPECT_THAT(errors("  object bucket : orange_bucket at (0.5, 0.1)\n  object a : red_apple at (0.5, 0.2)\n").at(0),
              HasSubstr("it would rest on bucket's rim"));
}

TEST(SceneChecks, TurnedObjectsSideBySideTouchWithoutOverlapping) {
  // Two 12 cm boxes turned by 30 degrees, face to face: the boxes around them would overlap.
  const double c = std::cos(M_PI / 6) * 0.12, s = std::sin(M_PI / 6) * 0.12;
  const std::string second = "  object b : box at (" + std::to_string(0.5 + c) + ", " + std::to_string(0.0 + s) + ") yaw 30 deg\n";
  EXPECT_EQ(errors("  object a : box at (0.5, 0.0) yaw 30 deg\n" + second).size(), 0u);
}

TEST(SceneChecks, ObjectsTheTaskTakesMustBeInReachOfItsRobot) {
  const std::string far = "  object far : small_cube at (0.9, 0.1)\n";
  EXPECT_TRUE(errors(far).empty()) << "an object no task takes may stand where the arm cannot go";
  const auto e = errors(far, "  poke(main = far)\n");
  ASSERT_EQ(e.size(), 1u);
  EXPECT_EQ(e[0], "4:30: far is out of reach: 0.91 m from the base of lwr_sdh, which reaches 0.85 m");
  // The robot where the scene puts it: 0.6 m from a base at (0.3, 0).
  EXPECT_TRUE(errors(far, "  poke(main = far)\n", "robot lwr_sdh at (0.3, 0, 0)").empty());
}

TEST(SceneChecks, GoalsMustBeOnTheTableAndInReach) {
  const std::string apple = "  object apple1 : red_apple at (0.5, 0)\n";
  const std::string task = "  pick_and_place(main = apple1, primary = table, secondary = table, goal = ";
  EXPECT_THAT(errors(apple, task + "(1.5, 0.2))\n").at(0), HasSubstr("7:76: goal (1.50, 0.20) is off the table"));
  EXPECT_THAT(errors(apple, task + "(0.8, 0.4))\n").at(0),
              HasSubstr("7:76: goal (0.80, 0.40) is out of reach: 0.89 m from the base of lwr_sdh, which reaches 0.85 m"));
  EXPECT_TRUE(errors(apple, task + "(0.5, 0.2))\n").empty());
}

}  // namespace
}  // namespace lam::dsl
