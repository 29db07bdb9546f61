#include "lam/core/primitive.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

namespace lam {
namespace {

using ::testing::HasSubstr;

Value sym(std::string s) { return Value{Symbol{std::move(s)}}; }
Value len3(double x, double y, double z) {
  return Value{Vector{{{x, Dimension::length}, {y, Dimension::length}, {z, Dimension::length}}}};
}

const std::vector<std::string> kRoles{"main", "primary", "secondary"};

TEST(PrimitiveCatalog, HasTheSevenPrimitivesOfThesis2_1_2_3) {
  const auto names = PrimitiveCatalog::standard().names();
  EXPECT_EQ(names, (std::vector<std::string>{"arm_exert", "arm_move", "arm_move_periodic", "arm_rotate",
                                             "hand_grasp", "hand_preshape", "hand_release"}));
}

TEST(BindCall, ThePositionalTargetOfArmMoveAndNamedArguments) {
  const auto catalog = PrimitiveCatalog::standard();
  PrimitiveCall out;
  const auto issues =
      bind_call(Call{"arm_move", {{"", sym("main")}, {"offset", len3(0, 0, 0.08)}}}, *catalog.find("arm_move"), kRoles, out);
  EXPECT_TRUE(issues.empty());
  ASSERT_NE(out.arg("target"), nullptr);
  EXPECT_EQ(out.arg("target")->symbol()->name, "main");
  EXPECT_EQ(out.arg("offset")->vector()->elements[2].value, 0.08);
}

TEST(PrimitiveCall, NumbersAndSymbolsAreReadWithTheirFallbacks) {
  PrimitiveCall call{"arm_move", {{"target", sym("main")}, {"duration", Value{Quantity{2.0}}}}};
  EXPECT_EQ(call.symbol("target"), "main");
  EXPECT_EQ(call.symbol("from", "center"), "center");  // not given
  EXPECT_EQ(call.symbol("duration", "none"), "none");  // no symbol
  EXPECT_DOUBLE_EQ(call.number("duration", 0.0), 2.0);
  EXPECT_DOUBLE_EQ(call.number("enter", 0.01), 0.01);
  EXPECT_DOUBLE_EQ(call.number("target", -1.0), -1.0);  // no number
}

TEST(PrimitiveCall, APrimitiveReadsTheSignaturesDefaultsForWhatTheCallLeavesOut) {
  const auto catalog = PrimitiveCatalog::standard();
  const PrimitiveCall written{"arm_move", {{"target", sym("main")}, {"duration", Value{Quantity{2.0}}}}};
  const PrimitiveCall read = with_defaults(written, *catalog.find("arm_move"));
  EXPECT_EQ(read.symbol("from"), "center");
  EXPECT_EQ(read.symbol("dmp"), "straight");
  EXPECT_DOUBLE_EQ(read.number("duration"), 2.0);  // given: kept
  EXPECT_DOUBLE_EQ(read.number("yaw"), 0.0);
  EXPECT_EQ(read.arg("max_force"), nullptr);  // no default: still absent
  EXPECT_THROW((void)read.number("max_force"), std::logic_error);
  EXPECT_EQ(written.args.size(), 2u);  // the call as written is what records keep
  const PrimitiveCall grasp = with_defaults({"hand_grasp", {}}, *catalog.find("hand_grasp"));
  EXPECT_DOUBLE_EQ(grasp.number("speed"), 0.5);
}

TEST(BindCall, AParameterThatNeedsAnotherOrExcludesOneIsReportedWhereItIsWritten) {
  const auto catalog = PrimitiveCatalog::standard();
  PrimitiveCall out;
  // bearing measures a heading: alone it would do nothing.
  auto issues = bind_call(Call{"arm_move", {{"", sym("main")}, {"bearing", sym("primary")}}}, *catalog.find("arm_move"), kRoles, out);
  ASSERT_EQ(issues.size(), 1u);
  EXPECT_EQ(issues[0].arg, 1);
  EXPECT_EQ(issues[0].message, "'bearing' needs 'heading' beside it");
  Value deg90{Quantity{M_PI / 2, Dimension::angle}};
  EXPECT_TRUE(bind_call(Call{"arm_move", {{"", sym("main")}, {"bearing", sym("primary")}, {"heading", deg90}}},
                        *catalog.find("arm_move"), kRoles, out).empty());
  // bring sets where the hand goes along a line: over would go unused. Reported at the later one.
  issues = bind_call(Call{"arm_move", {{"", sym("main")}, {"over", sym("primary")}, {"bring", sym("primary")}}},
                     *catalog.find("arm_move"), kRoles, out);
  ASSERT_EQ(issues.size(), 1u);
  EXPECT_EQ(issues[0].arg, 2);
  EXPECT_EQ(issues[0].message, "'bring' and 'over' cannot both be given: one of them would go unused");
  // arm_rotate's axis in an object's axes (along) or in the hand's or the base's (axes), not both.
  issues = bind_call(Call{"arm_rotate", {{"axis", Value{Vector{{{0, Dimension::none}, {0, Dimension::none}, {1, Dimension::none}}}}}, {"angle", deg90}, {"axes", sym("hand")}, {"along", sym("main")}}},
                     *catalog.find("arm_rotate"), kRoles, out);
  ASSERT_EQ(issues.size(), 1u);
  EXPECT_EQ(issues[0].message, "'axes' and 'along' cannot both be given: one of them would go unused");
}

TEST(BindCall, AFrameOrAxesOfTwoObjectsNamesRolesOfTheAction) {
  const auto catalog = PrimitiveCatalog::standard();
  const PrimitiveSignature& move = *catalog.find("arm_move");
  const auto call = [](std::string name, std::vector<std::string> roles) {
    Call c{std::move(name), {}};
    for (std::string& r : roles) c.args.push_back({"", sym(std::move(r))});
    return Value{CallBox(std::move(c))};
  };
  const auto issues_of = [&](const std::string& param, Value v) {
    PrimitiveCall out;
    const auto issues = bind_call(Call{"arm_move", {{"", sym("main")}, {param, std::move(v)}}}, move, kRoles, out);
    return issues.empty() ? std::string() : issues[0].message;
  };
  EXPECT_EQ(issues_of("axes", call("line", {"primary", "main"})), "");
  EXPECT_EQ(issues_of("axes", call("line", {"base", "main"})), "");
  EXPECT_EQ(issues_of("from", call("over", {"main"})), "");
  EXPECT_EQ(issues_of("axes", call("line", {"primary"})), "line(ROLE, ROLE) names 2 roles, not 1");
  EXPECT_EQ(issues_of("axes", call("lien", {"primary", "main"})), "'axes' must be world, own, hand or line(ROLE, ROLE), not 'lien(…)' (did you mean 'line'?)");
  EXPECT_EQ(issues_of("from", call("above", {"main"})), "'from' must be a frame or over(ROLE), not 'above(…)'");
  EXPECT_EQ(issues_of("axes", call("line", {"primary", "tool"})), "'tool' in line(…) is not a role of this action nor base");
  EXPECT_EQ(issues_of("from", call("over", {"base"})), "'base' in over(…) is not a role of this action");
  Value named{CallBox(Call{"over", {{"role", sym("main")}}})};
  EXPECT_EQ(issues_of("from", named), "over(ROLE) takes its roles in order, without names ('role = …')");
  // A parameter without call forms refuses a call as before.
  EXPECT_EQ(issues_of("pose", call("line", {"primary", "main"})), "'pose' must be a name, not a call");
}

TEST(BindCall, ALengthWhereALengthIsExpected) {
  const auto catalog = PrimitiveCatalog::standard();
  PrimitiveCall out;
  Value seconds{Vector{{{0, Dimension::none}, {0, Dimension::none}, {8, Dimension::time}}}};
  const auto issues = bind_call(Call{"arm_move", {{"", sym("main")}, {"offset", seconds}}}, *catalog.find("arm_move"), kRoles, out);
  ASSERT_EQ(issues.size(), 1u);
  EXPECT_EQ(issues[0].arg, 1);
  EXPECT_EQ(issues[0].message, "'offset' must be a length, not a time");
}

TEST(BindCall, UnknownParametersGetASuggestion) {
  const auto catalog = PrimitiveCatalog::standard();
  PrimitiveCall out;
  const auto issues = bind_call(Call{"arm_move", {{"", sym("main")}, {"ofset", len3(0, 0, 0)}}}, *catalog.find("arm_move"), kRoles, out);
  ASSERT_EQ(issues.size(), 1u);
  EXPECT_EQ(issues[0].message, "arm_move has no parameter 'ofset' (did you mean 'offset'?)");
}

TEST(BindCall, RequiredParametersAndRoleTargets) {
  const auto catalog = PrimitiveCatalog::standard();
  PrimitiveCall out;
  auto issues = bind_call(Call{"arm_move_periodic", {}}, *catalog.find("arm_move_periodic"), kRoles, out);
  ASSERT_EQ(issues.size(), 2u);
  EXPECT_EQ(issues[0].message, "arm_move_periodic needs 'omega'");
  issues = bind_call(Call{"arm_move", {{"", sym("tool")}}}, *catalog.find("arm_move"), kRoles, out);
  ASSERT_EQ(issues.size(), 1u);
  EXPECT_THAT(issues[0].message, HasSubstr("'tool' is not a role of this action nor one of free, goal"));
  issues = bind_call(Call{"arm_move", {{"", sym("free")}}}, *catalog.find("arm_move"), kRoles, out);
  EXPECT_TRUE(issues.empty());
}

TEST(BindCall, PositionalAfterNamedAndDuplicatesAreErrors) {
  const auto catalog = PrimitiveCatalog::standard();
  PrimitiveCall out;
  auto issues = bind_call(Call{"arm_move", {{"target", sym("main")}, {"", len3(0, 0, 0)}}}, *catalog.find("arm_move"), kRoles, out);
  ASSERT_EQ(issues.size(), 1u);
  EXPECT_EQ(issues[0].message, "a positional argument cannot follow a named one");
  issues = bind_call(Call{"arm_move", {{"", sym("main")}, {"target", sym("primary")}}}, *catalog.find("arm_move"), kRoles, out);
  ASSERT_EQ(issues.size(), 1u);
  EXPECT_EQ(issues[0].message, "'target' is given twice");
}

}  // namespace
}  // namespace lam
