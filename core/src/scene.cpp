#include "lam/core/scene.hpp"

#include "lam/core/primitive.hpp"

namespace lam {

const SceneObject* Scene::find(std::string_view object) const {
  for (const SceneObject& o : objects) {
    if (o.name == object) return &o;
  }
  return nullptr;
}

std::vector<std::string> Scene::object_names() const {
  std::vector<std::string> out;
  for (const SceneObject& o : objects) out.push_back(o.name);
  return out;
}

const Value* object_property(const SceneObject& object, const ClassLibrary& classes, std::string_view property) {
  auto it = object.overrides.find(std::string(property));
  return it != object.overrides.end() ? &it->second : classes.property(object.cls, property);
}

std::span<const ParamSpec> scene_property_specs() {
  static const std::vector<ParamSpec> kProps = [] {
    auto spec = [](std::string name, ParamKind kind, Dimension d, std::string doc) {
      return make_param(std::move(name), kind, d, std::move(doc));
    };
    return std::vector<ParamSpec>{
        spec("gravity", ParamKind::vector, Dimension::none, "gravity in m/s², world frame"),
        spec("noise", ParamKind::quantity, Dimension::length, "std. deviation of perceived positions"),
        spec("yaw_noise", ParamKind::quantity, Dimension::angle, "std. deviation of perceived yaw"),
        spec("seed", ParamKind::quantity, Dimension::none, "random seed of the run"),
        spec("time_limit", ParamKind::quantity, Dimension::time, "simulated time an action may take before it fails"),
        spec("retries", ParamKind::quantity, Dimension::none,
             "recoveries an action may make before it fails (thesis 4.1); 0: no error handling"),
    };
  }();
  return kProps;
}

}  // namespace lam
