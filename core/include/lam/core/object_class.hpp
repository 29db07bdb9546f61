#pragma once
// Object classes (docs/dsl.md): shapes, masses, friction, grasp type and the properties the
// physics of later parts needs. A class may extend another and override its properties.

#include <map>
#include <optional>
#include <span>
#include <string>

#include "lam/core/primitive.hpp"
#include "lam/core/value.hpp"

namespace lam {

/// The shapes of `shape = …` as signatures: box, sphere, cylinder, capsule, vessel.
std::span<const PrimitiveSignature> shape_signatures();

/// The properties a class or an object may set, with kind and dimension. `shape` takes one of
/// shape_signatures(); the rest are listed in docs/dsl.md.
std::span<const ParamSpec> object_property_specs();

struct ObjectClass {
  std::string name;
  std::string parent;                      ///< empty for a root class
  std::map<std::string, Value> properties; ///< the class's own, not the inherited ones
};

/// Classes by name, with inheritance resolved on lookup.
class ClassLibrary {
 public:
  /// Adds a class; throws std::invalid_argument when the name is taken.
  void add(ObjectClass cls);
  const ObjectClass* find(std::string_view name) const;
  std::vector<std::string> names() const;
  /// The value of a property for a class, looking through its parents; nullptr when unset.
  const Value* property(std::string_view cls, std::string_view property) const;
  /// True when `cls` is `ancestor` or extends it, directly or not.
  bool is_a(std::string_view cls, std::string_view ancestor) const;

 private:
  std::map<std::string, ObjectClass, std::less<>> classes_;
};

}  // namespace lam
