// Lowering scenes: the robot line, objects with their classes and positions, the implicit table,
// and the placement checks.

#include "lowerer.hpp"

#include <filesystem>

#include <fmt/ranges.h>

#include "lam/core/did_you_mean.hpp"
#include "lam/core/object_model.hpp"
#include "lam/core/scene_checks.hpp"

namespace lam::dsl::lowering {

std::optional<std::vector<double>> Lowerer::position(ErrorHandler& h, const ast::Vector& v, bool allow_xy) {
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

void Lowerer::robot_line(ErrorHandler& h, const ast::SceneRobot& r, const char* where, std::optional<std::string>& robot,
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

void Lowerer::add_scene(ErrorHandler& h, const ast::Scene& s) {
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
    const std::optional<ObjectShape> shape = class_shape("kitchen_table", p_.classes);
    const double thickness = shape ? 2 * shape->half_extents().z() : 0.04;
    scene.objects.push_back({"table", "kitchen_table", {0.5, 0.0, -thickness / 2}, std::nullopt, {}});
  }
  for (const PlacementProblem& problem : check_placements(scene, p_.classes)) {
    const Definition& site = object_sites_[scene.name][problem.object];
    if (site.handler) site.handler->error(site.where, problem.message);
  }
  p_.scenes.emplace(scene.name, std::move(scene));
}

void Lowerer::scene_object(ErrorHandler& h, const ast::SceneObject& o, Scene& scene) {
  const std::size_t errors_before = h.errors();
  place_object(h, o, scene);
  if (h.errors() != errors_before && !scene.find(o.name.name)) broken_objects_[scene.name].insert(o.name.name);
}

void Lowerer::place_object(ErrorHandler& h, const ast::SceneObject& o, Scene& scene) {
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
  if (!buildable(h, h.where(o.cls), obj)) return;
  scene.objects.push_back(std::move(obj));
}

bool Lowerer::buildable(ErrorHandler& h, Iterator at, const SceneObject& o) {
  try {
    object_model(o, p_.classes);
    return true;
  } catch (const std::invalid_argument& e) {
    std::string why = e.what();
    if (!object_property(o, p_.classes, "shape")) {
      std::vector<std::string> shaped;
      for (const std::string& c : p_.classes.names())
        if (c != o.cls && p_.classes.is_a(c, o.cls) && p_.classes.property(c, "shape")) shaped.push_back(c);
      if (!shaped.empty())
        why += fmt::format(" (a category: take one of its classes, such as {})",
                           fmt::join(shaped.begin(), shaped.begin() + std::min<std::size_t>(3, shaped.size()), ", "));
    }
    h.error(at, why);
    return false;
  }
}

}  // namespace lam::dsl::lowering
