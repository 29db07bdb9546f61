#include "lam/core/sec.hpp"

#include <gtest/gtest.h>

#include "lam/core/sec_text.hpp"

#include "fixtures.hpp"

namespace lam {
namespace {

using test::rels;

TEST(SecRow, TypesAreDerivedFromValuesAsInThesisTable2_2) {
  const ActionDef a = test::put_on_top();
  const auto& rows = a.sec.rows();
  EXPECT_EQ(rows[0].type(), RowType::variable);   // R1 manipulator, main
  EXPECT_EQ(rows[1].type(), RowType::dont_care);  // R2 manipulator, secondary
  EXPECT_EQ(rows[2].type(), RowType::dont_care);  // R3 manipulator, primary
  EXPECT_EQ(rows[3].type(), RowType::variable);   // R4 main, secondary
  EXPECT_EQ(rows[4].type(), RowType::variable);   // R5 main, primary
  EXPECT_EQ(rows[5].type(), RowType::constant);   // R6 secondary, primary
  EXPECT_EQ(rows[6].type(), RowType::variable);   // R8 main, secondary support
  EXPECT_EQ((SecRow{{Role::main, Role::primary_support}, rels("AAAAA")}.type()), RowType::absent);  // R7
}

TEST(SecRow, DontCareCellsDoNotMakeAConstantRowVariable) {
  EXPECT_EQ((SecRow{{Role::main, Role::main_support}, rels("T**T")}.type()), RowType::constant);
  EXPECT_EQ((SecRow{{Role::main, Role::primary}, rels("TT*N")}.type()), RowType::variable);
}

TEST(SecMatrix, ColumnsAndLookupByUnorderedPair) {
  const ActionDef a = test::put_on_top();
  EXPECT_EQ(a.sec.columns(), 5u);
  EXPECT_EQ(a.sec.column(2), rels("T**NNTN"));
  EXPECT_EQ(a.sec.find({Role::secondary, Role::primary}), 5);
  EXPECT_EQ(a.sec.find({Role::tool, Role::main}), -1);
}

TEST(SecMatrix, MatchingHonoursDontCares) {
  const ActionDef a = test::put_on_top();
  std::vector<SecRow> observed;
  for (const SecRow& r : a.sec.rows()) {
    SecRow o = r;
    for (Rel& v : o.values) {
      if (v == Rel::Any) v = Rel::N;
    }
    observed.push_back(o);
  }
  EXPECT_TRUE(sec_matches(a.sec, SecMatrix(observed)));
  observed[0].values[1] = Rel::N;
  EXPECT_FALSE(sec_matches(a.sec, SecMatrix(observed)));
}

TEST(Rel, LettersRoundTrip) {
  for (Rel r : {Rel::N, Rel::T, Rel::A, Rel::Any}) EXPECT_EQ(rel_from_char(to_char(r)), r);
  EXPECT_FALSE(rel_from_char('X'));
}

}  // namespace
}  // namespace lam

namespace lam {
namespace {

TEST(SecRowsText, PairsPaddedToOneWidthCellsAsLetters) {
  const SecMatrix sec({{{Role::manipulator, Role::main}, {Rel::N, Rel::T, Rel::N}},
                       {{Role::main, Role::primary}, {Rel::T, Rel::Any, Rel::A}}});
  EXPECT_EQ(sec_rows_text(sec, "  "), "  manipulator, main : N T N\n  main, primary     : T * A\n");
}

}  // namespace
}  // namespace lam
