#pragma once
// The scene analysis of a compilation (thesis 3.3.2, "Analyze the scene"; docs/compilation.md):
// the objects an instruction names checked against what is perceived, and the roles it leaves
// out found from what the objects rest on.

#include <map>
#include <stdexcept>
#include <string>
#include <vector>

#include "lam/compile/instruction.hpp"

namespace lam::compile {

/// What perception reports of the scene: each object's class and what it rests on.
struct SceneFacts {
  std::map<std::string, std::string> classes;   ///< object → class
  std::map<std::string, std::string> rests_on;  ///< object → the object under it
};

/// An instruction that names objects but cannot be bound to the action's roles.
class BindingError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// The objects of each action of `instruction`, by role. A role the sentence leaves out is found
/// as the engine finds supports (thesis 2.1.1): primary, where main is lifted from, is what main
/// rests on (in the categories without main support and with load); a support is what its object
/// rests on; a role declared the same as another shares its object. After an action that sets
/// main down on a secondary, main rests there for the actions that follow. Throws BindingError
/// for a role that stays unbound, saying how to name it.
std::vector<std::map<Role, std::string>> bind_instruction(const Instruction& instruction, const Ontology& ontology,
                                                          SceneFacts facts);

/// The roles an invocation names: the bound ones that are neither a support (the engine finds
/// those when the action starts, where the object is then) nor declared the same as another.
std::map<Role, std::string> invoked_roles(const ActionDef& action, const std::map<Role, std::string>& bound);

}  // namespace lam::compile
