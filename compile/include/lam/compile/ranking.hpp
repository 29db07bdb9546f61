#pragma once
// Candidate primitives for each primitive of an action to compile, and their order (thesis 3.3.2,
// Tables 3.5 and 3.6; docs/compilation.md). A candidate is an executed primitive of the database
// with the same type, the same argument (target role) and the same SEC context; candidates are
// ranked by the thesis's ten similarity levels, extended below them by the similarity of the
// objects' classes, categories and shapes.

#include <array>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "lam/compile/adt_database.hpp"
#include "lam/core/action.hpp"
#include "lam/core/object_class.hpp"
#include "lam/core/ontology.hpp"

namespace lam::compile {

/// A primitive of the template: Table 3.5's "desired primitive".
struct DesiredPrimitive {
  int column = 0;   ///< the transition from column `column` to `column` + 1, 1-based
  int index = 0;    ///< its place in the step, 1-based
  int ordinal = 0;  ///< its place among the step's primitives of its name and target, 1-based
  std::string name;
  std::string target;  ///< the role it aims at; empty for none
  std::vector<SecChange> context;
};

/// The template's primitives, step by step.
std::vector<std::vector<DesiredPrimitive>> desired_primitives(const ActionDef& action);

/// The SEC of an action as an ADT writes it (role names, cells as letters).
std::vector<adt::SecLine> sec_lines(const ActionDef& action);

/// How alike two classes are: 3 the same class, 2 the same category (the root of their class
/// tree, thesis Figure 2.15), 1 the same kind of shape with every size within a factor of 1.5,
/// 0 none of these. A class the library does not know is only ever the same as itself.
int class_similarity(const std::string& a, const std::string& b, const ClassLibrary& classes);

/// Thesis 3.3.2's level (1 best … 10) of a candidate from the same action or not, with the same
/// main, primary and secondary objects or not; 0 when it reaches none. `focus` is the role the
/// primitive aims at: for primary (secondary) the list prefers the same primary (secondary)
/// object, main and that role trading places in it.
int thesis_level(bool same_action, bool same_main, bool same_primary, bool same_secondary, Role focus);

/// The role a primitive's ranking prefers the same object for: primary or secondary when it aims
/// at one (`target`), else main.
Role focus_of(const std::string& target);

/// What a level asks, in words: "action + main + primary" (levels over 10: "category: main", …).
std::string level_text(int level, Role focus);

struct Candidate {
  const PrimitiveExample* example = nullptr;
  /// 1–10: the thesis's levels with the same classes; 11–20 the same list with the same
  /// categories, 21–30 with similar shapes; 31: only type, argument and context agree.
  int level = 31;
  int closeness = 0;  ///< the sum of the roles' class similarities, to order a level
};

/// The desired objects' classes by role (main, primary, secondary, tool).
using RoleClasses = std::map<Role, std::string>;

/// Ranks the candidates of one compilation: the classes of the desired objects are compared with
/// each ADT's once, whatever the number of primitives asking.
class CandidateRanker {
 public:
  CandidateRanker(const ActionDef& action, RoleClasses classes, const AdtDatabase& db, const ClassLibrary& library);
  /// As rank_candidates.
  std::vector<Candidate> rank(const DesiredPrimitive& desired);

 private:
  /// Per ADT, its main's, primary's, secondary's and tool's similarity to the desired ones.
  const std::array<int, 4>& similarities(std::size_t table);
  int similarity(const std::string& desired, const std::string& other);

  const ActionDef& action_;
  RoleClasses classes_;
  const AdtDatabase& db_;
  const ClassLibrary& library_;
  std::vector<std::optional<std::array<int, 4>>> tables_;
  std::map<std::pair<std::string, std::string>, int> pairs_;
};

/// The candidates for `desired` of action `action` (whose roles `roles` are), best first. An
/// example qualifies with the same name and target, the desired ordinal, an SEC context sharing
/// the desired one's changes of the manipulator's relations (or any of its changes when it has
/// none of those), and role arguments the template has.
std::vector<Candidate> rank_candidates(const DesiredPrimitive& desired, const ActionDef& action,
                                       const RoleClasses& classes, const AdtDatabase& db,
                                       const ClassLibrary& library);

/// A primitive of an ontology action that could lend its parameters to a desired one: thesis
/// Table 3.5's rows, before the database is asked.
struct OntologyCandidate {
  std::string action;
  int column = 0, index = 0;  ///< 1-based
};

/// Every action's primitives with the type, argument, ordinal and SEC context of `desired` (the
/// rules rank_candidates applies to executed ones), in the ontology's order.
std::vector<OntologyCandidate> ontology_candidates(const DesiredPrimitive& desired, const Ontology& ontology);

/// Whether the ADT's action is `action`: the same id, or a compilation of it (`ID_compiled…`).
bool same_action(const std::string& adt_action, const std::string& action);

}  // namespace lam::compile
