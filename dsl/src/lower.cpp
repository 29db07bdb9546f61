#include "lower.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <functional>
#include <map>
#include <set>
#include <tuple>

#include <fmt/format.h>
#include <fmt/ranges.h>

#include "ast_adapted.hpp"
#include "declaration_checks.hpp"
#include "lam/core/did_you_mean.hpp"
#include "lam/core/scene_checks.hpp"
#include "lam/core/validation.hpp"

namespace lam::dsl {

namespace {

std::vector<std::string> all_role_names() {
  std::vector<std::string> out;
  for (Role r : kAllRoles) out.emplace_back(role_name(r));
  return out;
}

std::vector<std::string> spec_names(std::span<const ParamSpec> specs) {
  std::vector<std::string> out;
  for (const ParamSpec& s : specs) out.push_back(s.name);
  return out;
}

const ParamSpec* find_spec(std::span<const ParamSpec> specs, std::string_view name) {
  for (const ParamSpec& s : specs) {
    if (s.name == name) return &s;
  }
  return nullptr;
}

/// Where something was first defined, for "already defined" notes.
struct Definition {
  ErrorHandler* handler = nullptr;
  Iterator where = nullptr;
};

// ---- values

/// The value of a number as written; ±infinity when it is out of range.
double to_double(const std::string& text) {
  const char* first = text.data();
  const char* last = first + text.size();
  if (first != last && *first == '+') ++first;
  double v = 0.0;
  const auto [ptr, ec] = std::from_chars(first, last, v);
  if (ec == std::errc::result_out_of_range) {
    // from_chars leaves v alone: tell overflow (too large) from underflow (zero) by the exponent.
    const auto e = text.find_first_of("eE");
    const bool tiny = e != std::string::npos && text.find('-', e) != std::string::npos;
    return tiny ? 0.0 : (text[0] == '-' ? -HUGE_VAL : HUGE_VAL);
  }
  (void)ptr;
  return v;
}

struct ValueLowering {
  using result_type = Value;
  ErrorHandler& h;
  bool& ok;

  Quantity number(const ast::Number& n, const ast::Unit* outer) const {
    double v = to_double(n.text);
    Dimension d = Dimension::none;
    const ast::Unit* u = n.unit ? &*n.unit : outer;
    if (u) {
      const auto unit = find_unit(u->symbol);
      v *= unit->to_si;
      d = unit->dimension;
    }
    if (!std::isfinite(v)) {
      h.error(h.where(n), "this number is too large");
      ok = false;
      v = 0;
    }
    return {v, d};
  }
  Value operator()(const ast::Number& n) const { return Value{number(n, nullptr)}; }
  Value operator()(const ast::Vector& v) const {
    Vector out;
    for (const ast::Number& e : v.elements) out.elements.push_back(number(e, v.unit ? &*v.unit : nullptr));
    return Value{std::move(out)};
  }
  Value operator()(const x3::forward_ast<ast::Call>& c) const { return Value{CallBox(call(c.get()))}; }
  Value operator()(const ast::Ident& i) const { return Value{Symbol{i.name}}; }
  Value operator()(const ast::Str& s) const { return Value{Text{s.text}}; }

  Call call(const ast::Call& c) const {
    Call out{c.name.name, {}};
    for (const ast::Arg& a : c.args)
      out.args.push_back({a.name ? a.name->name : std::string(), (*this)(a.value)});
    return out;
  }
  Value operator()(const ast::Value& v) const { return boost::apply_visitor(*this, v.get()); }
};

/// Checks a property against its spec; a call-valued property is also bound to its signature.
bool check_property(ErrorHandler& h, const ast::Property& p, const ParamSpec& spec, const Value& v,
                    std::span<const PrimitiveSignature> call_signatures = {}) {
  if (auto problem = check_value(spec, v); !problem.empty()) {
    h.error(h.where(p.value), problem);
    return false;
  }
  if (const Call* c = v.call(); c && !call_signatures.empty()) {
    for (const PrimitiveSignature& sig : call_signatures) {
      if (sig.name != c->name) continue;
      PrimitiveCall bound;
      const auto issues = bind_call(*c, sig, {}, bound);
      const auto& ast_call = boost::get<x3::forward_ast<ast::Call>>(p.value.get()).get();
      for (const BindIssue& issue : issues) {
        h.error(issue.arg >= 0 ? h.where(ast_call.args[issue.arg]) : h.where(ast_call.name), issue.message);
      }
      return issues.empty();
    }
  }
  return true;
}

/// True when a primitive of the action moves to the invocation's goal place (arm_move(goal)).
bool uses_goal(const ActionDef& action) {
  for (const auto& step : action.steps) {
    for (const PrimitiveCall& call : step) {
      const Value* target = call.arg("target");
      if (target && target->symbol() && target->symbol()->name == "goal") return true;
    }
  }
  return false;
}

// ---- the pass

class Lowerer {
 public:
  Lowerer(const PrimitiveCatalog& primitives, Program& program, std::string robot)
      : primitives_(primitives), p_(program), robot_override_(std::move(robot)) {}

  void run(const std::vector<ParsedFile*>& files) {
    std_loaded_ = std::any_of(files.begin(), files.end(), [](const ParsedFile* f) {
      return std::filesystem::path(f->source->path()).filename() == "std.act";
    });
    // Names of items that failed to parse: references to them are not reported again.
    for (ParsedFile* f : files) {
      for (const ParsedItem& item : f->items) {
        if (item.broken) note_broken(item.node);
      }
    }
    for_each<ast::Class>(files, [&](ErrorHandler& h, const ast::Class& c) { add_class(h, c); });
    for_each<ast::Class>(files, [&](ErrorHandler& h, const ast::Class& c) { check_class(h, c); });
    for_each<ast::Robot>(files, [&](ErrorHandler& h, const ast::Robot& r) { add_robot(h, r); });
    for_each<ast::Action>(files, [&](ErrorHandler& h, const ast::Action& a) { add_action(h, a); });
    for_each<ast::Scene>(files, [&](ErrorHandler& h, const ast::Scene& s) { add_scene(h, s); });
    for_each<ast::Task>(files, [&](ErrorHandler& h, const ast::Task& t) { add_task(h, t); });
    for_each<ast::Goal>(files, [&](ErrorHandler& h, const ast::Goal& g) { add_goal(h, g); });
    for_each<ast::Campaign>(files, [&](ErrorHandler& h, const ast::Campaign& c) { add_campaign(h, c); });
  }

 private:
  template <typename Node, typename F>
  void for_each(const std::vector<ParsedFile*>& files, F&& f) {
    for (ParsedFile* file : files) {
      for (const ParsedItem& item : file->items) {
        if (item.broken) continue;
        if (const Node* n = boost::get<Node>(&item.node.get())) f(*file->handler, *n);
      }
    }
  }

  void note_broken(const ast::Item& item) {
    struct Names {
      Lowerer& l;
      void operator()(const ast::Import&) const {}
      void operator()(const ast::Action& a) const {
        l.broken_actions_.insert(a.name.name);
        if (a.aliases)
          for (const ast::Ident& alias : *a.aliases) l.broken_actions_.insert(alias.name);
      }
      void operator()(const ast::Class& c) const { l.broken_classes_.insert(c.name.name); }
      void operator()(const ast::Robot& r) const { l.broken_robots_.insert(r.name.name); }
      void operator()(const ast::Scene& s) const { l.broken_scenes_.insert(s.name.name); }
      void operator()(const ast::Task&) const {}
      void operator()(const ast::Goal&) const {}
      void operator()(const ast::Campaign&) const {}
    };
    boost::apply_visitor(Names{*this}, item.get());
  }

  bool defined_twice(std::map<std::string, Definition>& seen, ErrorHandler& h, const ast::Ident& name,
                     std::string_view kind) {
    auto [it, fresh] = seen.try_emplace(name.name, Definition{&h, h.where(name)});
    if (fresh) return false;
    h.error(h.where(name), fmt::format("{} '{}' is already defined", kind, name.name));
    it->second.handler->note(it->second.where, fmt::format("'{}' is first defined here", name.name));
    return true;
  }

  std::optional<Role> role(ErrorHandler& h, const ast::Ident& id) {
    if (auto r = role_from_name(id.name)) return r;
    if (id.name == "free")
      h.error(h.where(id), "'free' is not a role: it is a target of arm_move");
    else
      h.error(h.where(id), fmt::format("unknown role '{}'{}", id.name, did_you_mean(id.name, all_role_names())));
    return std::nullopt;
  }

  // ---- classes

  void add_class(ErrorHandler& h, const ast::Class& c) {
    if (defined_twice(classes_seen_, h, c.name, "class")) return;
    ObjectClass cls{c.name.name, c.parent ? c.parent->name : std::string(), {}};
    properties(h, c.properties, object_property_specs(), shape_signatures(), "an object", cls.properties);
    p_.classes.add(std::move(cls));
  }

  void check_class(ErrorHandler& h, const ast::Class& c) {
    if (!c.parent || classes_seen_[c.name.name].where != h.where(c.name)) return;
    const std::string& parent = c.parent->name;
    if (!p_.classes.find(parent)) {
      if (!broken_classes_.count(parent))
        h.error(h.where(*c.parent),
                fmt::format("unknown class '{}'{}", parent, did_you_mean(parent, p_.classes.names())));
      return;
    }
    std::set<std::string> chain{c.name.name};
    for (const ObjectClass* k = p_.classes.find(parent); k; k = k->parent.empty() ? nullptr : p_.classes.find(k->parent)) {
      if (!chain.insert(k->name).second) {
        h.error(h.where(*c.parent), fmt::format("class '{}' extends itself through '{}'", c.name.name, parent));
        return;
      }
    }
  }

  template <typename Map>
  void properties(ErrorHandler& h, const std::vector<ast::Property>& props, std::span<const ParamSpec> specs,
                  std::span<const PrimitiveSignature> call_signatures, std::string_view owner, Map& out) {
    for (const ast::Property& prop : props) {
      const ParamSpec* spec = find_spec(specs, prop.name.name);
      if (!spec) {
        h.error(h.where(prop.name), fmt::format("unknown property '{}' of {}{}", prop.name.name, owner,
                                                did_you_mean(prop.name.name, spec_names(specs))));
        continue;
      }
      bool ok = true;
      Value v = ValueLowering{h, ok}(prop.value);
      if (!ok || !check_property(h, prop, *spec, v, call_signatures)) continue;
      if (prop.name.name == "frame" && !declared_frame_ok(h, prop, *v.call())) continue;
      if (out.count(prop.name.name)) {
        h.error(h.where(prop.name), fmt::format("property '{}' is set twice", prop.name.name));
        continue;
      }
      out.emplace(prop.name.name, std::move(v));
    }
  }

  // ---- robots

  void add_robot(ErrorHandler& h, const ast::Robot& r) {
    if (defined_twice(robots_seen_, h, r.name, "robot")) return;
    RobotDecl robot{r.name.name, {}, std::filesystem::path(h.file().path()).parent_path().string()};
    for (const ast::Property& prop : r.properties) {
      const ParamSpec* spec = find_spec(robot_property_specs(), prop.name.name);
      if (!spec) {
        h.error(h.where(prop.name), fmt::format("unknown property '{}' of a robot{}", prop.name.name,
                                                did_you_mean(prop.name.name, spec_names(robot_property_specs()))));
        continue;
      }
      bool ok = true;
      Value v = ValueLowering{h, ok}(prop.value);
      if (!ok || !check_property(h, prop, *spec, v)) continue;
      if ((prop.name.name == "arm" || prop.name.name == "hand") && !component_ok(h, prop, *v.call())) continue;
      if (prop.name.name == "preshape") {
        if (!preshape_ok(h, prop, *v.call())) continue;
        const std::vector<std::string> known = robot.preshapes();
        if (std::find(known.begin(), known.end(), v.call()->name) != known.end()) {
          h.error(h.where(prop.value), fmt::format("preshape '{}' is declared twice", v.call()->name));
          continue;
        }
      } else if (robot.property(prop.name.name)) {
        h.error(h.where(prop.name), fmt::format("property '{}' is set twice", prop.name.name));
        continue;
      }
      robot.properties.emplace_back(prop.name.name, std::move(v));
    }
    p_.robots.emplace(robot.name, std::move(robot));
  }

  // ---- actions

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

  void add_action(ErrorHandler& h, const ast::Action& a) {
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

    // Names a role parameter or literal may use: the declared roles.
    std::vector<std::string> roles;
    for (const RoleDecl& d : def.roles) roles.emplace_back(role_name(d.role));
    auto literal = [&](const ast::Literal* l, std::vector<Literal>& out) {
      bool ok = true;
      for (const ast::Ident* id : {&l->a, &l->b}) {
        if (std::find(roles.begin(), roles.end(), id->name) == roles.end()) {
          h.error(h.where(*id), fmt::format("'{}' is not a role of action {}{}", id->name, def.id,
                                            did_you_mean(id->name, roles)));
          ok = false;
        }
      }
      if (ok) out.push_back({!l->negated, l->a.name, l->b.name});
    };
    for (const ast::Literal* l : pre) literal(l, def.pre);
    for (const ast::Literal* l : effect) literal(l, def.effect);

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
          if (ok && !frame_ok(h, c, call, p_.classes)) ok = false;
          if (ok && bound.name == "hand_preshape") {
            // Where a named grasp type is written: a robot without it is reported there.
            for (std::size_t k = 0; k < c.args.size(); ++k) {
              if (call.args[k].value.symbol())
                preshape_sites_[def.id].push_back({call.args[k].value.symbol()->name, {&h, h.where(c.args[k])}});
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

  // ---- scenes

  std::optional<std::vector<double>> position(ErrorHandler& h, const ast::Vector& v, bool allow_xy) {
    bool ok = true;
    Value value = ValueLowering{h, ok}(v);
    if (!ok) return std::nullopt;
    const auto& e = value.vector()->elements;
    if (e.size() != 3 && !(allow_xy && e.size() == 2)) {
      h.error(h.where(v), allow_xy ? "a position is (x, y) or (x, y, z)" : "a position is (x, y, z)");
      return std::nullopt;
    }
    std::vector<double> out;
    for (const Quantity& q : e) {
      if (!dimension_fits(Dimension::length, q.dimension)) {
        h.error(h.where(v), fmt::format("a position is made of lengths, not {}", dimension_name(q.dimension)));
        return std::nullopt;
      }
      out.push_back(q.value);
    }
    return out;
  }

  /// `robot NAME [at (x, y, z)]` of a scene or a campaign: one robot, declared.
  void robot_line(ErrorHandler& h, const ast::SceneRobot& r, const char* where, std::optional<std::string>& robot,
                  std::vector<double>& at) {
    if (robot) {
      h.error(h.where(r.name), fmt::format("{} has one robot", where));
      return;
    }
    if (!p_.robots.count(r.name.name)) {
      std::vector<std::string> names;
      for (const auto& [name, decl] : p_.robots) names.push_back(name);
      if (!broken_robots_.count(r.name.name))
        h.error(h.where(r.name), fmt::format("unknown robot '{}'{}{}", r.name.name, did_you_mean(r.name.name, names),
                                             std_hint()));
      return;
    }
    robot = r.name.name;
    if (r.at) {
      if (auto p = position(h, *r.at, false)) at = *p;
    }
  }

  void add_scene(ErrorHandler& h, const ast::Scene& s) {
    if (defined_twice(scenes_seen_, h, s.name, "scene")) return;
    Scene scene;
    scene.name = s.name.name;
    std::vector<ast::Property> settings;
    for (const ast::SceneItem& item : s.items) {
      if (const auto* r = boost::get<ast::SceneRobot>(&item.get())) {
        robot_line(h, *r, "a scene", scene.robot, scene.robot_at);
      } else if (const auto* o = boost::get<ast::SceneObject>(&item.get())) {
        scene_object(h, *o, scene);
      } else {
        settings.push_back(boost::get<ast::Property>(item.get()));
      }
    }
    properties(h, settings, scene_property_specs(), {}, "a scene", scene.properties);
    for (const ast::Property& p : settings) {
      const ast::Number* n = boost::get<ast::Number>(&p.value.get());
      if (n && (p.name.name == "seed" || p.name.name == "retries") && !whole(h, *n, p.name.name.c_str(), 0))
        scene.properties.erase(p.name.name);
    }
    if (!scene.find("table") && p_.classes.find("kitchen_table")) {
      // The implicit table: its top face at z = 0 under the robot's workspace.
      double thickness = 0.04;
      if (const Value* shape = p_.classes.property("kitchen_table", "shape"); shape && shape->call()) {
        if (const Value* size = shape->call()->arg("size"); size && size->vector() && size->vector()->elements.size() == 3)
          thickness = size->vector()->elements[2].value;
      }
      scene.objects.push_back({"table", "kitchen_table", {0.5, 0.0, -thickness / 2}, std::nullopt, {}});
    }
    for (const PlacementProblem& problem : check_placements(scene, p_.classes)) {
      const Definition& site = object_sites_[scene.name][problem.object];
      if (site.handler) site.handler->error(site.where, problem.message);
    }
    p_.scenes.emplace(scene.name, std::move(scene));
  }

  void scene_object(ErrorHandler& h, const ast::SceneObject& o, Scene& scene) {
    const std::size_t errors_before = h.errors();
    place_object(h, o, scene);
    if (h.errors() != errors_before && !scene.find(o.name.name)) broken_objects_[scene.name].insert(o.name.name);
  }

  void place_object(ErrorHandler& h, const ast::SceneObject& o, Scene& scene) {
    if (scene.find(o.name.name)) {
      h.error(h.where(o.name), fmt::format("object '{}' is already in scene {}", o.name.name, scene.name));
      return;
    }
    if (o.name.name == "hand") {
      h.error(h.where(o.name), "'hand' is the robot's hand in traces and reports; name the object otherwise");
      return;
    }
    SceneObject obj{o.name.name, o.cls.name, {}, std::nullopt, {}};
    if (!p_.classes.find(o.cls.name)) {
      if (!broken_classes_.count(o.cls.name))
        h.error(h.where(o.cls), fmt::format("unknown class '{}'{}{}", o.cls.name,
                                            did_you_mean(o.cls.name, p_.classes.names()), std_hint()));
      return;
    }
    auto at = position(h, o.at, true);
    if (!at) return;
    obj.at = *at;
    object_sites_[scene.name][obj.name] = {&h, h.where(o.at)};
    if (o.yaw) {
      bool ok = true;
      const Quantity yaw = ValueLowering{h, ok}.number(*o.yaw, nullptr);
      if (!dimension_fits(Dimension::angle, yaw.dimension)) {
        h.error(h.where(*o.yaw), fmt::format("yaw must be an angle, not {}", dimension_name(yaw.dimension)));
        return;
      }
      obj.yaw = yaw.value;
    }
    if (o.properties)
      properties(h, *o.properties, object_property_specs(), shape_signatures(), "an object", obj.overrides);
    scene.objects.push_back(std::move(obj));
  }

  // ---- tasks

  /// Appended to an unknown name when the standard library is not loaded: the likely cause.
  std::string std_hint() const {
    return std_loaded_ ? "" : " (the standard library is not loaded: add import \"std.act\")";
  }

  const ActionDef* action_named(ErrorHandler& h, const ast::Ident& name) {
    if (const ActionDef* a = p_.ontology.find(name.name)) return a;
    if (!broken_actions_.count(name.name))
      h.error(h.where(name), fmt::format("unknown action '{}'{}{}", name.name,
                                         did_you_mean(name.name, p_.ontology.names()), std_hint()));
    return nullptr;
  }

  const Scene* scene_named(ErrorHandler& h, const ast::Ident& name) {
    auto it = p_.scenes.find(name.name);
    if (it != p_.scenes.end()) return &it->second;
    if (!broken_scenes_.count(name.name)) {
      std::vector<std::string> names;
      for (const auto& [n, s] : p_.scenes) names.push_back(n);
      h.error(h.where(name), fmt::format("unknown scene '{}'{}", name.name, did_you_mean(name.name, names)));
    }
    return nullptr;
  }

  bool object_in(ErrorHandler& h, const Scene& scene, const ast::Ident& id, const std::string& name) {
    if (scene.find(name)) return true;
    if (broken_objects_[scene.name].count(name)) return false;  // its own error was reported
    h.error(h.where(id), fmt::format("scene {} has no object '{}'{}", scene.name, name,
                                     did_you_mean(name, scene.object_names())));
    return false;
  }

  void add_task(ErrorHandler& h, const ast::Task& t) {
    if (defined_twice(tasks_seen_, h, t.name, "task")) return;
    Task task{t.name.name, t.scene.name, {}, {}};
    const Scene* scene = scene_named(h, t.scene);
    std::vector<const ActionDef*> actions;
    std::vector<const ast::Fault*> faults;
    for (const ast::TaskItem& item : t.items) {
      if (const auto* f = boost::get<ast::Fault>(&item.get())) {
        faults.push_back(f);
        continue;
      }
      const auto& inv = boost::get<ast::Invocation>(item.get());
      const ActionDef* action = action_named(h, inv.action);
      actions.push_back(action);
      if (!action || !scene) {
        task.invocations.push_back({});
        continue;
      }
      task.invocations.push_back(invocation(h, inv, *action, *scene));
      check_reach(h, inv, task.invocations.back(), *scene);
    }
    for (const ast::Fault* f : faults) {
      if (auto fault = fault_of(h, *f, actions, scene)) task.faults.push_back(std::move(*fault));
    }
    p_.tasks.push_back(std::move(task));
  }

  /// The robot a task in `scene` runs on: --robot when it is declared, else the scene's; nullptr
  /// when neither names a declared robot.
  const RobotDecl* task_robot(const Scene& scene) const {
    const std::string name = !robot_override_.empty() && p_.robots.count(robot_override_) ? robot_override_
                                                                                             : scene.robot.value_or("");
    auto it = p_.robots.find(name);
    return it == p_.robots.end() ? nullptr : &it->second;
  }

  /// The objects an invocation binds, and its goal, must be on the table and within the reach of
  /// the robot the task runs on: an error at the object (once per robot), or at the goal.
  void check_reach(ErrorHandler& h, const ast::Invocation& inv, const Invocation& bound, const Scene& scene) {
    const RobotDecl* decl = task_robot(scene);
    if (!decl) return;
    const RobotDecl robot = decl->placed_at(scene.robot_at);
    for (const auto& [role, name] : bound.roles) {
      const SceneObject* o = scene.find(name);
      if (!o || name == "table" || o->at.size() < 2) continue;
      if (!off_table(scene, p_.classes, o->at[0], o->at[1]).empty()) continue;  // reported as that
      const std::string why = beyond_reach(robot, o->at[0], o->at[1]);
      if (why.empty() || !reach_reported_.insert({scene.name, name, robot.name}).second) continue;
      const Definition& site = object_sites_[scene.name][name];
      if (!site.handler) continue;
      site.handler->error(site.where, fmt::format("{} is out of reach: {}", name, why));
      h.note(h.where(inv.action), fmt::format("{} takes {} here", bound.action, name));
    }
    for (const ast::Property& b : inv.bindings) {
      if (b.name.name != "goal") continue;
      auto goal = bound.params.find("goal");
      if (goal == bound.params.end() || !goal->second.vector() || goal->second.vector()->elements.size() < 2) continue;
      const auto& e = goal->second.vector()->elements;
      std::string why = off_table(scene, p_.classes, e[0].value, e[1].value);
      if (why.empty()) {
        why = beyond_reach(robot, e[0].value, e[1].value);
        if (!why.empty()) why = fmt::format("({:.2f}, {:.2f}) is out of reach: {}", e[0].value, e[1].value, why);
      }
      if (!why.empty()) h.error(h.where(b.value), fmt::format("goal {}", why));
    }
  }

  Invocation invocation(ErrorHandler& h, const ast::Invocation& inv, const ActionDef& action, const Scene& scene) {
    Invocation out;
    out.action = action.id;
    std::vector<std::string> names;
    for (const RoleDecl& d : action.roles) {
      if (d.role != Role::manipulator) names.emplace_back(role_name(d.role));
    }
    for (const auto& [param, v] : action.params) names.push_back(param);
    if (uses_goal(action)) names.emplace_back("goal");
    std::map<Role, Iterator> bound_at;
    std::set<Role> attempted;  // bound, rightly or not: a wrong binding is reported once
    for (const ast::Property& b : inv.bindings) {
      const std::string& name = b.name.name;
      if (name == "manipulator") {
        h.error(h.where(b.name), "the manipulator is the robot's hand and is never bound");
        continue;
      }
      bool ok = true;
      Value v = ValueLowering{h, ok}(b.value);
      if (!ok) continue;
      if (auto r = role_from_name(name); r && action.has_role(*r)) {
        attempted.insert(*r);
        const Symbol* object = v.symbol();
        if (!object) {
          h.error(h.where(b.value), fmt::format("role '{}' is bound to an object by name, not to {}", name, kind_name(v)));
          continue;
        }
        const auto& ident = boost::get<ast::Ident>(b.value.get());
        if (!object_in(h, scene, ident, object->name)) continue;
        if (!out.roles.emplace(*r, object->name).second) {
          h.error(h.where(b.name), fmt::format("role '{}' is bound twice", name));
          continue;
        }
        bound_at[*r] = h.where(b.name);
        continue;
      }
      if (name == "goal" && uses_goal(action)) {
        const Vector* g = v.vector();
        const bool place = g && (g->elements.size() == 2 || g->elements.size() == 3) &&
                           std::all_of(g->elements.begin(), g->elements.end(), [](const Quantity& q) {
                             return dimension_fits(Dimension::length, q.dimension);
                           });
        if (!place) {
          h.error(h.where(b.value), "goal is a place (x, y) on the secondary object, in lengths");
          continue;
        }
        out.params.insert_or_assign(name, std::move(v));
        continue;
      }
      auto param = action.params.find(name);
      if (param == action.params.end()) {
        h.error(h.where(b.name), fmt::format("action {} has no role or parameter '{}'{}", action.id, name,
                                             did_you_mean(name, names)));
        continue;
      }
      if (v.data.index() != param->second.data.index()) {
        h.error(h.where(b.value), fmt::format("parameter '{}' of {} is {}, not {}", name, action.id,
                                              kind_name(param->second), kind_name(v)));
        continue;
      }
      out.params.insert_or_assign(name, std::move(v));
    }
    // Every role but the supports (inferred from the scene) and the same-object ones must be bound.
    std::vector<std::string> missing;
    for (const RoleDecl& d : action.roles) {
      if (d.role == Role::manipulator || is_support(d.role) || d.same_as || attempted.count(d.role)) continue;
      missing.emplace_back(role_name(d.role));
    }
    if (!missing.empty())
      h.error(h.where(inv.action), fmt::format("{} needs {} bound: {}", action.id,
                                               missing.size() == 1 ? "the role" : "the roles",
                                               fmt::join(missing, ", ")));
    check_preshapes(h, inv, action, scene, out);
    // Roles that are one object: declared the same, or bound to the same object.
    for (const auto& [r1, o1] : out.roles) {
      for (const auto& [r2, o2] : out.roles) {
        if (r1 >= r2) continue;
        const bool declared_same = action.canonical(r1) == action.canonical(r2);
        if (declared_same && o1 != o2) {
          h.error(bound_at[r2], fmt::format("{} declares {} and {} the same object, but they are bound to {} and {}",
                                            action.id, role_name(r1), role_name(r2), o1, o2));
        } else if (!declared_same && o1 == o2) {
          check_same_object(h, bound_at[r2], action, r1, r2, o1);
        }
      }
    }
    return out;
  }

  /// The preshapes an action uses must be the robot's: named ones directly, and for
  /// hand_preshape() the `grasp` of the class of the object the hand takes.
  void check_preshapes(ErrorHandler& h, const ast::Invocation& inv, const ActionDef& action, const Scene& scene,
                       const Invocation& bound) {
    const RobotDecl* decl = task_robot(scene);
    if (!decl) return;
    const RobotDecl& robot = *decl;
    const std::vector<std::string> shapes = robot.preshapes();
    std::set<std::string> reported;
    auto require = [&](const std::string& shape, const std::string& why) {
      if (std::find(shapes.begin(), shapes.end(), shape) != shapes.end() || !reported.insert(shape).second) return;
      if (why == "uses") {
        // A grasp type named in an action of the task's own file: the mistake is at the
        // hand_preshape call. (An action of a library used on a robot without the grasp type is
        // the task's mistake, reported at the task below.)
        for (const auto& [name, site] : preshape_sites_[action.id]) {
          if (name != shape || site.handler != &h) continue;
          if (preshapes_reported_.insert({action.id, robot.name, shape}).second)
            site.handler->error(site.where, fmt::format("grasp type '{}' is not one of robot {}'s (it has {}){}", shape,
                                                        robot.name, fmt::join(shapes, ", "), did_you_mean(shape, shapes)));
          h.note(h.where(inv.action), fmt::format("{} is run here on robot {}", action.id, robot.name));
          return;
        }
      }
      h.error(h.where(inv.action), fmt::format("{} {} grasp type '{}', which robot {} does not declare (it has {}){}",
                                               action.id, why, shape, robot.name, fmt::join(shapes, ", "),
                                               did_you_mean(shape, shapes)));
    };
    for (const auto& step : action.steps) {
      for (const PrimitiveCall& c : step) {
        if (c.name != "hand_preshape") continue;
        if (const Value* shape = c.arg("shape")) {
          require(shape->symbol()->name, "uses");
          continue;
        }
        auto held = bound.roles.find(action.handled());
        if (held == bound.roles.end()) continue;
        const SceneObject* object = scene.find(held->second);
        const Value* grasp = object_property(*object, p_.classes, "grasp");
        if (!grasp) {
          h.error(h.where(inv.action), fmt::format("{} grasps {} with its class's grasp, but class {} sets no 'grasp'",
                                                   action.id, object->name, object->cls));
          return;
        }
        require(grasp->symbol()->name, fmt::format("grasps {} with its", object->name).c_str());
      }
    }
  }

  /// Two roles bound to one object: their rows then describe the same object pairs and must agree.
  void check_same_object(ErrorHandler& h, Iterator at, const ActionDef& action, Role r1, Role r2,
                         const std::string& object) {
    for (const SecRow& row : action.sec.rows()) {
      if (row.pair.same_as({r1, r2}) && row.type() != RowType::dont_care && row.type() != RowType::absent) {
        h.error(at, fmt::format("{} and {} are both bound to {}, but row '{}' relates them", role_name(r1),
                                role_name(r2), object, to_string(row.pair)));
        return;
      }
    }
    for (const SecRow& a : action.sec.rows()) {
      if (!a.pair.involves(r1)) continue;
      const Role other = a.pair.other(r1);
      const int j = action.sec.find({r2, other});
      if (j < 0) continue;
      const SecRow& b = action.sec.rows()[j];
      for (std::size_t c = 0; c < a.values.size() && c < b.values.size(); ++c) {
        if (!agrees(a.values[c], b.values[c])) {
          h.error(at, fmt::format("{} and {} are both bound to {}, but rows '{}' and '{}' differ in column {}",
                                  role_name(r1), role_name(r2), object, to_string(a.pair), to_string(b.pair), c + 1));
          return;
        }
      }
    }
  }

  std::optional<Fault> fault_of(ErrorHandler& h, const ast::Fault& f, const std::vector<const ActionDef*>& actions,
                                const Scene* scene) {
    bool ok = true;
    Fault out;
    const Quantity first = ValueLowering{h, ok}.number(f.first, nullptr);
    auto whole = [&](const ast::Number& n, double v) {
      if (n.unit || v != std::floor(v) || v < 1) {
        h.error(h.where(n), "expected a whole number from 1");
        return false;
      }
      return true;
    };
    if (f.kind.name == "time") {
      if (!dimension_fits(Dimension::time, first.dimension) || first.value < 0) {
        h.error(h.where(f.first), "'fault when time' takes a time from 0, e.g. 5 s");
        return std::nullopt;
      }
      if (f.column) {
        h.error(h.where(*f.column), "'column' only follows 'action I'");
        return std::nullopt;
      }
      out.when.time = first.value;
    } else {
      if (!whole(f.first, first.value)) return std::nullopt;
      if (first.value > static_cast<double>(actions.size())) {
        h.error(h.where(f.first), fmt::format("the task has {} action{}", actions.size(), actions.size() == 1 ? "" : "s"));
        return std::nullopt;
      }
      out.when.action = static_cast<int>(first.value);
      if (f.column) {
        const double c = to_double(f.column->text);
        if (!whole(*f.column, c)) return std::nullopt;
        const ActionDef* a = actions[out.when.action - 1];
        if (a && c > static_cast<double>(a->sec.columns())) {
          h.error(h.where(*f.column), fmt::format("{} has {} columns", a->id, a->sec.columns()));
          return std::nullopt;
        }
        out.when.column = static_cast<int>(c);
      }
    }
    out.operation = ValueLowering{h, ok}.call(f.operation);
    if (!ok || !check_fault_operation(h, f.operation, out.operation, scene)) return std::nullopt;
    return out;
  }

  bool check_fault_operation(ErrorHandler& h, const ast::Call& ast_call, const Call& c, const Scene* scene) {
    static const std::vector<std::string> kOps{"move", "remove", "snatch"};
    const std::string& op = c.name;
    if (std::find(kOps.begin(), kOps.end(), op) == kOps.end()) {
      h.error(h.where(ast_call.name), fmt::format("unknown fault operation '{}' (move, remove or snatch){}", op,
                                                  did_you_mean(op, kOps)));
      return false;
    }
    const std::size_t objects = op == "snatch" ? 0 : 1;
    const std::size_t expected_args = op == "move" ? 2 : objects;
    if (c.args.size() != expected_args) {
      const char* usage = op == "move" ? "move(OBJECT, by = (x, y, z)) or move(OBJECT, to = (x, y, z))"
                          : op == "remove" ? "remove(OBJECT)" : "snatch()";
      h.error(h.where(ast_call.name), fmt::format("usage: {}", usage));
      return false;
    }
    if (objects) {
      const Symbol* object = c.args[0].name.empty() ? c.args[0].value.symbol() : nullptr;
      if (!object) {
        h.error(h.where(ast_call.args[0]), fmt::format("{} takes the object's name first", op));
        return false;
      }
      if (scene && !object_in(h, *scene, boost::get<ast::Ident>(ast_call.args[0].value.get()), object->name))
        return false;
    }
    if (op == "move") {
      const Argument& a = c.args[1];
      const Vector* v = a.value.vector();
      const bool lengths = v && (v->elements.size() == 2 || v->elements.size() == 3) &&
                           std::all_of(v->elements.begin(), v->elements.end(), [](const Quantity& q) {
                             return dimension_fits(Dimension::length, q.dimension);
                           });
      if ((a.name != "by" && a.name != "to") || !lengths) {
        h.error(h.where(ast_call.args[1]), "move takes by = (x, y[, z]) or to = (x, y[, z]), in lengths");
        return false;
      }
    }
    return true;
  }

  // ---- goals

  // ---- campaigns (docs/campaigns.md)

  /// `x = (35 cm, 65 cm)`: a range of lengths or angles, low to high.
  std::optional<std::pair<double, double>> range(ErrorHandler& h, const ast::Property& p, Dimension dimension) {
    bool ok = true;
    const Value v = ValueLowering{h, ok}(p.value);
    if (!ok) return std::nullopt;
    const Vector* r = v.vector();
    if (!r || r->elements.size() != 2 || !dimension_fits(dimension, r->elements[0].dimension) ||
        !dimension_fits(dimension, r->elements[1].dimension)) {
      h.error(h.where(p.value), fmt::format("{} is a range ({}, {}) of {}", p.name.name,
                                            dimension == Dimension::angle ? "low angle" : "low", dimension == Dimension::angle ? "high angle" : "high",
                                            dimension == Dimension::angle ? "angles" : "lengths"));
      return std::nullopt;
    }
    if (r->elements[0].value > r->elements[1].value) {
      h.error(h.where(p.value), fmt::format("{} runs from low to high; here the low end is above the high one", p.name.name));
      return std::nullopt;
    }
    return std::pair{r->elements[0].value, r->elements[1].value};
  }

  std::optional<int> whole(ErrorHandler& h, const ast::Number& n, const char* what, int lowest) {
    bool ok = true;
    const Quantity q = ValueLowering{h, ok}.number(n, nullptr);
    if (!ok) return std::nullopt;
    if (q.dimension != Dimension::none || q.value != std::floor(q.value) || q.value < lowest || q.value > 1e6) {
      h.error(h.where(n), fmt::format("{} is a whole number from {} to 1000000", what, lowest));
      return std::nullopt;
    }
    return static_cast<int>(q.value);
  }

  void add_campaign(ErrorHandler& h, const ast::Campaign& c) {
    if (defined_twice(campaigns_seen_, h, c.name, "campaign")) return;
    Campaign campaign;
    campaign.name = c.name.name;
    for (const ast::CampaignItem& item : c.items) {
      if (const auto* r = boost::get<ast::SceneRobot>(&item.get())) {
        robot_line(h, *r, "a campaign", campaign.robot, campaign.robot_at);
      } else if (const auto* k = boost::get<ast::Case>(&item.get())) {
        if (auto lowered = case_of(h, *k)) campaign.cases.push_back(std::move(*lowered));
      } else {
        const auto& p = boost::get<ast::Property>(item.get());
        const std::string& name = p.name.name;
        if (name == "x" || name == "y" || name == "yaw") {
          auto r = range(h, p, name == "yaw" ? Dimension::angle : Dimension::length);
          if (!r) continue;
          if (name == "x") std::tie(campaign.x_min, campaign.x_max) = *r;
          else if (name == "y") std::tie(campaign.y_min, campaign.y_max) = *r;
          else std::tie(campaign.yaw_min, campaign.yaw_max) = *r;
        } else if (name == "trials" || name == "seed" || name == "retries") {
          const ast::Number* n = boost::get<ast::Number>(&p.value.get());
          if (!n) {
            h.error(h.where(p.value), fmt::format("{} is a whole number", name));
            continue;
          }
          auto w = whole(h, *n, name.c_str(), name == "trials" ? 1 : 0);
          if (!w) continue;
          if (name == "trials") campaign.trials = *w;
          else if (name == "retries") campaign.retries = *w;
          else campaign.seed = static_cast<unsigned>(*w);
        } else {
          h.error(h.where(p.name), fmt::format("a campaign has no setting '{}'{}", name,
                                               did_you_mean(name, std::vector<std::string>{"x", "y", "yaw", "trials", "seed", "retries"})));
        }
      }
    }
    p_.campaigns.push_back(std::move(campaign));
  }

  std::optional<CampaignCase> case_of(ErrorHandler& h, const ast::Case& k) {
    const ActionDef* action = action_named(h, k.action);
    if (!action) return std::nullopt;
    CampaignCase out;
    out.action = action->id;
    const std::size_t errors_before = h.errors();
    std::vector<std::string> labels;
    std::vector<std::string> names;
    for (const RoleDecl& d : action->roles)
      if (d.role != Role::manipulator) names.emplace_back(role_name(d.role));
    for (const auto& [param, v] : action->params) names.push_back(param);
    if (uses_goal(*action)) names.emplace_back("goal");
    // Roles to classes first; then the placements, which may name them.
    std::map<std::string, int> role_object;
    std::vector<const ast::CaseBinding*> placed;
    std::set<Role> bound;
    for (const ast::CaseBinding& b : k.bindings) {
      const std::string& name = b.name.name;
      bool ok = true;
      Value v = ValueLowering{h, ok}(b.value);
      if (!ok) continue;
      labels.push_back(name + " = " + to_string(v) + (b.placement ? " " + b.placement->how.name + " " + b.placement->target.name : ""));
      if (name == "manipulator") {
        h.error(h.where(b.name), "the manipulator is the robot's hand and is never bound");
        continue;
      }
      if (auto r = role_from_name(name); r && action->has_role(*r)) {
        const Symbol* cls = v.symbol();
        if (!cls) {
          bound.insert(*r);  // reported here, not again as missing
          h.error(h.where(b.value), fmt::format("in a case, role '{}' is bound to an object class, not to {}", name, kind_name(v)));
          continue;
        }
        if (!bound.insert(*r).second) {
          h.error(h.where(b.name), fmt::format("role '{}' is bound twice", name));
          continue;
        }
        if (cls->name == "table") {
          if (b.placement) h.error(h.where(b.placement->how), "the table stays where it is; place the other objects on it");
          out.table_roles.push_back(name);
          continue;
        }
        if (!p_.classes.find(cls->name)) {
          if (!broken_classes_.count(cls->name))
            h.error(h.where(b.value), fmt::format("unknown class '{}'{}", cls->name, did_you_mean(cls->name, p_.classes.names())));
          continue;
        }
        role_object[name] = static_cast<int>(out.objects.size());
        out.objects.push_back({name, cls->name, CaseObject::Placement::table, -1});
        if (b.placement) placed.push_back(&b);
        continue;
      }
      if (b.placement) {
        h.error(h.where(b.placement->how), fmt::format("only a role bound to a class is placed; '{}' is not a role of {}", name, action->id));
        continue;
      }
      if (name == "goal" && uses_goal(*action)) {
        if (const Symbol* s = v.symbol(); s && s->name == "free") {
          out.free_goal = true;
          continue;
        }
        const Vector* g = v.vector();
        if (!g || (g->elements.size() != 2 && g->elements.size() != 3)) {
          h.error(h.where(b.value), "goal is `free` (a free place drawn per trial) or a place (x, y)");
          continue;
        }
        out.params.insert_or_assign(name, std::move(v));
        continue;
      }
      auto param = action->params.find(name);
      if (param == action->params.end()) {
        h.error(h.where(b.name), fmt::format("action {} has no role or parameter '{}'{}", action->id, name, did_you_mean(name, names)));
        continue;
      }
      if (v.data.index() != param->second.data.index()) {
        h.error(h.where(b.value), fmt::format("parameter '{}' of {} is {}, not {}", name, action->id, kind_name(param->second), kind_name(v)));
        continue;
      }
      out.params.insert_or_assign(name, std::move(v));
    }
    for (const ast::CaseBinding* b : placed) {
      CaseObject& o = out.objects[role_object.at(b->name.name)];
      const std::string& how = b->placement->how.name;
      o.placement = how == "on" ? CaseObject::Placement::on : how == "in" ? CaseObject::Placement::in : CaseObject::Placement::beside;
      const std::string& target = b->placement->target.name;
      if (target == b->name.name) {
        h.error(h.where(b->placement->target), fmt::format("'{}' cannot be placed {} itself", target, how));
        continue;
      }
      // A role by name, or the one role bound to that class, or else an object of its own.
      int same_class = -1, count = 0;
      for (const auto& [r, i] : role_object)
        if (out.objects[i].cls == target && r != b->name.name) {
          same_class = i;
          ++count;
        }
      if (auto it = role_object.find(target); it != role_object.end()) {
        o.target = it->second;
      } else if (count == 1) {
        o.target = same_class;
      } else if (count > 1) {
        h.error(h.where(b->placement->target), fmt::format("more than one role is bound to a {}; name the role it goes {}", target, how));
      } else if (std::find(out.table_roles.begin(), out.table_roles.end(), target) != out.table_roles.end() || target == "table") {
        o.placement = CaseObject::Placement::table;  // on the table is where every object starts
      } else if (p_.classes.find(target)) {
        o.target = static_cast<int>(out.objects.size());
        out.objects.push_back({"", target, CaseObject::Placement::table, -1});
      } else {
        std::vector<std::string> options = p_.classes.names();
        for (const auto& [r, i] : role_object) options.push_back(r);
        h.error(h.where(b->placement->target), fmt::format("'{}' is neither a role of this case nor a class{}", target, did_you_mean(target, options)));
      }
    }
    // Placements form no loop, and targets come before what they hold.
    for (std::size_t i = 0; i < out.objects.size(); ++i) {
      std::set<int> seen;
      for (int t = out.objects[i].target; t >= 0; t = out.objects[t].target) {
        if (!seen.insert(t).second || t == static_cast<int>(i)) {
          h.error(h.where(k.action), "the case's placements go round in a circle");
          return std::nullopt;
        }
      }
    }
    std::vector<CaseObject> ordered;
    std::vector<int> index(out.objects.size(), -1);
    std::function<void(int)> visit = [&](int i) {
      if (index[i] >= 0) return;
      if (out.objects[i].target >= 0) visit(out.objects[i].target);
      index[i] = static_cast<int>(ordered.size());
      ordered.push_back(out.objects[i]);
    };
    for (std::size_t i = 0; i < out.objects.size(); ++i) visit(static_cast<int>(i));
    for (CaseObject& o : ordered)
      if (o.target >= 0) o.target = index[o.target];
    out.objects = std::move(ordered);
    // Every role but the supports (inferred from the scene) and the same-object ones is bound.
    std::vector<std::string> missing;
    for (const RoleDecl& d : action->roles) {
      if (d.role == Role::manipulator || is_support(d.role) || d.same_as || bound.count(d.role)) continue;
      missing.emplace_back(role_name(d.role));
    }
    if (!missing.empty())
      h.error(h.where(k.action), fmt::format("{} needs {} bound: {}", action->id, missing.size() == 1 ? "the role" : "the roles",
                                             fmt::join(missing, ", ")));
    if (k.expect) {
      auto n = whole(h, k.expect->successes, "expect N of M: N", 0);
      auto m = whole(h, k.expect->trials, "expect N of M: M", 1);
      if (n && m && *n > *m) h.error(h.where(k.expect->successes), fmt::format("expect {} of {}: more successes than trials", *n, *m));
      out.expected = n;
      out.of = m;
    }
    out.label = fmt::format("{}({})", action->id, fmt::join(labels, ", "));
    if (h.errors() != errors_before) return std::nullopt;
    return out;
  }

  void add_goal(ErrorHandler& h, const ast::Goal& g) {
    if (defined_twice(goals_seen_, h, g.name, "goal")) return;
    Goal goal{g.name.name, g.scene.name, {}};
    const Scene* scene = scene_named(h, g.scene);
    for (const ast::Literal& l : g.literals) {
      if (scene && (!object_in(h, *scene, l.a, l.a.name) || !object_in(h, *scene, l.b, l.b.name))) continue;
      goal.literals.push_back({!l.negated, l.a.name, l.b.name});
    }
    p_.goals.push_back(std::move(goal));
  }

  const PrimitiveCatalog& primitives_;
  Program& p_;
  std::string robot_override_;  ///< --robot: tasks are checked against it, whatever their scene names
  std::map<std::string, Definition> classes_seen_, robots_seen_, actions_seen_, scenes_seen_, tasks_seen_, goals_seen_,
      campaigns_seen_;
  std::set<std::string> broken_actions_, broken_classes_, broken_robots_, broken_scenes_;
  bool std_loaded_ = false;
  /// Per scene, where each object's position is written: its geometry problems are reported there.
  std::map<std::string, std::map<std::string, Definition>> object_sites_;
  std::set<std::tuple<std::string, std::string, std::string>> reach_reported_;  ///< (scene, object, robot)  ///< whether std.act is among the files: if not, unknown names hint at it
  /// Per action, where each named grasp type of a hand_preshape call is written.
  std::map<std::string, std::vector<std::pair<std::string, Definition>>> preshape_sites_;
  /// (action, robot, grasp type) already reported at its hand_preshape call.
  std::set<std::tuple<std::string, std::string, std::string>> preshapes_reported_;
  std::map<std::string, std::set<std::string>> broken_objects_;  // by scene
};

}  // namespace

void lower(const std::vector<ParsedFile*>& files, const PrimitiveCatalog& primitives, Program& program,
           const std::string& robot) {
  Lowerer(primitives, program, robot).run(files);
}

}  // namespace lam::dsl
