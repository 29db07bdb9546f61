#pragma once
// The category tree of the ontology (thesis Table 2.5 / A.1).

#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace lam {

/// A node of the category tree. The top level has the thesis's three categories; below them
/// the sub-categories of Table 2.5 with lam's names.
struct CategoryNode {
  std::string_view name;
  std::string_view title;  ///< the thesis's wording
  std::vector<CategoryNode> children;
};

/// The tree of Table 2.5: with_main_support, without_main_support, with_load and their
/// sub-categories.
std::span<const CategoryNode> category_tree();

/// The node at a path such as {"without_main_support", "primary_is_secondary_support"}, or
/// nullptr when the path leaves the known tree.
const CategoryNode* find_category(std::span<const std::string> path);

/// "without_main_support / primary_is_secondary_support"
std::string category_to_string(std::span<const std::string> path);

}  // namespace lam
