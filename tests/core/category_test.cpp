#include "lam/core/category.hpp"

#include <gtest/gtest.h>

namespace lam {
namespace {

TEST(CategoryTree, HasTheThreeCategoriesOfTable2_5WithTheirSubCategories) {
  const auto tree = category_tree();
  ASSERT_EQ(tree.size(), 3u);
  EXPECT_EQ(tree[0].name, "with_main_support");
  EXPECT_EQ(tree[0].children.size(), 4u);
  EXPECT_EQ(tree[1].name, "without_main_support");
  EXPECT_EQ(tree[1].children.size(), 5u);
  EXPECT_EQ(tree[2].name, "with_load");
  EXPECT_EQ(tree[2].children.size(), 2u);
}

TEST(CategoryTree, PathsAreLookedUpLevelByLevel) {
  const std::vector<std::string> put_on_top{"without_main_support", "primary_is_secondary_support"};
  ASSERT_NE(find_category(put_on_top), nullptr);
  EXPECT_EQ(find_category(put_on_top)->title, "primary != secondary and primary = secondary support");
  EXPECT_EQ(find_category(std::vector<std::string>{"with_load", "pouring"}), nullptr);
  EXPECT_EQ(category_to_string(put_on_top), "without_main_support / primary_is_secondary_support");
}

}  // namespace
}  // namespace lam
