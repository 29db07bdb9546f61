#include "lam/core/validation.hpp"

#include <algorithm>
#include <set>

#include <fmt/format.h>

#include "lam/core/category.hpp"
#include "lam/core/did_you_mean.hpp"

namespace lam {

namespace {

using Where = Violation::Where;

std::string rname(Role r) { return std::string(role_name(r)); }

bool has_change(const std::vector<Rel>& v, Rel from, Rel to) {
  // A change from `from` to `to`, skipping don't-care cells in between.
  std::optional<Rel> last;
  for (Rel x : v) {
    if (x == Rel::Any) continue;
    if (last == from && x == to) return true;
    last = x;
  }
  return false;
}

/// The N…T…N pattern of the manipulator (or tool) with the object it handles.
bool is_n_t_n(const std::vector<Rel>& v) {
  return v.size() >= 3 && v.front() == Rel::N && v.back() == Rel::N &&
         std::find(v.begin(), v.end(), Rel::T) != v.end();
}

class Checker {
 public:
  explicit Checker(const ActionDef& a) : a_(a) {}

  std::vector<Violation> run() {
    check_roles();
    check_rows();
    if (rows_ok_) {
      check_columns();
      check_hand();
      check_role_constraints();
      check_category();
    }
    check_steps();
    check_rules();
    return std::move(out_);
  }

 private:
  template <typename... Args>
  void add(Where where, int index, int column, fmt::format_string<Args...> f, Args&&... args) {
    out_.push_back({where, index, column,
                    "action " + a_.id + ": " + fmt::format(f, std::forward<Args>(args)...), false});
  }
  void warn(Where where, int index, std::string message) {
    out_.push_back({where, index, -1, "action " + a_.id + ": " + std::move(message), true});
  }

  const SecRow* row(Role x, Role y) const {
    const Role cx = a_.canonical(x), cy = a_.canonical(y);
    for (const SecRow& r : a_.sec.rows()) {
      if (RolePair{a_.canonical(r.pair.a), a_.canonical(r.pair.b)}.same_as({cx, cy})) return &r;
    }
    return nullptr;
  }
  int row_index(const SecRow* r) const { return static_cast<int>(r - a_.sec.rows().data()); }

  void check_roles() {
    std::set<Role> seen;
    for (std::size_t i = 0; i < a_.roles.size(); ++i) {
      const RoleDecl& d = a_.roles[i];
      const int idx = static_cast<int>(i);
      if (!seen.insert(d.role).second) {
        add(Where::role, idx, -1, "role '{}' is declared twice", rname(d.role));
        continue;
      }
      if (!d.same_as) continue;
      if (d.role == Role::manipulator || *d.same_as == Role::manipulator)
        add(Where::role, idx, -1, "the manipulator cannot be the same object as another role");
      else if (*d.same_as == d.role)
        add(Where::role, idx, -1, "role '{}' is declared the same as itself", rname(d.role));
      else if (!a_.has_role(*d.same_as))
        add(Where::role, idx, -1, "'{} = {}' names role '{}', which the action does not declare",
            rname(d.role), rname(*d.same_as), rname(*d.same_as));
    }
    // A cycle of same_as links has no canonical role.
    for (std::size_t i = 0; i < a_.roles.size(); ++i) {
      Role r = a_.roles[i].role;
      for (std::size_t hops = 0; hops <= a_.roles.size(); ++hops) {
        auto it = std::find_if(a_.roles.begin(), a_.roles.end(),
                               [&](const RoleDecl& d) { return d.role == r; });
        if (it == a_.roles.end() || !it->same_as) break;
        r = *it->same_as;
        if (hops == a_.roles.size())
          add(Where::role, static_cast<int>(i), -1, "the same-object declarations of '{}' form a cycle",
              rname(a_.roles[i].role));
      }
    }
    if (!a_.has_role(Role::manipulator))
      add(Where::action, -1, -1, "declares no manipulator role (constraint 1: one hand performs the action)");
    if (!a_.has_role(Role::main))
      add(Where::action, -1, -1, "declares no main role (constraint 2: the hand touches one main object)");
  }

  void check_rows() {
    const auto& rows = a_.sec.rows();
    if (rows.empty()) {
      add(Where::action, -1, -1, "has no SEC rows");
      rows_ok_ = false;
      return;
    }
    const std::size_t n = rows.front().values.size();
    for (std::size_t i = 0; i < rows.size(); ++i) {
      const SecRow& r = rows[i];
      const int idx = static_cast<int>(i);
      for (Role x : {r.pair.a, r.pair.b}) {
        if (!a_.has_role(x)) {
          add(Where::row, idx, -1, "row '{}' uses role '{}', which the action does not declare",
              to_string(r.pair), rname(x));
          rows_ok_ = false;
        }
      }
      if (a_.canonical(r.pair.a) == a_.canonical(r.pair.b)) {
        add(Where::row, idx, -1, "row '{}' relates an object with itself", to_string(r.pair));
        rows_ok_ = false;
      }
      if (r.values.size() != n) {
        add(Where::row, idx, -1, "row '{}' has {} column{}, but row '{}' has {}", to_string(r.pair),
            r.values.size(), r.values.size() == 1 ? "" : "s", to_string(rows.front().pair), n);
        rows_ok_ = false;
      }
    }
    if (!rows_ok_) return;
    if (n < 2) {
      add(Where::row, 0, -1, "the SEC has {} column; an action needs at least two states", n);
      rows_ok_ = false;
      return;
    }
    // Rows that describe one object pair through same-object declarations must agree.
    for (std::size_t i = 0; i < rows.size(); ++i) {
      for (std::size_t j = 0; j < i; ++j) {
        const RolePair pi{a_.canonical(rows[i].pair.a), a_.canonical(rows[i].pair.b)};
        const RolePair pj{a_.canonical(rows[j].pair.a), a_.canonical(rows[j].pair.b)};
        if (!pi.same_as(pj)) continue;
        if (rows[i].pair.same_as(rows[j].pair)) {
          add(Where::row, static_cast<int>(i), -1, "row '{}' is given twice", to_string(rows[i].pair));
          continue;
        }
        for (std::size_t c = 0; c < n; ++c) {
          if (!agrees(rows[i].values[c], rows[j].values[c])) {
            add(Where::cell, static_cast<int>(i), static_cast<int>(c),
                "rows '{}' and '{}' describe the same object pair but differ in column {} ({} and {})",
                to_string(rows[j].pair), to_string(rows[i].pair), c + 1,
                to_char(rows[j].values[c]), to_char(rows[i].values[c]));
            break;
          }
        }
      }
    }
    for (std::size_t i = 0; i < a_.roles.size(); ++i) {
      const Role role = a_.roles[i].role;
      const bool used = std::any_of(rows.begin(), rows.end(), [&](const SecRow& r) {
        // A role declared the same object as another is related through that object's rows.
        const Role object = a_.canonical(role);
        return r.pair.involves(role) || a_.canonical(r.pair.a) == object || a_.canonical(r.pair.b) == object;
      });
      if (!used)
        add(Where::role, static_cast<int>(i), -1, "role '{}' is declared but no SEC row relates it",
            rname(role));
    }
  }

  void check_columns() {
    const std::size_t n = a_.sec.columns();
    for (std::size_t c = 1; c < n; ++c) {
      if (a_.sec.column(c) == a_.sec.column(c - 1))
        add(Where::column, -1, static_cast<int>(c), "columns {} and {} are the same state; "
            "consecutive columns must differ", c, c + 1);
    }
    const auto& rows = a_.sec.rows();
    if (std::none_of(rows.begin(), rows.end(), [](const SecRow& r) { return r.type() == RowType::variable; }))
      add(Where::action, -1, -1, "no relation changes (constraint 4: the action must change a touching relation)");
  }

  void check_hand() {
    const Role handled = a_.handled();
    const auto& rows = a_.sec.rows();
    for (std::size_t i = 0; i < rows.size(); ++i) {
      const SecRow& r = rows[i];
      if (!r.pair.involves(Role::manipulator)) continue;
      const int idx = static_cast<int>(i);
      const Role other = a_.canonical(r.pair.other(Role::manipulator));
      const std::size_t last = r.values.size() - 1;
      for (std::size_t c : {std::size_t{0}, last}) {
        if (r.values[c] == Rel::T)
          add(Where::cell, idx, static_cast<int>(c),
              "row '{}', column {}: the hand must be free at the {} (constraint 3)", to_string(r.pair),
              c + 1, c == 0 ? "start" : "end");
      }
      if (other != a_.canonical(handled)) {
        for (std::size_t c = 1; c < last; ++c) {
          if (r.values[c] == Rel::T) {
            add(Where::cell, idx, static_cast<int>(c),
                "row '{}', column {}: the hand may only touch the {} object (constraint 2)",
                to_string(r.pair), c + 1, rname(handled));
            break;
          }
        }
      } else if (a_.uses_tool()) {
        // The hand holds the tool throughout: its T cells form one run.
        const auto first_t = std::find(r.values.begin(), r.values.end(), Rel::T);
        const auto last_t = std::find(r.values.rbegin(), r.values.rend(), Rel::T).base();
        for (auto it = first_t; it < last_t; ++it) {
          if (*it == Rel::N) {
            add(Where::cell, idx, static_cast<int>(it - r.values.begin()),
                "row '{}', column {}: in a tool action the hand holds the tool throughout (constraint 2)",
                to_string(r.pair), it - r.values.begin() + 1);
            break;
          }
        }
      }
    }
  }

  void check_role_constraints() {
    const Role acting = a_.uses_tool() ? Role::tool : Role::manipulator;
    if (a_.uses_tool()) {
      const SecRow* held = row(Role::manipulator, Role::tool);
      if (!held)
        add(Where::action, -1, -1, "a tool action needs the row 'manipulator, tool'");
      else if (!is_n_t_n(held->values))
        add(Where::row, row_index(held), -1,
            "row 'manipulator, tool' must go N…T…N: the hand grasps the tool and puts it down again");
    }
    if (a_.has_role(Role::main)) {
      const SecRow* r = row(acting, Role::main);
      if (!r)
        add(Where::action, -1, -1, "the main object needs the row '{}, main' (Table 2.1)", rname(acting));
      else if (!is_n_t_n(r->values))
        add(Where::row, row_index(r), -1,
            "row '{}' must go N…T…N: the main object is touched by the {} during the action, "
            "not at its start or end (Table 2.1)",
            to_string(r->pair), rname(acting));
    }
    // Primary and secondary are where the moved object comes from and goes to: main, or the
    // load in an action with a load (the hand moves main, main moves the load).
    const Role moved = a_.has_role(Role::load) ? Role::load : Role::main;
    const std::string moved_name = rname(moved);
    if (a_.has_role(Role::primary)) {
      const SecRow* r = row(moved, Role::primary);
      if (!r)
        add(Where::action, -1, -1, "the primary object needs the row '{}, primary' (Table 2.1)", moved_name);
      else if (r->values.front() != Rel::T || !has_change(r->values, Rel::T, Rel::N))
        add(Where::row, row_index(r), -1,
            "row '{}' must start with T and change from T to N: {} separates from the primary "
            "object (Table 2.1)",
            to_string(r->pair), moved_name);
    }
    if (a_.has_role(Role::secondary)) {
      const SecRow* r = row(moved, Role::secondary);
      if (!r)
        add(Where::action, -1, -1, "the secondary object needs the row '{}, secondary' (Table 2.1)", moved_name);
      else if (r->values.back() != Rel::T || !has_change(r->values, Rel::N, Rel::T))
        add(Where::row, row_index(r), -1,
            "row '{}' must change from N to T and end with T: {} joins the secondary object "
            "(Table 2.1)",
            to_string(r->pair), moved_name);
    }
    for (Role support : {Role::main_support, Role::primary_support, Role::secondary_support}) {
      if (!a_.has_role(support)) continue;
      const Role object = *supported_by(support);
      if (!a_.has_role(object)) {
        add(Where::action, -1, -1, "declares '{}' but not '{}', the object it supports", rname(support),
            rname(object));
        continue;
      }
      const SecRow* r = row(object, support);
      if (!r)
        add(Where::action, -1, -1, "the {} needs the row '{}, {}' (Table 2.1)", rname(support),
            rname(object), rname(support));
      else if (r->type() != RowType::constant || std::find(r->values.begin(), r->values.end(), Rel::T) == r->values.end())
        add(Where::row, row_index(r), -1,
            "row '{}' must be constantly T: a support touches its object throughout (Table 2.1)",
            to_string(r->pair));
    }
    if (a_.has_role(Role::load)) {
      const SecRow* r = row(Role::main, Role::load);
      if (!r)
        add(Where::action, -1, -1, "the load needs the row 'main, load' (Table 2.1)");
      else if (r->type() != RowType::variable)
        add(Where::row, row_index(r), -1,
            "row '{}' must change: the load leaves or enters the main object (Table 2.1)",
            to_string(r->pair));
    }
  }

  void check_category() {
    if (a_.category.empty()) {
      add(Where::category, -1, -1, "has no category");
      return;
    }
    std::vector<std::string> tops;
    for (const CategoryNode& n : category_tree()) tops.emplace_back(n.name);
    const std::string& top = a_.category.front();
    if (std::find(tops.begin(), tops.end(), top) == tops.end()) {
      add(Where::category, 0, -1, "category '{}' is not one of {}{}", top, fmt::join(tops, ", "),
          did_you_mean(top, tops));
      return;
    }
    auto need = [&](bool ok, std::string_view what) {
      if (!ok) add(Where::category, 0, -1, "category '{}' needs {}", category_to_string(a_.category), what);
    };
    const bool primary = a_.has_role(Role::primary), secondary = a_.has_role(Role::secondary);
    if (top == "with_main_support") need(a_.has_role(Role::main_support), "a main_support role");
    if (top == "without_main_support") {
      need(!a_.has_role(Role::main_support), "no main_support role");
      need(primary && secondary, "primary and secondary roles");
    }
    if (top == "with_load") need(a_.has_role(Role::load), "a load role");
    if (a_.category.size() < 2) return;

    const CategoryNode* node = find_category(std::span(a_.category).first(2));
    if (!node) {
      std::vector<std::string> subs;
      for (const CategoryNode& n : find_category(std::span(a_.category).first(1))->children)
        subs.emplace_back(n.name);
      warn(Where::category, 1,
           fmt::format("sub-category '{}' is not one of Table 2.5's ({}){}; no role checks apply",
                       a_.category[1], fmt::join(subs, ", "), did_you_mean(a_.category[1], subs)));
      return;
    }
    auto same = [&](Role x, Role y) { return a_.has_role(x) && a_.has_role(y) && a_.canonical(x) == a_.canonical(y); };
    const std::string_view sub = node->name;
    if (sub == "main_only") need(!primary && !secondary, "no primary and no secondary role");
    if (sub == "with_primary") need(primary && !secondary, "a primary and no secondary role");
    if (sub == "with_secondary") need(secondary && !primary, "a secondary and no primary role");
    if (sub == "with_primary_and_secondary") need(primary && secondary, "primary and secondary roles");
    if (sub == "distinct_supports")
      need(!same(Role::primary_support, Role::secondary_support) && !same(Role::primary, Role::secondary) &&
               !same(Role::primary, Role::secondary_support) && !same(Role::primary_support, Role::secondary),
           "no same-object declarations between primary, secondary and their supports");
    if (sub == "shared_support")
      need(same(Role::primary_support, Role::secondary_support), "'secondary_support = primary_support'");
    if (sub == "primary_is_secondary_support")
      need(same(Role::secondary_support, Role::primary), "'secondary_support = primary'");
    if (sub == "primary_support_is_secondary")
      need(same(Role::primary_support, Role::secondary), "'primary_support = secondary'");
    if (sub == "primary_is_secondary") need(same(Role::secondary, Role::primary), "'secondary = primary'");
    if (sub == "loading" || sub == "unloading") {
      const SecRow* r = row(Role::main, Role::load);
      const bool loading = sub == "loading";
      if (r && !has_change(r->values, loading ? Rel::N : Rel::T, loading ? Rel::T : Rel::N))
        add(Where::row, row_index(r), -1, "category '{}' needs row '{}' to change from {}",
            category_to_string(a_.category), to_string(r->pair), loading ? "N to T" : "T to N");
    }
  }

  void check_steps() {
    const std::size_t n = a_.sec.columns();
    if (n < 2) return;
    for (std::size_t i = 0; i + 1 < n; ++i) {
      if (i >= a_.steps.size() || a_.steps[i].empty())
        add(Where::action, -1, static_cast<int>(i),
            "transition {} -> {} has no primitive (every change of column needs one)", i + 1, i + 2);
    }
    for (std::size_t i = n - 1; i < a_.steps.size(); ++i) {
      if (!a_.steps[i].empty())
        add(Where::step, static_cast<int>(i), -1,
            "step {} is beyond the last transition ({} -> {})", i + 1, n - 1, n);
    }
  }

  void check_rules() {
    for (std::size_t i = 0; i < a_.rules.size(); ++i) {
      const RowRules& rr = a_.rules[i];
      const int idx = static_cast<int>(i);
      if (a_.sec.find(rr.pair) < 0) {
        add(Where::rule, idx, -1, "rules for '{}', which is not a row of the SEC", to_string(rr.pair));
        continue;
      }
      for (std::size_t j = 0; j < i; ++j) {
        if (a_.rules[j].pair.same_as(rr.pair))
          add(Where::rule, idx, -1, "rules for '{}' are given twice", to_string(rr.pair));
      }
      const bool hand = rr.pair.involves(Role::manipulator);
      for (int rule : rr.rules) {
        if (rule < 1 || rule > 9)
          add(Where::rule, idx, -1, "rule {} does not exist; Table 2.3 numbers them 1 to 9", rule);
        else if (hand && rule > 4)
          add(Where::rule, idx, -1,
              "rule {} is for relations between objects; the hand's relations use rules 1-4", rule);
        else if (!hand && rule < 5)
          add(Where::rule, idx, -1,
              "rule {} is for the hand's relations; relations between objects use rules 5-9", rule);
      }
    }
  }

  const ActionDef& a_;
  std::vector<Violation> out_;
  bool rows_ok_ = true;
};

}  // namespace

std::vector<Violation> validate_action(const ActionDef& action) { return Checker(action).run(); }

}  // namespace lam
