#include "lam/core/did_you_mean.hpp"

#include <gtest/gtest.h>

namespace lam {
namespace {

const std::vector<std::string> kRoles{"manipulator", "main", "primary", "secondary", "main_support"};

TEST(DidYouMean, SuggestsTheClosestName) {
  EXPECT_EQ(did_you_mean("mian", kRoles), " (did you mean 'main'?)");
  EXPECT_EQ(did_you_mean("secundary", kRoles), " (did you mean 'secondary'?)");
  EXPECT_EQ(did_you_mean("manipulatr", kRoles), " (did you mean 'manipulator'?)");
}

TEST(DidYouMean, StaysQuietForUnrelatedNames) {
  EXPECT_EQ(did_you_mean("banana", kRoles), "");
  EXPECT_EQ(did_you_mean("main", kRoles), "");  // an exact name is no typo
  EXPECT_EQ(did_you_mean(std::string(1000, 'x'), kRoles), "");
}

TEST(EditDistance, CountsAdjacentSwapsAsOneEdit) {
  EXPECT_EQ(edit_distance("main", "mian"), 1u);
  EXPECT_EQ(edit_distance("", "abc"), 3u);
  EXPECT_EQ(edit_distance("kitten", "sitting"), 3u);
}

}  // namespace
}  // namespace lam
