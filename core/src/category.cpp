#include "lam/core/category.hpp"

namespace lam {

namespace {
const std::vector<CategoryNode>& tree() {
  static const std::vector<CategoryNode> kTree = {
      {"with_main_support",
       "Actions with main support",
       {
           {"main_only", "Actions with hand, main and main support", {}},
           {"with_primary", "Actions with hand, main, main support and primary", {}},
           {"with_secondary", "Actions with hand, main, main support and secondary", {}},
           {"with_primary_and_secondary",
            "Actions with hand, main, main support, primary and secondary",
            {}},
       }},
      {"without_main_support",
       "Actions without main support",
       {
           {"distinct_supports", "primary != secondary and primary support != secondary support", {}},
           {"shared_support", "primary != secondary and primary support = secondary support", {}},
           {"primary_is_secondary_support", "primary != secondary and primary = secondary support", {}},
           {"primary_support_is_secondary", "primary != secondary and primary support = secondary", {}},
           {"primary_is_secondary", "primary = secondary", {}},
       }},
      {"with_load",
       "Actions with load and container",
       {
           {"loading", "The relation of load and main changes from N to T (loading)", {}},
           {"unloading", "The relation of load and main changes from T to N (unloading)", {}},
       }},
  };
  return kTree;
}
}  // namespace

std::span<const CategoryNode> category_tree() { return tree(); }

const CategoryNode* find_category(std::span<const std::string> path) {
  std::span<const CategoryNode> level = tree();
  const CategoryNode* found = nullptr;
  for (const std::string& name : path) {
    found = nullptr;
    for (const CategoryNode& node : level) {
      if (node.name == name) found = &node;
    }
    if (!found) return nullptr;
    level = found->children;
  }
  return found;
}

std::string category_to_string(std::span<const std::string> path) {
  std::string out;
  for (const std::string& part : path) {
    if (!out.empty()) out += " / ";
    out += part;
  }
  return out;
}

}  // namespace lam
