#include "lam/core/validation.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "fixtures.hpp"

namespace lam {
namespace {

using ::testing::HasSubstr;
using test::rels;
using W = Violation::Where;

std::vector<Violation> errors(const ActionDef& a) {
  std::vector<Violation> out;
  for (const Violation& v : validate_action(a)) {
    if (!v.warning) out.push_back(v);
  }
  return out;
}

/// The single error of an action, checked to be the only one.
Violation only_error(const ActionDef& a) {
  const auto e = errors(a);
  EXPECT_EQ(e.size(), 1u);
  if (e.size() != 1)
    for (const auto& v : e) ADD_FAILURE() << "error: " << v.message;
  return e.empty() ? Violation{} : e.front();
}

TEST(Validation, ThesisActionsAreValid) {
  EXPECT_TRUE(validate_action(test::put_on_top()).empty());
  EXPECT_TRUE(validate_action(test::take_down()).empty());
  EXPECT_TRUE(validate_action(test::cut()).empty());
}

TEST(Validation, Constraint3TheHandIsFreeAtTheStart) {
  ActionDef a = test::put_on_top();
  auto rows = a.sec.rows();
  rows[0].values = rels("TTTTN");
  a.sec = SecMatrix(rows);
  bool found = false;
  for (const Violation& v : errors(a)) {
    if (v.message.find("constraint 3") == std::string::npos) continue;
    found = true;
    EXPECT_EQ(v.where, W::cell);
    EXPECT_EQ(v.index, 0);
    EXPECT_EQ(v.column, 0);
    EXPECT_THAT(v.message, HasSubstr("action put_on_top: row 'manipulator, main', column 1"));
  }
  EXPECT_TRUE(found);
}

TEST(Validation, Constraint2TheHandTouchesOnlyTheMainObject) {
  ActionDef a = test::put_on_top();
  auto rows = a.sec.rows();
  rows[1].values = rels("NNTNN");  // manipulator touches secondary in column 3
  a.sec = SecMatrix(rows);
  const Violation v = only_error(a);
  EXPECT_EQ(v.where, W::cell);
  EXPECT_EQ(v.index, 1);
  EXPECT_EQ(v.column, 2);
  EXPECT_THAT(v.message, HasSubstr("row 'manipulator, secondary', column 3"));
  EXPECT_THAT(v.message, HasSubstr("constraint 2"));
}

TEST(Validation, Constraint2InAToolActionTheHandHoldsTheToolThroughout) {
  ActionDef a = test::cut();
  auto rows = a.sec.rows();
  rows[0].values = rels("NTNTN");
  a.sec = SecMatrix(rows);
  bool found = false;
  for (const Violation& v : errors(a)) {
    if (v.message.find("holds the tool throughout") != std::string::npos) {
      found = true;
      EXPECT_EQ(v.column, 2);
    }
  }
  EXPECT_TRUE(found);
}

TEST(Validation, Constraint4SomeRelationMustChange) {
  ActionDef a;
  a.id = "still";
  a.category = {"with_main_support", "main_only"};
  a.roles = {{Role::manipulator, {}}, {Role::main, {}}, {Role::main_support, {}}};
  a.sec = SecMatrix({test::row(Role::manipulator, Role::main, "NN"), test::row(Role::main, Role::main_support, "TT")});
  a.steps = {{test::call("arm_move", "main")}};
  bool found = false;
  for (const Violation& v : errors(a)) found = found || v.message.find("constraint 4") != std::string::npos;
  EXPECT_TRUE(found);
}

TEST(Validation, ConsecutiveColumnsMustDiffer) {
  ActionDef a = test::put_on_top();
  std::vector<SecRow> rows = a.sec.rows();
  for (SecRow& r : rows) r.values.insert(r.values.begin() + 1, r.values[1]);  // repeat column 2
  a.sec = SecMatrix(rows);
  a.steps.insert(a.steps.begin() + 1, {test::call("arm_move", "main")});
  const Violation v = only_error(a);
  EXPECT_EQ(v.where, W::column);
  EXPECT_EQ(v.column, 2);
  EXPECT_THAT(v.message, HasSubstr("columns 2 and 3 are the same state"));
}

TEST(Validation, EveryRowHasTheSameLength) {
  ActionDef a = test::put_on_top();
  auto rows = a.sec.rows();
  rows[4].values = rels("TTNN");
  a.sec = SecMatrix(rows);
  const Violation v = only_error(a);
  EXPECT_EQ(v.where, W::row);
  EXPECT_EQ(v.index, 4);
  EXPECT_THAT(v.message, HasSubstr("row 'main, primary' has 4 columns, but row 'manipulator, main' has 5"));
}

TEST(Validation, PrimaryMustSeparateFromMain) {
  ActionDef a = test::put_on_top();
  auto rows = a.sec.rows();
  rows[4].values = rels("TTTTT");
  rows[6].values = rels("TTTTT");
  a.sec = SecMatrix(rows);
  bool found = false;
  for (const Violation& v : errors(a)) {
    if (v.message.find("separates from the primary") != std::string::npos) {
      found = true;
      EXPECT_EQ(v.index, 4);
    }
  }
  EXPECT_TRUE(found);
}

TEST(Validation, SecondaryMustJoinMain) {
  ActionDef a = test::put_on_top();
  auto rows = a.sec.rows();
  rows[3].values = rels("NNNTN");
  a.sec = SecMatrix(rows);
  const Violation v = only_error(a);
  EXPECT_EQ(v.index, 3);
  EXPECT_THAT(v.message, HasSubstr("joins the secondary object"));
}

TEST(Validation, ASupportTouchesItsObjectThroughout) {
  ActionDef a = test::cut();
  auto rows = a.sec.rows();
  rows[2].values = rels("TTNTT");
  a.sec = SecMatrix(rows);
  const Violation v = only_error(a);
  EXPECT_EQ(v.index, 2);
  EXPECT_THAT(v.message, HasSubstr("row 'main, main_support' must be constantly T"));
}

TEST(Validation, RowsOfTheSameObjectPairMustAgree) {
  ActionDef a = test::put_on_top();
  auto rows = a.sec.rows();
  rows[6].values = rels("TTNNT");  // R8 no longer equal to R5 although secondary_support = primary
  a.sec = SecMatrix(rows);
  bool found = false;
  for (const Violation& v : errors(a)) {
    if (v.message.find("describe the same object pair") == std::string::npos) continue;
    found = true;
    EXPECT_EQ(v.where, W::cell);
    EXPECT_EQ(v.index, 6);
    EXPECT_EQ(v.column, 4);
  }
  EXPECT_TRUE(found);
}

TEST(Validation, UndeclaredRolesInRowsAreReported) {
  ActionDef a = test::put_on_top();
  auto rows = a.sec.rows();
  rows.push_back(test::row(Role::main, Role::tool, "NNNNN"));
  a.sec = SecMatrix(rows);
  const Violation v = only_error(a);
  EXPECT_EQ(v.where, W::row);
  EXPECT_EQ(v.index, 7);
  EXPECT_THAT(v.message, HasSubstr("uses role 'tool', which the action does not declare"));
}

TEST(Validation, SameObjectDeclarationsNameDeclaredRoles) {
  ActionDef a = test::put_on_top();
  a.roles.back().same_as = Role::load;
  bool found = false;
  for (const Violation& v : errors(a)) {
    if (v.message.find("'secondary_support = load' names role 'load'") != std::string::npos) {
      found = true;
      EXPECT_EQ(v.where, W::role);
      EXPECT_EQ(v.index, 4);
    }
  }
  EXPECT_TRUE(found);
}

TEST(Validation, EveryTransitionNeedsAPrimitive) {
  ActionDef a = test::put_on_top();
  a.steps[2].clear();
  const Violation v = only_error(a);
  EXPECT_EQ(v.where, W::action);
  EXPECT_EQ(v.column, 2);
  EXPECT_THAT(v.message, HasSubstr("transition 3 -> 4 has no primitive"));
}

TEST(Validation, StepsBeyondTheLastTransitionAreReported) {
  ActionDef a = test::put_on_top();
  a.steps.push_back({test::call("hand_release")});
  const Violation v = only_error(a);
  EXPECT_EQ(v.where, W::step);
  EXPECT_EQ(v.index, 4);
  EXPECT_THAT(v.message, HasSubstr("step 5 is beyond the last transition (4 -> 5)"));
}

TEST(Validation, RulesComeFromTable2_3AndFitTheRow) {
  ActionDef a = test::put_on_top();
  a.rules[0].rules = {1, 7};
  a.rules[1].rules = {2};
  a.rules[2].rules = {12};
  const auto e = errors(a);
  ASSERT_EQ(e.size(), 3u);
  EXPECT_THAT(e[0].message, HasSubstr("rule 7 is for relations between objects"));
  EXPECT_THAT(e[1].message, HasSubstr("rule 2 is for the hand's relations"));
  EXPECT_THAT(e[2].message, HasSubstr("rule 12 does not exist"));
  EXPECT_EQ(e[2].index, 2);
}

TEST(Validation, CategoriesOfTable2_5ConstrainTheRoles) {
  ActionDef a = test::put_on_top();
  a.category = {"with_main_support", "main_only"};
  bool found = false;
  for (const Violation& v : errors(a)) found = found || v.message.find("needs a main_support role") != std::string::npos;
  EXPECT_TRUE(found);

  a = test::put_on_top();
  a.category = {"without_main_support", "primary_support_is_secondary"};
  const Violation v = only_error(a);
  EXPECT_EQ(v.where, W::category);
  EXPECT_THAT(v.message, HasSubstr("needs 'primary_support = secondary'"));

  a.category = {"without_main_supp"};
  const Violation top = only_error(a);
  EXPECT_THAT(top.message, HasSubstr("did you mean 'without_main_support'?"));
}

TEST(Validation, AnUnknownSubCategoryIsAWarningWithASuggestion) {
  ActionDef a = test::put_on_top();
  a.category = {"without_main_support", "primary_is_secondary_suport"};
  const auto all = validate_action(a);
  ASSERT_EQ(all.size(), 1u);
  EXPECT_TRUE(all[0].warning);
  EXPECT_THAT(all[0].message, HasSubstr("did you mean 'primary_is_secondary_support'?"));
}

}  // namespace
}  // namespace lam
