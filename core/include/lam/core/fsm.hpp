#pragma once
// The Moore machine of an action (thesis 2.3.1): (S, U, Y, f1, f2, S(1)).

#include <string>
#include <vector>

#include "lam/core/action.hpp"

namespace lam {

struct MooreMachine {
  std::string action;
  std::size_t states = 0;        ///< S(1) … S(states), one per SEC column
  std::vector<RolePair> inputs;  ///< U(1) … : the relations that matter (variable, constant rows)
  /// outputs[i] = Y(i+1): the primitives of state i+1. The last state (the goal) has none.
  std::vector<std::vector<PrimitiveCall>> outputs;
  /// expected[i][u]: the value input u must have for the machine to be in state i+1.
  std::vector<std::vector<Rel>> expected;

  /// f1: the next state (1-based) from `state` for inputs `u` (one value per input): state+1
  /// when u equals the next column (don't-cares ignored), else `state` (the loop transition).
  std::size_t next_state(std::size_t state, const std::vector<Rel>& u) const;
  /// f2: the outputs of a state (1-based).
  const std::vector<PrimitiveCall>& output(std::size_t state) const;
};

MooreMachine make_fsm(const ActionDef& action);

/// A text description: states, inputs, outputs, transitions.
std::string to_text(const MooreMachine& fsm);
/// The machine in Graphviz dot.
std::string to_dot(const MooreMachine& fsm);

/// "hand_preshape(shape = power)" — a call as lam prints it.
std::string to_string(const PrimitiveCall& call);

}  // namespace lam
