#include "lam/core/fsm.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "fixtures.hpp"

namespace lam {
namespace {

using test::rels;

TEST(MooreMachine, PutOnTopHasTheStatesInputsAndOutputsOfFigure2_13) {
  const MooreMachine m = make_fsm(test::put_on_top());
  EXPECT_EQ(m.states, 5u);  // S(1) … S(5)
  // U(1) … U(5) of thesis 2.3.1.2: the don't-care rows R2, R3 are no inputs.
  const std::vector<RolePair> inputs = {{Role::manipulator, Role::main}, {Role::main, Role::secondary},
                                        {Role::main, Role::primary},     {Role::primary, Role::secondary},
                                        {Role::main, Role::secondary_support}};
  EXPECT_EQ(m.inputs, inputs);
  // Y(1) … Y(4) of thesis 2.3.1.3; the final state has no output.
  auto names = [&](std::size_t s) {
    std::vector<std::string> out;
    for (const auto& c : m.output(s)) out.push_back(c.name);
    return out;
  };
  EXPECT_EQ(names(1), (std::vector<std::string>{"hand_preshape", "arm_move", "hand_grasp"}));
  EXPECT_EQ(names(2), (std::vector<std::string>{"arm_move"}));
  EXPECT_EQ(names(3), (std::vector<std::string>{"arm_move"}));
  EXPECT_EQ(names(4), (std::vector<std::string>{"hand_release", "arm_move"}));
  EXPECT_TRUE(m.output(5).empty());
  EXPECT_EQ(m.output(2).front().arg("target")->symbol()->name, "primary");
}

TEST(MooreMachine, TransitionsFollowEquation2_16) {
  const MooreMachine m = make_fsm(test::put_on_top());
  // U in the order of the inputs: R1, R4, R5, R6, R8.
  EXPECT_EQ(m.next_state(1, rels("TNTTT")), 2u);  // column 2 reached
  EXPECT_EQ(m.next_state(1, rels("NNTTT")), 1u);  // still column 1: the loop transition
  EXPECT_EQ(m.next_state(2, rels("TNNTN")), 3u);
  EXPECT_EQ(m.next_state(3, rels("TTNTN")), 4u);
  EXPECT_EQ(m.next_state(4, rels("NTNTN")), 5u);
  EXPECT_EQ(m.next_state(2, rels("TTNTN")), 2u);  // column 4 is not the next column of S(2)
  EXPECT_EQ(m.next_state(5, rels("NTNTN")), 5u);  // the final state stays
}

TEST(MooreMachine, PrintsAsTextAndGraphviz) {
  const MooreMachine m = make_fsm(test::put_on_top());
  const std::string text = to_text(m);
  EXPECT_THAT(text, ::testing::HasSubstr("U(5) = R(main, secondary_support)"));
  EXPECT_THAT(text, ::testing::HasSubstr("S(1) -> S(2) when U = TNTTT"));
  const std::string dot = to_dot(m);
  EXPECT_THAT(dot, ::testing::HasSubstr("digraph \"put_on_top\""));
  EXPECT_THAT(dot, ::testing::HasSubstr("S4 -> S5"));
  EXPECT_THAT(dot, ::testing::HasSubstr("S5 [label=\"S(5)\\nNTNTN\", peripheries=2]"));
}

}  // namespace
}  // namespace lam
