#pragma once
// English instructions such as "Shake the bottle and put it on the tray" parsed into actions of
// the ontology with their objects (thesis 3.3.2, Table 3.4; docs/compilation.md). The grammar is
// built from the ontology — its ids, aliases and titles are the verbs — and the scene — its
// objects' names, classes and categories are the nouns; no language model.

#include <map>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "lam/core/object_class.hpp"
#include "lam/core/ontology.hpp"
#include "lam/core/role.hpp"
#include "lam/core/scene.hpp"

namespace lam::compile {

/// One action of an instruction: thesis Table 3.4's rows.
struct ParsedAction {
  std::string action;                 ///< the ontology's id
  std::string verb;                   ///< the words that named it, as written
  std::map<Role, std::string> roles;  ///< the scene objects the sentence names, by role
  /// The noun phrase each role came from ("the bottle", "it"), for the parse table.
  std::map<Role, std::string> phrases;
};

struct Instruction {
  std::string text;
  std::vector<ParsedAction> actions;  ///< in the order they are to run
};

/// An instruction the grammar cannot read: which word (1-based, 0 at the end), at which
/// character (0-based), and a sentence saying what was expected there.
class InstructionError : public std::runtime_error {
 public:
  InstructionError(int word, std::size_t offset, const std::string& message)
      : std::runtime_error(message), word_(word), offset_(offset) {}
  int word() const { return word_; }
  std::size_t offset() const { return offset_; }

 private:
  int word_;
  std::size_t offset_;
};

/// Parses `text` against the actions of `ontology` and the objects of `scene`. Throws
/// InstructionError naming the word it stopped at.
Instruction parse_instruction(std::string_view text, const Ontology& ontology, const Scene& scene,
                              const ClassLibrary& classes);

/// The prepositions the grammar knows and the role each marks ("into" → secondary), as the
/// grammar's documentation lists them.
const std::vector<std::pair<std::string, Role>>& prepositions();

}  // namespace lam::compile
