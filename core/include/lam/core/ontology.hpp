#pragma once
// The ontology: every action by id and alias, and the category tree they hang in.

#include <map>
#include <string>
#include <vector>

#include "lam/core/action.hpp"
#include "lam/core/category.hpp"

namespace lam {

class Ontology {
 public:
  /// Adds an action. Throws std::invalid_argument when its id or an alias is taken.
  void add(ActionDef action);

  /// The action with this id or alias, or nullptr.
  const ActionDef* find(std::string_view id_or_alias) const;
  /// Adds preconditions to an action (a `pre ACTION { … }` item, docs/dsl.md); those it has
  /// already are not added twice. Throws std::invalid_argument for an unknown action.
  void add_preconditions(std::string_view id_or_alias, const std::vector<Literal>& literals);
  /// Actions in the order they were added.
  const std::vector<ActionDef>& actions() const { return actions_; }
  /// Every id and alias, for did-you-mean suggestions.
  std::vector<std::string> names() const;
  /// Actions whose category path is exactly `path`.
  std::vector<const ActionDef*> in_category(std::span<const std::string> path) const;

 private:
  std::vector<ActionDef> actions_;
  std::map<std::string, std::size_t, std::less<>> index_;
};

}  // namespace lam
