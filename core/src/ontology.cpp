#include "lam/core/ontology.hpp"

#include <algorithm>
#include <stdexcept>

namespace lam {

void Ontology::add(ActionDef action) {
  std::vector<std::string> keys{action.id};
  keys.insert(keys.end(), action.aliases.begin(), action.aliases.end());
  for (const std::string& key : keys) {
    if (index_.count(key)) throw std::invalid_argument("'" + key + "' already names an action");
  }
  for (const std::string& key : keys) index_.emplace(key, actions_.size());
  actions_.push_back(std::move(action));
}

void Ontology::add_preconditions(std::string_view id_or_alias, const std::vector<Literal>& literals) {
  auto it = index_.find(id_or_alias);
  if (it == index_.end()) throw std::invalid_argument("no action '" + std::string(id_or_alias) + "'");
  std::vector<Literal>& pre = actions_[it->second].pre;
  for (const Literal& l : literals)
    if (std::find(pre.begin(), pre.end(), l) == pre.end()) pre.push_back(l);
}

const ActionDef* Ontology::find(std::string_view id_or_alias) const {
  auto it = index_.find(id_or_alias);
  return it == index_.end() ? nullptr : &actions_[it->second];
}

std::vector<std::string> Ontology::names() const {
  std::vector<std::string> out;
  for (const auto& [name, i] : index_) out.push_back(name);
  return out;
}

std::vector<const ActionDef*> Ontology::in_category(std::span<const std::string> path) const {
  std::vector<const ActionDef*> out;
  for (const ActionDef& a : actions_) {
    if (std::equal(a.category.begin(), a.category.end(), path.begin(), path.end()))
      out.push_back(&a);
  }
  return out;
}

}  // namespace lam
