#pragma once
// Tasks (a chain of action invocations in a scene, with optional faults) and goals.

#include <map>
#include <optional>
#include <string>
#include <vector>

#include "lam/core/planning.hpp"
#include "lam/core/role.hpp"
#include "lam/core/value.hpp"

namespace lam {

/// put_on_top(main = cucumber1, secondary = board1): roles bound to objects, parameters set.
struct Invocation {
  std::string action;                  ///< the action's id (aliases are resolved)
  std::map<Role, std::string> roles;   ///< bound by the user; supports may be inferred later
  std::map<std::string, Value> params; ///< overrides of the action's parameters
};

/// When a fault fires: at a simulated time, or the first time the engine works in a column of
/// the I-th invocation (1-based), after that action's initial perception.
struct FaultCondition {
  std::optional<double> time;
  int action = 0;
  std::optional<int> column;
};

/// move(OBJECT, by = V), move(OBJECT, to = V), remove(OBJECT), snatch().
struct Fault {
  FaultCondition when;
  Call operation;
};

struct Task {
  std::string name;
  std::string scene;
  std::vector<Invocation> invocations;
  std::vector<Fault> faults;
};

struct Goal {
  std::string name;
  std::string scene;
  std::vector<Literal> literals;  ///< over object names
};

}  // namespace lam
