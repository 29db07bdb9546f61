// Lowering actions: the SEC, roles, primitives bound to their signatures and the rules, checked
// against the ontology (validate_action) and reported at their tokens.

#include "lowerer.hpp"

#include <algorithm>
#include <cmath>

#include "declaration_checks.hpp"
#include "lam/core/did_you_mean.hpp"
#include "lam/core/planner.hpp"
#include "lam/core/validation.hpp"

namespace lam::dsl::lowering {

namespace {

/// Where each part of an action is written, to report a violation at it.
struct ActionPositions {
  Iterator name = nullptr;
  std::vector<Iterator> category, roles, rows, rules;
  std::vector<std::vector<Iterator>> cells;
  std::vector<Iterator> steps;

  Iterator of(const Violation& v) const {
    auto at = [&](const std::vector<Iterator>& list, int i) {
      return i >= 0 && static_cast<std::size_t>(i) < list.size() && list[i] ? list[i] : name;
    };
    switch (v.where) {
      case Violation::Where::action:
        // A column without primitives: point at the column itself, in the first SEC row.
        if (v.column >= 0 && !cells.empty()) return at(cells.front(), v.column);
        return name;
      case Violation::Where::category: return at(category, std::max(v.index, 0));
      case Violation::Where::role: return at(roles, v.index);
      case Violation::Where::row: return at(rows, v.index);
      case Violation::Where::cell:
        return v.index >= 0 && static_cast<std::size_t>(v.index) < cells.size() ? at(cells[v.index], v.column)
                                                                                 : name;
      case Violation::Where::column: return cells.empty() ? name : at(cells.front(), v.column);
      case Violation::Where::step: return at(steps, v.index);
      case Violation::Where::rule: return at(rules, v.index);
    }
    return name;
  }
};

}  // namespace

void Lowerer::add_action(ErrorHandler& h, const ast::Action& a) {
  ActionDef def;
  ActionPositions pos;
  pos.name = h.where(a.name);
  def.id = a.name.name;
  if (a.title) def.title = a.title->text;
  if (a.aliases)
    for (const ast::Ident& alias : *a.aliases) def.aliases.push_back(alias.name);
  bool structure_ok = true;  // false: names were wrong, so the ontology checks would only echo them
  bool roles_ok = true;
  std::map<std::string, int> seen_items;
  auto once = [&](const x3::position_tagged& node, const char* what) {
    if (seen_items[what]++ == 0) return true;
    h.error(h.where(node), fmt::format("action {} has a second '{}'", def.id, what));
    structure_ok = false;
    return false;
  };
  const ast::Primitives* primitives = nullptr;
  std::vector<const ast::Literal*> pre, effect;

  for (const ast::ActionItem& item : a.items) {
    if (const auto* c = boost::get<ast::Category>(&item.get())) {
      if (!once(*c, "category")) continue;
      for (const ast::Ident& part : c->path) {
        def.category.push_back(part.name);
        pos.category.push_back(h.where(part));
      }
    } else if (const auto* r = boost::get<ast::Roles>(&item.get())) {
      if (!once(*r, "roles")) continue;
      for (const ast::RoleDecl& d : r->decls) {
        auto role_value = role(h, d.role);
        std::optional<Role> same;
        if (d.same_as) same = role(h, *d.same_as);
        if (!role_value || (d.same_as && !same)) {
          structure_ok = roles_ok = false;
          continue;
        }
        def.roles.push_back({*role_value, same});
        pos.roles.push_back(h.where(d));
      }
    } else if (const auto* s = boost::get<ast::Sec>(&item.get())) {
      if (!once(*s, "sec")) continue;
      std::vector<SecRow> rows;
      for (const ast::SecRow& row : s->rows) {
        auto ra = role(h, row.a), rb = role(h, row.b);
        if (!ra || !rb) {
          structure_ok = false;
          continue;
        }
        SecRow out{{*ra, *rb}, {}};
        std::vector<Iterator> cells;
        for (const ast::RelCell& cell : row.cells) {
          out.values.push_back(*rel_from_char(cell.letter.front()));
          cells.push_back(h.where(cell));
        }
        rows.push_back(std::move(out));
        pos.rows.push_back(h.where(row));
        pos.cells.push_back(std::move(cells));
      }
      def.sec = SecMatrix(std::move(rows));
    } else if (const auto* p = boost::get<ast::Primitives>(&item.get())) {
      if (once(*p, "primitives")) primitives = p;
    } else if (const auto* r = boost::get<ast::Rules>(&item.get())) {
      if (!once(*r, "rules")) continue;
      for (const ast::RuleRow& row : r->rows) {
        auto ra = role(h, row.a), rb = role(h, row.b);
        if (!ra || !rb) {
          structure_ok = false;
          continue;
        }
        RowRules out{{*ra, *rb}, {}};
        for (const ast::Number& n : row.rules) {
          const double value = to_double(n.text);
          if (n.unit || value != std::floor(value)) {
            h.error(h.where(n), "a rule is a whole number (thesis Table 2.3 numbers them 1 to 9)");
            structure_ok = false;
            continue;
          }
          out.rules.push_back(static_cast<int>(std::clamp(value, -1e6, 1e6)));
        }
        def.rules.push_back(std::move(out));
        pos.rules.push_back(h.where(row));
      }
    } else if (const auto* pr = boost::get<ast::Pre>(&item.get())) {
      for (const ast::Literal& l : pr->literals) pre.push_back(&l);
    } else if (const auto* ef = boost::get<ast::Effect>(&item.get())) {
      for (const ast::Literal& l : ef->literals) effect.push_back(&l);
    } else if (const auto* pa = boost::get<ast::Param>(&item.get())) {
      bool ok = true;
      Value v = ValueLowering{h, ok}(pa->value);
      if (!ok) continue;
      if (!def.params.emplace(pa->name.name, std::move(v)).second)
        h.error(h.where(pa->name), fmt::format("parameter '{}' is set twice", pa->name.name));
    }
  }

  // Names a role parameter may use: the declared roles.
  std::vector<std::string> roles;
  for (const RoleDecl& d : def.roles) roles.emplace_back(role_name(d.role));
  for (const ast::Literal* l : pre)
    if (auto lowered = action_literal(h, *l, def, true)) def.pre.push_back(*lowered);
  for (const ast::Literal* l : effect)
    if (auto lowered = action_literal(h, *l, def, false)) def.effect.push_back(*lowered);

  if (primitives) {
    std::vector<std::string> targets;
    for (const std::string& r : roles) {
      if (r != "manipulator") targets.push_back(r);
    }
    // A role declaration was wrong (and reported): do not report each use of that role again.
    if (!roles_ok) targets = all_role_names();
    for (const ast::Step& step : primitives->steps) {
      const double i = to_double(step.index.text);
      if (step.index.unit || i != std::floor(i) || i < 1 || i > 1000) {
        h.error(h.where(step.index), "a step number is a whole number from 1: step i is the transition "
                                     "from column i to column i+1");
        structure_ok = false;
        continue;
      }
      const auto index = static_cast<std::size_t>(i) - 1;
      if (index < def.steps.size() && !def.steps[index].empty()) {
        h.error(h.where(step.index), fmt::format("step {} is given twice", index + 1));
        structure_ok = false;
        continue;
      }
      if (def.steps.size() <= index) {
        def.steps.resize(index + 1);
        pos.steps.resize(index + 1);
      }
      pos.steps[index] = h.where(step);
      for (const ast::Call& c : step.calls) {
        const PrimitiveSignature* sig = primitives_.find(c.name.name);
        if (!sig) {
          h.error(h.where(c.name), fmt::format("no plugin provides the primitive '{}'{}", c.name.name,
                                               did_you_mean(c.name.name, primitives_.names())));
          structure_ok = false;
          continue;
        }
        bool ok = true;
        const Call call = ValueLowering{h, ok}.call(c);
        PrimitiveCall bound;
        for (const BindIssue& issue : bind_call(call, *sig, targets, bound)) {
          h.error(issue.arg >= 0 ? h.where(c.args[issue.arg]) : h.where(c.name), issue.message);
          ok = false;
        }
        if (ok && !frames_ok(h, c, bound, *sig, p_.classes)) ok = false;
        if (ok) {
          // Where a grasp type is written: a robot without it is reported there.
          for (std::size_t k = 0; k < bound.args.size() && k < c.args.size(); ++k) {
            const ParamSpec* spec = sig->param(bound.args[k].name);
            if (spec && spec->kind == ParamKind::grasp_type && bound.args[k].value.symbol())
              preshape_sites_[def.id].push_back({bound.args[k].value.symbol()->name, {&h, h.where(c.args[k])}});
          }
        }
        if (ok) def.steps[index].push_back(std::move(bound));
        else structure_ok = false;
      }
    }
  }

  if (structure_ok) {
    for (const Violation& v : validate_action(def)) {
      if (v.warning) h.warning(pos.of(v), v.message);
      else h.error(pos.of(v), v.message);
    }
  }
  for (const std::string& key : [&] {
         std::vector<std::string> keys{def.id};
         keys.insert(keys.end(), def.aliases.begin(), def.aliases.end());
         return keys;
       }()) {
    auto [it, fresh] = actions_seen_.try_emplace(key, Definition{&h, pos.name});
    if (!fresh) {
      h.error(pos.name, fmt::format("'{}' already names an action", key));
      it->second.handler->note(it->second.where, fmt::format("'{}' is first defined here", key));
      return;
    }
  }
  p_.ontology.add(std::move(def));
}

std::optional<Literal> Lowerer::action_literal(ErrorHandler& h, const ast::Literal& l, const ActionDef& action,
                                               bool precondition) {
  std::vector<std::string> roles;
  for (const RoleDecl& d : action.roles) roles.emplace_back(role_name(d.role));
  bool ok = true;
  int others = 0;
  for (const ast::Ident* id : {&l.a, &l.b}) {
    if (precondition && id->name == kOtherObject) {
      ++others;
      continue;
    }
    if (std::find(roles.begin(), roles.end(), id->name) == roles.end()) {
      h.error(h.where(*id), fmt::format("'{}' is not a role of action {}{}", id->name, action.id, did_you_mean(id->name, roles)));
      ok = false;
    }
  }
  if (ok && others > 0 && (!l.negated || others == 2)) {
    h.error(h.where(l), "'other' stands for every object the step does not bind: a precondition over it is "
                        "!touching(other, ROLE) (docs/planning.md)");
    ok = false;
  }
  if (!ok) return std::nullopt;
  return Literal{!l.negated, l.a.name, l.b.name};
}

void Lowerer::add_preconditions(ErrorHandler& h, const ast::Precondition& p) {
  const ActionDef* action = action_named(h, p.action);
  if (!action) return;
  std::vector<Literal> literals;
  for (const ast::Literal& l : p.literals)
    if (auto lowered = action_literal(h, l, *action, true)) literals.push_back(*lowered);
  p_.ontology.add_preconditions(action->id, literals);
}

}  // namespace lam::dsl::lowering
