#include "lam/core/planning.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "fixtures.hpp"

namespace lam {
namespace {

using ::testing::UnorderedElementsAreArray;

Literal t(std::string a, std::string b) { return {true, std::move(a), std::move(b)}; }
Literal n(std::string a, std::string b) { return {false, std::move(a), std::move(b)}; }

TEST(PlanningOperator, PutOnTopGivesOperatorPutOnTopAsPrintedInThesis4_2) {
  const PlanningOperator op = make_operator(test::put_on_top());
  EXPECT_EQ(op.name, "operatorPutOnTop");
  EXPECT_EQ(op.parameters, (std::vector<std::string>{"main", "primary", "secondary", "secondary_support"}));
  EXPECT_THAT(op.preconditions,
              UnorderedElementsAreArray({n("manipulator", "main"), t("main", "primary"), t("primary", "secondary"),
                                         t("main", "secondary_support"), n("main", "secondary")}));
  EXPECT_THAT(op.effects,
              UnorderedElementsAreArray({n("manipulator", "main"), n("main", "primary"), t("main", "secondary"),
                                         t("primary", "secondary"), n("main", "secondary_support")}));
}

TEST(PlanningOperator, TakeDownGivesOperatorTakeDown) {
  const PlanningOperator op = make_operator(test::take_down());
  EXPECT_EQ(op.name, "operatorTakeDown");
  EXPECT_EQ(op.parameters, (std::vector<std::string>{"main", "primary", "secondary", "primary_support"}));
  // As printed in thesis 4.2, except the primary_support literals: the thesis prints them as in
  // put on top, but primary_support = secondary (Figure 2.3: R7 = R4), so they follow
  // touching(main, secondary). docs/ontology.md explains.
  EXPECT_THAT(op.preconditions,
              UnorderedElementsAreArray({n("manipulator", "main"), t("main", "primary"), t("primary", "secondary"),
                                         n("main", "primary_support"), n("main", "secondary")}));
  EXPECT_THAT(op.effects,
              UnorderedElementsAreArray({n("manipulator", "main"), n("main", "primary"), t("main", "secondary"),
                                         t("primary", "secondary"), t("main", "primary_support")}));
}

TEST(PlanningOperator, TheGeneralOperatorHoldsForEveryAction) {
  const PlanningOperator general = general_operator();
  EXPECT_EQ(general.name, "operatorAction");
  EXPECT_EQ(general.parameters, (std::vector<std::string>{"main", "primary", "secondary"}));
  for (const ActionDef& a : {test::put_on_top(), test::take_down()}) {
    const PlanningOperator op = make_operator(a);
    for (const Literal& l : general.preconditions)
      EXPECT_THAT(op.preconditions, ::testing::Contains(l)) << a.id << " " << to_string(l);
    for (const Literal& l : general.effects)
      EXPECT_THAT(op.effects, ::testing::Contains(l)) << a.id << " " << to_string(l);
  }
}

TEST(PlanningOperator, ExtraPreconditionsAndEffectsAreAppended) {
  ActionDef a = test::put_on_top();
  a.pre.push_back(n("secondary", "main_support"));
  const PlanningOperator op = make_operator(a);
  EXPECT_EQ(op.preconditions.back(), n("secondary", "main_support"));
  EXPECT_EQ(to_string(op.preconditions.back()), "!touching(secondary, main_support)");
}

TEST(PlanningOperator, NamesAreUpperCamelCase) {
  EXPECT_EQ(operator_name("put_on_top"), "operatorPutOnTop");
  EXPECT_EQ(operator_name("take_down"), "operatorTakeDown");
  EXPECT_EQ(operator_name("cut"), "operatorCut");
}

}  // namespace
}  // namespace lam
