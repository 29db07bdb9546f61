#include "lowerer.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <filesystem>

#include "declaration_checks.hpp"
#include "lam/core/did_you_mean.hpp"

namespace lam::dsl {

namespace lowering {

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

Quantity ValueLowering::number(const ast::Number& n, const ast::Unit* outer) const {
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

Value ValueLowering::operator()(const ast::Vector& v) const {
  Vector out;
  for (const ast::Number& e : v.elements) out.elements.push_back(number(e, v.unit ? &*v.unit : nullptr));
  return Value{std::move(out)};
}

Call ValueLowering::call(const ast::Call& c) const {
  Call out{c.name.name, {}};
  for (const ast::Arg& a : c.args)
    out.args.push_back({a.name ? a.name->name : std::string(), (*this)(a.value)});
  return out;
}

bool check_property(ErrorHandler& h, const ast::Property& p, const ParamSpec& spec, const Value& v,
                    std::span<const PrimitiveSignature> call_signatures) {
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

bool uses_goal(const ActionDef& action) {
  // `goal` is the DSL's name of the invocation's goal place: whichever primitive argument names
  // it (arm_move's target), the action needs one.
  for (const auto& step : action.steps) {
    for (const PrimitiveCall& call : step) {
      for (const Argument& a : call.args)
        if (a.value.symbol() && a.value.symbol()->name == "goal") return true;
    }
  }
  return false;
}

std::vector<std::string> binding_names(const ActionDef& action) {
  std::vector<std::string> names;
  for (const RoleDecl& d : action.roles)
    if (d.role != Role::manipulator) names.emplace_back(role_name(d.role));
  for (const auto& [param, v] : action.params) names.push_back(param);
  if (uses_goal(action)) names.emplace_back("goal");
  return names;
}

bool bind_parameter(ErrorHandler& h, const ast::Ident& name, const ast::Value& written, const ActionDef& action,
                    Value v, std::map<std::string, Value>& params) {
  auto param = action.params.find(name.name);
  if (param == action.params.end()) {
    h.error(h.where(name), fmt::format("action {} has no role or parameter '{}'{}", action.id, name.name,
                                       did_you_mean(name.name, binding_names(action))));
    return false;
  }
  if (v.data.index() != param->second.data.index()) {
    h.error(h.where(written), fmt::format("parameter '{}' of {} is {}, not {}", name.name, action.id,
                                          kind_name(param->second), kind_name(v)));
    return false;
  }
  params.insert_or_assign(name.name, std::move(v));
  return true;
}

void Lowerer::run(const std::vector<ParsedFile*>& files) {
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
  for_each<ast::Precondition>(files, [&](ErrorHandler& h, const ast::Precondition& p) { add_preconditions(h, p); });
  for_each<ast::Scene>(files, [&](ErrorHandler& h, const ast::Scene& s) { add_scene(h, s); });
  for_each<ast::Task>(files, [&](ErrorHandler& h, const ast::Task& t) { add_task(h, t); });
  for_each<ast::Goal>(files, [&](ErrorHandler& h, const ast::Goal& g) { add_goal(h, g); });
  for_each<ast::Campaign>(files, [&](ErrorHandler& h, const ast::Campaign& c) { add_campaign(h, c); });
}

void Lowerer::note_broken(const ast::Item& item) {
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
    void operator()(const ast::Precondition&) const {}
  };
  boost::apply_visitor(Names{*this}, item.get());
}

bool Lowerer::defined_twice(std::map<std::string, Definition>& seen, ErrorHandler& h, const ast::Ident& name,
                            std::string_view kind) {
  auto [it, fresh] = seen.try_emplace(name.name, Definition{&h, h.where(name)});
  if (fresh) return false;
  h.error(h.where(name), fmt::format("{} '{}' is already defined", kind, name.name));
  it->second.handler->note(it->second.where, fmt::format("'{}' is first defined here", name.name));
  return true;
}

std::optional<Role> Lowerer::role(ErrorHandler& h, const ast::Ident& id) {
  if (auto r = role_from_name(id.name)) return r;
  if (id.name == "free")
    h.error(h.where(id), "'free' is not a role: it is a target of arm_move");
  else
    h.error(h.where(id), fmt::format("unknown role '{}'{}", id.name, did_you_mean(id.name, all_role_names())));
  return std::nullopt;
}

std::string Lowerer::std_hint() const {
  return std_loaded_ ? "" : " (the standard library is not loaded: add import \"std.act\")";
}

const ActionDef* Lowerer::action_named(ErrorHandler& h, const ast::Ident& name) {
  if (const ActionDef* a = p_.ontology.find(name.name)) return a;
  if (!broken_actions_.count(name.name))
    h.error(h.where(name), fmt::format("unknown action '{}'{}{}", name.name,
                                       did_you_mean(name.name, p_.ontology.names()), std_hint()));
  return nullptr;
}

const Scene* Lowerer::scene_named(ErrorHandler& h, const ast::Ident& name) {
  auto it = p_.scenes.find(name.name);
  if (it != p_.scenes.end()) return &it->second;
  if (!broken_scenes_.count(name.name)) {
    std::vector<std::string> names;
    for (const auto& [n, s] : p_.scenes) names.push_back(n);
    h.error(h.where(name), fmt::format("unknown scene '{}'{}", name.name, did_you_mean(name.name, names)));
  }
  return nullptr;
}

bool Lowerer::object_in(ErrorHandler& h, const Scene& scene, const ast::Ident& id, const std::string& name) {
  if (scene.find(name)) return true;
  if (broken_objects_[scene.name].count(name)) return false;  // its own error was reported
  h.error(h.where(id), fmt::format("scene {} has no object '{}'{}", scene.name, name,
                                   did_you_mean(name, scene.object_names())));
  return false;
}

std::optional<int> Lowerer::whole(ErrorHandler& h, const ast::Number& n, const char* what, int lowest) {
  bool ok = true;
  const Quantity q = ValueLowering{h, ok}.number(n, nullptr);
  if (!ok) return std::nullopt;
  if (q.dimension != Dimension::none || q.value != std::floor(q.value) || q.value < lowest || q.value > 1e6) {
    h.error(h.where(n), fmt::format("{} is a whole number from {} to 1000000", what, lowest));
    return std::nullopt;
  }
  return static_cast<int>(q.value);
}

void Lowerer::add_class(ErrorHandler& h, const ast::Class& c) {
  if (defined_twice(classes_seen_, h, c.name, "class")) return;
  ObjectClass cls{c.name.name, c.parent ? c.parent->name : std::string(), {}};
  properties(h, c.properties, object_property_specs(), shape_signatures(), "an object", cls.properties);
  p_.classes.add(std::move(cls));
}

void Lowerer::check_class(ErrorHandler& h, const ast::Class& c) {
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

void Lowerer::properties(ErrorHandler& h, const std::vector<ast::Property>& props,
                         std::span<const ParamSpec> specs, std::span<const PrimitiveSignature> call_signatures,
                         std::string_view owner, std::map<std::string, Value>& out) {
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

void Lowerer::add_robot(ErrorHandler& h, const ast::Robot& r) {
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

}  // namespace lowering

void lower(const std::vector<ParsedFile*>& files, const PrimitiveCatalog& primitives, Program& program,
           const std::string& robot) {
  lowering::Lowerer(primitives, program, robot).run(files);
}

}  // namespace lam::dsl
