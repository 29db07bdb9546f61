#include "lam/core/sec_extraction.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "fixtures.hpp"

namespace lam {
namespace {

using test::rels;

TEST(SecExtraction, RepeatedColumnsAreDropped) {
  RelationSeries series;
  series.pairs = {{Role::manipulator, Role::main}, {Role::main, Role::primary}};
  for (const char* sample : {"NT", "NT", "NT", "TT", "TT", "TN", "TN", "TN", "NN", "NN"})
    series.samples.push_back(rels(sample));
  const SecMatrix sec = extract_sec(series);
  ASSERT_EQ(sec.columns(), 4u);
  EXPECT_EQ(sec.rows()[0].values, rels("NTTN"));
  EXPECT_EQ(sec.rows()[1].values, rels("TTNN"));
}

TEST(SecExtraction, AnObservedPutOnTopMatchesItsDefinition) {
  const ActionDef def = test::put_on_top();
  RelationSeries series;
  for (const SecRow& r : def.sec.rows()) series.pairs.push_back(r.pair);
  for (std::size_t c = 0; c < def.sec.columns(); ++c) {
    std::vector<Rel> column = def.sec.column(c);
    for (Rel& v : column) {
      if (v == Rel::Any) v = Rel::N;  // the hand never touches primary or secondary
    }
    for (int repeat = 0; repeat < 3; ++repeat) series.samples.push_back(column);
  }
  const SecComparison cmp = compare_sec(def.sec, extract_sec(series));
  EXPECT_TRUE(cmp.equal);
  EXPECT_TRUE(cmp.differences.empty());
}

TEST(SecComparison, DifferencesNameRowAndColumn) {
  const ActionDef def = test::put_on_top();
  std::vector<SecRow> rows = def.sec.rows();
  rows[4].values = rels("TTTNN");
  const SecComparison cmp = compare_sec(def.sec, SecMatrix(rows));
  EXPECT_FALSE(cmp.equal);
  EXPECT_THAT(cmp.differences, ::testing::ElementsAre("row 'main, primary', column 3: expected N, observed T"));
}

TEST(SecComparison, RowsAreMatchedByPairInAnyOrder) {
  const ActionDef def = test::put_on_top();
  std::vector<SecRow> rows(def.sec.rows().rbegin(), def.sec.rows().rend());
  for (SecRow& r : rows) std::swap(r.pair.a, r.pair.b);
  EXPECT_TRUE(compare_sec(def.sec, SecMatrix(rows)).equal);
}

TEST(SecComparison, ADifferentNumberOfColumnsIsADifference) {
  const ActionDef def = test::put_on_top();
  std::vector<SecRow> rows = def.sec.rows();
  for (SecRow& r : rows) r.values.pop_back();
  const SecComparison cmp = compare_sec(def.sec, SecMatrix(rows));
  EXPECT_FALSE(cmp.equal);
  EXPECT_THAT(cmp.differences.front(), ::testing::HasSubstr("5 columns, the observation 4"));
}

}  // namespace
}  // namespace lam
