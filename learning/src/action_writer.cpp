#include "lam/learning/action_writer.hpp"

#include <algorithm>
#include <cctype>

#include <fmt/format.h>

#include "lam/core/sec_text.hpp"

namespace lam::learning {

namespace {

bool same(const RoleBinding& r, Role a, Role b) {
  const auto x = r.objects.find(a), y = r.objects.find(b);
  return x != r.objects.end() && y != r.objects.end() && x->second == y->second;
}
bool has(const RoleBinding& r, Role role) { return r.objects.count(role) > 0; }

std::string title_of(const std::string& id) {
  std::string t = id;
  std::replace(t.begin(), t.end(), '_', ' ');
  if (!t.empty()) t[0] = static_cast<char>(std::toupper(static_cast<unsigned char>(t[0])));
  return t;
}

}  // namespace

std::vector<std::string> category_of(const RoleBinding& r, const SecMatrix& sec) {
  if (has(r, Role::load)) {
    const int row = sec.find({Role::load, Role::main});
    const bool loading = row >= 0 && sec.rows()[static_cast<std::size_t>(row)].values.front() == Rel::N;
    return {"with_load", loading ? "loading" : "unloading"};
  }
  if (has(r, Role::main_support)) {
    const bool p = has(r, Role::primary), s = has(r, Role::secondary);
    return {"with_main_support", p && s ? "with_primary_and_secondary" : p ? "with_primary" : s ? "with_secondary" : "main_only"};
  }
  if (!has(r, Role::secondary) || same(r, Role::primary, Role::secondary)) return {"without_main_support", "primary_is_secondary"};
  if (same(r, Role::primary, Role::secondary_support)) return {"without_main_support", "primary_is_secondary_support"};
  if (same(r, Role::primary_support, Role::secondary)) return {"without_main_support", "primary_support_is_secondary"};
  if (same(r, Role::primary_support, Role::secondary_support)) return {"without_main_support", "shared_support"};
  return {"without_main_support", "distinct_supports"};
}

std::vector<std::string> primitive_lines(const Demonstration& d) {
  std::vector<std::string> lines;
  int columns = 0;  // the primitives are in time order; a long one may start before the last column's
  for (const LearnedPrimitive& p : d.primitives) columns = std::max(columns, p.column);
  for (int c = 1; c <= std::max(columns, 1); ++c) {
    std::vector<std::string> parts;
    for (std::size_t i = 0; i < d.primitives.size(); ++i) {
      const LearnedPrimitive& p = d.primitives[i];
      if (p.column != c) continue;
      // Repeats in a row are written once with their count.
      if (!parts.empty() && i > 0 && d.primitives[i - 1].column == c && d.primitives[i - 1].kind() == p.kind()) {
        std::string& last = parts.back();
        const std::size_t times = last.find(" ×");
        const int n = times == std::string::npos ? 1 : std::stoi(last.substr(times + 3));
        last = p.kind() + fmt::format(" ×{}", n + 1);
        continue;
      }
      parts.push_back(p.kind());
    }
    std::string line = fmt::format("{}:", c);
    for (std::size_t i = 0; i < parts.size(); ++i) line += (i ? ", " : " ") + parts[i];
    if (parts.empty()) line += " -";
    lines.push_back(line);
  }
  return lines;
}

std::string invocation(const std::string& id, const RoleBinding& roles) {
  std::string args;
  for (Role role : roles.principal) {
    if (role == Role::manipulator) continue;
    args += fmt::format("{}{} = {}", args.empty() ? "" : ", ", role_name(role), roles.objects.at(role));
  }
  return fmt::format("{}({})", id, args);
}

std::string write_action(const std::string& id, const CombinedAction& a, const std::vector<Demonstration>& demos) {
  std::string out = fmt::format("# {}: learned by `lamrun learn` from {} recording{} (thesis 3.2; docs/learning.md).\n", id,
                                demos.size(), demos.size() == 1 ? "" : "s");
  for (std::size_t i = 0; i < demos.size(); ++i) {
    const Demonstration& d = demos[i];
    out += fmt::format("#\n# {}{}\n", d.path.string(), a.used[i] ? "" : " (left out: its SEC or roles differ)");
    std::string roles;
    for (const auto& [role, object] : d.roles.objects) roles += fmt::format("{}{} = {}", roles.empty() ? "" : ", ", role_name(role), object);
    out += fmt::format("#   roles: {}\n", roles);
    for (const std::string& line : primitive_lines(d)) out += "#   " + line + "\n";
  }
  out += "\nimport \"std.act\"\n\n";

  const std::vector<std::string> category = category_of(a.roles, a.sec);
  out += fmt::format("action {} \"{}\" {{\n", id, title_of(id));
  out += fmt::format("  category {} / {}\n", category[0], category[1]);
  std::string roles;
  for (Role role : a.roles.principal) roles += fmt::format("{}{}", roles.empty() ? "" : ", ", role_name(role));
  for (const auto& [role, object] : a.roles.objects) {
    const Role principal = a.roles.principal_of(role);
    if (principal != role) roles += fmt::format(", {} = {}", role_name(role), role_name(principal));
  }
  out += fmt::format("  roles {}\n", roles);
  out += "  sec {\n" + sec_rows_text(a.sec, "    ");
  out += "  }\n  primitives {\n";
  for (std::size_t c = 0; c < a.columns.size(); ++c) {
    if (a.columns[c].empty()) continue;
    std::string calls;
    for (const LearnedPrimitive& p : a.columns[c]) calls += (calls.empty() ? "" : ",\n       ") + p.call();
    out += fmt::format("    {}: {}\n", c + 1, calls);
  }
  out += "  }\n";
  if (!a.rules.empty()) {
    std::size_t width = 0;  // the SEC's, so that the two blocks line up
    for (const SecRow& row : a.sec.rows()) width = std::max(width, to_string(row.pair).size());
    out += "  rules {                  # from the sensors at each change (thesis Table 2.3)\n";
    for (const RowRules& r : a.rules) {
      std::string list;
      for (int rule : r.rules) list += fmt::format("{}{}", list.empty() ? "" : ", ", rule);
      out += fmt::format("    {:<{}} : {}\n", to_string(r.pair), width, list);
    }
    out += "  }\n";
  }
  out += "}\n";
  return out;
}

}  // namespace lam::learning
