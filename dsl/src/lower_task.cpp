// Lowering tasks (invocations bound to a scene, reach and grasp-type checks), faults and goals.

#include "lowerer.hpp"

#include <algorithm>
#include <cmath>

#include <fmt/ranges.h>

#include "lam/core/did_you_mean.hpp"
#include "lam/core/scene_checks.hpp"

namespace lam::dsl::lowering {

void Lowerer::add_task(ErrorHandler& h, const ast::Task& t) {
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

const RobotDecl* Lowerer::task_robot(const Scene& scene) const {
  const std::string name = !robot_override_.empty() && p_.robots.count(robot_override_) ? robot_override_
                                                                                           : scene.robot.value_or("");
  auto it = p_.robots.find(name);
  return it == p_.robots.end() ? nullptr : &it->second;
}

void Lowerer::check_reach(ErrorHandler& h, const ast::Invocation& inv, const Invocation& bound, const Scene& scene) {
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

Invocation Lowerer::invocation(ErrorHandler& h, const ast::Invocation& inv, const ActionDef& action, const Scene& scene) {
  Invocation out;
  out.action = action.id;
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
    bind_parameter(h, b.name, b.value, action, std::move(v), out.params);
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

void Lowerer::check_preshapes(ErrorHandler& h, const ast::Invocation& inv, const ActionDef& action, const Scene& scene,
                              const Invocation& bound) {
  const RobotDecl* decl = task_robot(scene);
  if (!decl) return;
  const RobotDecl& robot = *decl;
  const std::vector<std::string> shapes = robot.preshapes();
  std::set<std::string> reported;
  auto require = [&](const std::string& shape, const std::string& why) {
    if (std::find(shapes.begin(), shapes.end(), shape) != shapes.end() || !reported.insert(shape).second) return;
    if (why == "uses") {
      // A grasp type named in an action of the task's own file: the mistake is where it is
      // named (hand_preshape's shape). (An action of a library used on a robot without the grasp
      // type is the task's mistake, reported at the task below.)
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
  // The handled object's class grasp, for a grasp-type parameter left out; false once reported missing.
  auto class_grasp = [&]() -> bool {
    auto held = bound.roles.find(action.handled());
    if (held == bound.roles.end()) return true;
    const SceneObject* object = scene.find(held->second);
    const Value* grasp = object_property(*object, p_.classes, "grasp");
    if (!grasp) {
      h.error(h.where(inv.action), fmt::format("{} grasps {} with its class's grasp, but class {} sets no 'grasp'",
                                               action.id, object->name, object->cls));
      return false;
    }
    require(grasp->symbol()->name, fmt::format("grasps {} with its", object->name));
    return true;
  };
  for (const auto& step : action.steps) {
    for (const PrimitiveCall& c : step) {
      const PrimitiveSignature* signature = primitives_.find(c.name);
      if (!signature) continue;
      for (const ParamSpec& param : signature->params) {
        if (param.kind != ParamKind::grasp_type) continue;
        if (const Value* shape = c.arg(param.name)) require(shape->symbol()->name, "uses");
        else if (!class_grasp()) return;
      }
    }
  }
}

void Lowerer::check_same_object(ErrorHandler& h, Iterator at, const ActionDef& action, Role r1, Role r2,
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

std::optional<Fault> Lowerer::fault_of(ErrorHandler& h, const ast::Fault& f, const std::vector<const ActionDef*>& actions,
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

bool Lowerer::check_fault_operation(ErrorHandler& h, const ast::Call& ast_call, const Call& c, const Scene* scene) {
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

void Lowerer::add_goal(ErrorHandler& h, const ast::Goal& g) {
  if (defined_twice(goals_seen_, h, g.name, "goal")) return;
  Goal goal{g.name.name, g.scene.name, {}};
  const Scene* scene = scene_named(h, g.scene);
  for (const ast::Literal& l : g.literals) {
    if (scene && (!object_in(h, *scene, l.a, l.a.name) || !object_in(h, *scene, l.b, l.b.name))) continue;
    goal.literals.push_back({!l.negated, l.a.name, l.b.name});
  }
  p_.goals.push_back(std::move(goal));
}

}  // namespace lam::dsl::lowering
