#include "lam/compile/compiled_action.hpp"

#include <algorithm>
#include <cstdlib>
#include <string_view>
#include <unordered_set>

#include <fmt/format.h>

#include "lam/core/sec_text.hpp"

namespace lam::compile {

std::string call_text(const PrimitiveCall& call) {
  std::string out = call.name + "(";
  for (std::size_t i = 0; i < call.args.size(); ++i)
    out += fmt::format("{}{} = {}", i ? ", " : "", call.args[i].name, to_string(call.args[i].value));
  return out + ")";
}

std::string substituted_call(const DesiredPrimitive& desired, const PrimitiveExample& example) {
  std::string args = desired.target.empty() ? "" : "target = " + desired.target;
  for (const auto& [name, value] : split_arguments(example.arguments)) {
    if (name == "target") continue;
    args += fmt::format("{}{}{}", args.empty() ? "" : ", ", name.empty() ? "" : name + " = ", value);
  }
  return fmt::format("{}({})", desired.name, args);
}

std::string source_text(const PrimitiveExample& example, const AdtDatabase& db) {
  const DatabaseEntry& e = db.tables()[example.table];
  return fmt::format("{} in {}", e.table.name, e.source.string());
}

CompiledAction compile_action(const ActionDef& tmpl, std::string id, std::map<Role, std::string> roles,
                              const RoleClasses& classes, const AdtDatabase& db, const ClassLibrary& library,
                              const PassedOver& passed_over) {
  CompiledAction out;
  out.id = std::move(id);
  out.tmpl = &tmpl;
  out.roles = std::move(roles);
  const std::vector<std::vector<DesiredPrimitive>> desired = desired_primitives(tmpl);
  CandidateRanker ranker(tmpl, classes, db, library);
  for (std::size_t s = 0; s < desired.size(); ++s) {
    std::vector<Replacement> step;
    for (std::size_t i = 0; i < desired[s].size(); ++i) {
      Replacement r;
      r.desired = desired[s][i];
      r.template_call = call_text(tmpl.steps[s][i]);
      r.candidates = ranker.rank(r.desired);
      // The distinct parameter sets, best first; the template's own last, unless a candidate ran with it.
      std::vector<int> sets;
      std::vector<std::string> calls;
      std::unordered_set<std::string_view> seen;  // the examples' arguments, as recorded
      for (std::size_t k = 0; k < r.candidates.size(); ++k) {
        if (!seen.insert(r.candidates[k].example->arguments).second) continue;
        std::string call = substituted_call(r.desired, *r.candidates[k].example);
        if (std::find(calls.begin(), calls.end(), call) != calls.end()) continue;
        calls.push_back(std::move(call));
        sets.push_back(static_cast<int>(k));
      }
      if (std::find(calls.begin(), calls.end(), r.template_call) == calls.end()) {
        calls.push_back(r.template_call);
        sets.push_back(-1);
      }
      r.alternatives = static_cast<int>(sets.size());
      const auto skip = passed_over.find({r.desired.column, r.desired.index});
      r.alternative = std::min(skip == passed_over.end() ? 0 : skip->second, r.alternatives - 1);
      r.chosen = sets[static_cast<std::size_t>(r.alternative)];
      r.call = calls[static_cast<std::size_t>(r.alternative)];
      step.push_back(std::move(r));
    }
    out.steps.push_back(std::move(step));
  }
  return out;
}

std::string action_text(const CompiledAction& action, const AdtDatabase& db) {
  const ActionDef& t = *action.tmpl;
  std::string out = fmt::format("action {} \"{}\" {{\n", action.id, t.title.empty() ? t.id : t.title);
  std::string category;
  for (const std::string& c : t.category) category += (category.empty() ? "" : " / ") + c;
  out += fmt::format("  category {}\n", category);
  std::string roles;
  for (const RoleDecl& d : t.roles) {
    roles += (roles.empty() ? "" : ", ") + std::string(role_name(d.role));
    if (d.same_as) roles += " = " + std::string(role_name(*d.same_as));
  }
  out += fmt::format("  roles {}\n", roles);
  out += "  sec {\n" + sec_rows_text(t.sec, "    ");
  out += "  }\n  primitives {\n";
  for (std::size_t s = 0; s < action.steps.size(); ++s) {
    const std::vector<Replacement>& step = action.steps[s];
    for (std::size_t i = 0; i < step.size(); ++i) {
      const Replacement& r = step[i];
      const std::string lead = i == 0 ? fmt::format("    {}: ", s + 1) : std::string(7 + std::to_string(s + 1).size() - 1, ' ');
      std::string comment;
      if (r.chosen >= 0) {
        const Candidate& c = r.candidates[static_cast<std::size_t>(r.chosen)];
        comment = fmt::format("# from {} (column {}, primitive {}), level {}: {}", source_text(*c.example, db),
                              c.example->column, c.example->index, c.level,
                              level_text(c.level, focus_of(r.desired.target)));
      } else {
        comment = r.candidates.empty() ? "# the template's own: no candidate in the database"
                                       : "# the template's own: every candidate's parameters were tried";
      }
      out += fmt::format("{}{}{}  {}\n", lead, r.call, i + 1 < step.size() ? "," : "", comment);
    }
  }
  out += "  }\n";
  if (!t.rules.empty()) {
    out += "  rules {\n";
    std::size_t w = 0;
    for (const RowRules& r : t.rules) w = std::max(w, to_string(r.pair).size());
    for (const RowRules& r : t.rules) {
      std::string list;
      for (int rule : r.rules) list += fmt::format("{}{}", list.empty() ? "" : ", ", rule);
      out += fmt::format("    {:<{}} : {}\n", to_string(r.pair), w, list);
    }
    out += "  }\n";
  }
  const auto literals = [&](const char* block, const std::vector<Literal>& list) {
    if (list.empty()) return;
    out += fmt::format("  {} {{\n", block);
    for (const Literal& l : list) out += fmt::format("    {}\n", to_string(l));
    out += "  }\n";
  };
  literals("pre", t.pre);
  literals("effect", t.effect);
  for (const auto& [name, value] : t.params) out += fmt::format("  param {} = {}\n", name, to_string(value));
  return out + "}\n";
}

std::vector<std::size_t> steps_to_retry(const ActionDef& action, int column, const std::string& reason) {
  const std::size_t steps = action.steps.size();
  std::vector<std::size_t> out;
  if (steps == 0 || column < 1) return out;
  const std::size_t failed = std::min<std::size_t>(static_cast<std::size_t>(column), steps) - 1;
  out.push_back(failed);
  // "not through its SEC (row 'R', column c: …)": column c came out wrong; the step into it led there.
  if (const auto row = reason.find("not through its SEC (row '"); row != std::string::npos) {
    const auto at = reason.find("', column ", row);
    if (at != std::string::npos) {
      const int c = std::atoi(reason.c_str() + at + 10);
      if (c >= 2 && static_cast<std::size_t>(c - 2) < steps && static_cast<std::size_t>(c - 2) != failed)
        out.push_back(static_cast<std::size_t>(c - 2));
    }
    return out;
  }
  const auto quote = reason.find("relation '");
  if (quote == std::string::npos) return out;
  const auto close = reason.find('\'', quote + 10);
  if (close == std::string::npos || reason.compare(close, 12, "' changed to") != 0) return out;
  const std::string pair = reason.substr(quote + 10, close - quote - 10);
  for (const SecRow& row : action.sec.rows()) {
    if (to_string(row.pair) != pair || row.values.size() <= failed) continue;
    // The last change of that row up to the failed column: the step before it made it.
    for (std::size_t c = failed; c > 0; --c) {
      const Rel now = row.values[c], before = row.values[c - 1];
      if (now == before || now == Rel::Any || before == Rel::Any) continue;
      if (c - 1 != failed) out.push_back(c - 1);
      break;
    }
  }
  return out;
}

std::string invocation_text(const CompiledAction& action) {
  std::string args;
  for (const RoleDecl& d : action.tmpl->roles) {
    if (d.role == Role::manipulator || d.same_as) continue;
    const auto it = action.roles.find(d.role);
    if (it == action.roles.end()) continue;
    args += fmt::format("{}{} = {}", args.empty() ? "" : ", ", role_name(d.role), it->second);
  }
  return fmt::format("{}({})", action.id, args);
}

}  // namespace lam::compile
