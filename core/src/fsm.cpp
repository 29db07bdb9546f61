#include "lam/core/fsm.hpp"

#include <fmt/format.h>

namespace lam {

std::string to_string(const PrimitiveCall& call) {
  std::string out = call.name + "(";
  for (std::size_t i = 0; i < call.args.size(); ++i) {
    if (i) out += ", ";
    out += call.args[i].name + " = " + to_string(call.args[i].value);
  }
  return out + ")";
}

MooreMachine make_fsm(const ActionDef& action) {
  MooreMachine m;
  m.action = action.id;
  m.states = action.sec.columns();
  std::vector<std::size_t> input_rows;
  for (std::size_t r = 0; r < action.sec.rows().size(); ++r) {
    const SecRow& row = action.sec.rows()[r];
    const RowType t = row.type();
    if (t == RowType::variable || t == RowType::constant) {
      m.inputs.push_back(row.pair);
      input_rows.push_back(r);
    }
  }
  for (std::size_t s = 0; s < m.states; ++s) {
    std::vector<Rel> col;
    for (std::size_t r : input_rows) col.push_back(action.sec.rows()[r].values[s]);
    m.expected.push_back(std::move(col));
    m.outputs.push_back(s < action.steps.size() && s + 1 < m.states ? action.steps[s]
                                                                    : std::vector<PrimitiveCall>{});
  }
  return m;
}

std::size_t MooreMachine::next_state(std::size_t state, const std::vector<Rel>& u) const {
  if (state < 1 || state >= states) return state;
  const auto& next = expected[state];  // column state+1, 0-based index `state`
  for (std::size_t i = 0; i < next.size() && i < u.size(); ++i) {
    if (!matches(next[i], u[i])) return state;
  }
  return state + 1;
}

const std::vector<PrimitiveCall>& MooreMachine::output(std::size_t state) const {
  static const std::vector<PrimitiveCall> kNone;
  return state >= 1 && state <= outputs.size() ? outputs[state - 1] : kNone;
}

namespace {
std::string column_text(const std::vector<Rel>& col) {
  std::string s;
  for (Rel r : col) s += to_char(r);
  return s;
}
std::string calls_text(const std::vector<PrimitiveCall>& calls) {
  if (calls.empty()) return "(none: the final state)";
  std::string s;
  for (std::size_t i = 0; i < calls.size(); ++i) s += (i ? ", " : "") + to_string(calls[i]);
  return s;
}
}  // namespace

std::string to_text(const MooreMachine& fsm) {
  std::string out = fmt::format("Moore machine of {}: (S, U, Y, f1, f2, S(1))\n", fsm.action);
  out += fmt::format("States S: S(1) … S({}), initial state S(1)\n", fsm.states);
  out += "Inputs U:\n";
  for (std::size_t i = 0; i < fsm.inputs.size(); ++i)
    out += fmt::format("  U({}) = R({})\n", i + 1, to_string(fsm.inputs[i]));
  out += "Outputs Y (f2):\n";
  for (std::size_t s = 0; s < fsm.states; ++s)
    out += fmt::format("  Y({}) = {}\n", s + 1, calls_text(fsm.outputs[s]));
  out += "Transitions (f1), U in the order above:\n";
  for (std::size_t s = 1; s < fsm.states; ++s)
    out += fmt::format("  S({}) -> S({}) when U = {}; otherwise stay in S({})\n", s, s + 1,
                       column_text(fsm.expected[s]), s);
  out += fmt::format("  S({}) is final\n", fsm.states);
  return out;
}

std::string to_dot(const MooreMachine& fsm) {
  std::string out = fmt::format("digraph \"{}\" {{\n  rankdir=LR;\n  node [shape=box, style=rounded];\n",
                                fsm.action);
  out += "  start [shape=point];\n  start -> S1;\n";
  for (std::size_t s = 1; s <= fsm.states; ++s) {
    std::string label = fmt::format("S({})\\n{}", s, column_text(fsm.expected[s - 1]));
    for (const PrimitiveCall& c : fsm.outputs[s - 1]) label += "\\n" + c.name;
    out += fmt::format("  S{} [label=\"{}\"{}];\n", s, label, s == fsm.states ? ", peripheries=2" : "");
  }
  for (std::size_t s = 1; s < fsm.states; ++s) {
    out += fmt::format("  S{} -> S{} [label=\"U = {}\"];\n", s, s + 1, column_text(fsm.expected[s]));
    out += fmt::format("  S{} -> S{} [label=\"otherwise\"];\n", s, s);
  }
  out += "}\n";
  return out;
}

}  // namespace lam
