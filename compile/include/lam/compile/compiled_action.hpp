#pragma once
// An action compiled for an instruction (thesis 3.3.2, Figure 3.21; docs/compilation.md): the
// ontology's template — SEC, roles, primitives — with each primitive's parameters taken from the
// best candidate of the ADT database, written as `.act`.

#include <map>
#include <string>
#include <vector>

#include "lam/compile/ranking.hpp"
#include "lam/core/action.hpp"

namespace lam::compile {

/// One primitive of the compiled action: what the template says, the candidates, and the one used.
struct Replacement {
  DesiredPrimitive desired;
  std::string template_call;          ///< as the ontology writes it
  std::vector<Candidate> candidates;  ///< best first
  int chosen = -1;                    ///< index into candidates; -1: the template's own parameters
  std::string call;                   ///< as the compiled action writes it
  /// The distinct parameter sets to try, best first: each candidate whose call differs from every
  /// better one's, then the template's own if it differs from them all. `alternative` is the one
  /// in use (0-based): a failure moves on to the next set, not to a copy of the same parameters.
  int alternatives = 0;
  int alternative = 0;
};

struct CompiledAction {
  std::string id;                     ///< the compiled action's id: the template's with `_compiled`
  const ActionDef* tmpl = nullptr;
  std::map<Role, std::string> roles;  ///< the objects, named and inferred
  std::vector<std::vector<Replacement>> steps;
};

/// How many of a primitive's distinct parameter sets to pass over, per (column, index): after a
/// failure, the next.
using PassedOver = std::map<std::pair<int, int>, int>;

/// Compiles `tmpl` for objects `roles` of classes `classes` from `db`.
CompiledAction compile_action(const ActionDef& tmpl, std::string id, std::map<Role, std::string> roles,
                              const RoleClasses& classes, const AdtDatabase& db, const ClassLibrary& library,
                              const PassedOver& passed_over = {});

/// The steps (0-based) whose primitives take their next candidates after the action failed in
/// `column` (1-based) for `reason` (report.json's): that column's step (the last step's when the
/// end state did not hold), and where the failure is a relation lost that an earlier step made
/// ("relation 'manipulator, main' changed to N in column 2"), that step's too — a grasp that
/// does not hold through a push is the grasp's fault; where the relations reached the end by
/// another way than the SEC ("not through its SEC (row 'R', column 3: …)"), the step into the
/// column that came out wrong.
std::vector<std::size_t> steps_to_retry(const ActionDef& action, int column, const std::string& reason);

/// A call as `.act` writes it: `arm_move(target = main, offset = (0, 0, 0.1) m)`.
std::string call_text(const PrimitiveCall& call);

/// The call of `desired` with the parameters `example` ran with: its target the desired one, its
/// other arguments the example's.
std::string substituted_call(const DesiredPrimitive& desired, const PrimitiveExample& example);

/// Where a candidate comes from, for tables and comments: "put_on_top in DIR/01_put_on_top.xml".
std::string source_text(const PrimitiveExample& example, const AdtDatabase& db);

/// The compiled action as `.act`: the template's category, roles, SEC and rules, the compiled
/// primitives each with a comment naming its source ADT and level.
std::string action_text(const CompiledAction& action, const AdtDatabase& db);

/// `shake_compiled(main = bottle1, primary = table, secondary = tray1)`.
std::string invocation_text(const CompiledAction& action);

}  // namespace lam::compile
