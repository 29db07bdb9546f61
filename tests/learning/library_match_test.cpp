// Learned primitives beside a library action's, column by column (thesis 3.2.4: Figure 3.19
// against Figure 2.2; lamrun learn --compare).

#include "lam/learning/library_match.hpp"

#include <gtest/gtest.h>

namespace lam::learning {
namespace {

PrimitiveCall call(const std::string& name, const std::string& target = {}) {
  PrimitiveCall c{name, {}};
  if (!target.empty()) c.args.push_back({"target", Value{Symbol{target}}});
  return c;
}

LearnedPrimitive found(PrimitiveType type, const std::string& target = {}) {
  LearnedPrimitive p;
  p.type = type;
  p.target = target;
  return p;
}

TEST(CompareWithTheLibrary, ColumnsAreTheSameWhereTheKindsAreInOrderAndAGoalIsTheSecondarysPlace) {
  ActionDef take_down;
  take_down.id = "take_down";
  take_down.steps = {{call("hand_preshape"), call("arm_move", "main"), call("hand_grasp")},
                     {call("arm_move", "goal"), call("arm_move", "goal")},
                     {call("hand_release"), call("arm_move", "free")}};
  const std::vector<std::vector<LearnedPrimitive>> learned{
      {found(PrimitiveType::hand_preshape), found(PrimitiveType::arm_move, "main"), found(PrimitiveType::hand_grasp)},
      {found(PrimitiveType::arm_move, "free"), found(PrimitiveType::arm_move, "secondary")},
      {found(PrimitiveType::hand_release)}};
  const std::vector<ColumnComparison> rows = compare_primitives(take_down, learned);
  ASSERT_EQ(rows.size(), 3u);
  EXPECT_TRUE(rows[0].same);
  EXPECT_EQ(rows[1].library, (std::vector<std::string>{"arm_move(goal)", "arm_move(goal)"}));  // listed as written
  EXPECT_FALSE(rows[1].same);  // the hover above the goal was found as free
  EXPECT_FALSE(rows[2].same);  // the withdrawing move is missing
  std::vector<std::vector<LearnedPrimitive>> closer = learned;
  closer[1][0].target = "secondary";
  EXPECT_TRUE(compare_primitives(take_down, closer)[1].same);
  closer.pop_back();  // a library column with nothing learned for it
  EXPECT_TRUE(compare_primitives(take_down, closer)[2].learned.empty());
  EXPECT_FALSE(compare_primitives(take_down, closer)[2].same);
}

}  // namespace
}  // namespace lam::learning
