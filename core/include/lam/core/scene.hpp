#pragma once
// Scenes: a robot, objects of classes placed in the world frame, and scene settings.

#include <map>
#include <optional>
#include <string>
#include <vector>

#include "lam/core/object_class.hpp"
#include "lam/core/value.hpp"

namespace lam {

struct SceneObject {
  std::string name;
  std::string cls;
  std::vector<double> at;  ///< (x, y) resting on what is below, or (x, y, z) of the centre, metres
  std::optional<double> yaw;                ///< radians
  std::map<std::string, Value> overrides;   ///< properties that replace the class's
};

struct Scene {
  std::string name;
  std::optional<std::string> robot;
  std::vector<double> robot_at;  ///< empty: the origin
  std::vector<SceneObject> objects;
  std::map<std::string, Value> properties;  ///< gravity, noise, seed, …

  const SceneObject* find(std::string_view object) const;
  std::vector<std::string> object_names() const;
};

/// An object's property: its own override in the scene, else its class's (with inheritance);
/// nullptr when neither sets it.
const Value* object_property(const SceneObject& object, const ClassLibrary& classes, std::string_view property);

/// The scene settings a `scene` block may set.
std::span<const struct ParamSpec> scene_property_specs();

}  // namespace lam
