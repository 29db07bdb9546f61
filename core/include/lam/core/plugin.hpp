#pragma once
// What a plugin library sees (docs/plugins.md): the API version it was built for and the registrar it
// adds its components to. A plugin is one shared library whose .cpp ends with
//
//   LAM_PLUGIN(registrar) {
//     registrar.add_primitive(signature, [] { return std::make_unique<MyPrimitive>(); });
//   }
//
// The host checks lam_plugin_api_version() before calling lam_register_plugin().

#include <functional>
#include <optional>
#include <memory>
#include <string>
#include <vector>

#include <boost/config.hpp>

#include "lam/core/primitive.hpp"

namespace lam {

/// Raised when a plugin's components change incompatibly; a plugin built for another version is
/// refused, never called.
inline constexpr int plugin_api_version = 8;  // 2: HandDriver::finger_reach; 3: its lead, PrimitiveContext::fingers_lead; 4: ParamSpec::needs, ::excludes; 5: ::forms; 6: SimulationControl::divergence; 7: FingerReach::palm; 8: ::palm_out

enum class ComponentKind { primitive, sensor, perception, arm_driver, hand_driver, backend };
std::string_view component_kind_name(ComponentKind kind);

/// The base of every component a plugin makes. Components are made by the plugin and destroyed
/// through this virtual destructor, inside the plugin's code.
class BOOST_SYMBOL_VISIBLE Component {
 public:
  virtual ~Component() = default;
};

/// A factory makes a new component each call; it may throw to say it cannot.
using ComponentFactory = std::function<std::unique_ptr<Component>()>;

/// One component a plugin offers.
struct ComponentEntry {
  ComponentKind kind = ComponentKind::primitive;
  std::string name;
  std::string doc;
  ComponentFactory factory;
  /// For primitives: the parameters, so `lamrun check` validates calls without running them.
  std::optional<PrimitiveSignature> signature;
};

class PluginRegistrar {
 public:
  /// A primitive with its signature (name, parameters with units and defaults).
  void add_primitive(PrimitiveSignature signature, ComponentFactory factory);
  /// Any other component.
  void add(ComponentKind kind, std::string name, std::string doc, ComponentFactory factory);

  std::vector<ComponentEntry>& entries() { return entries_; }

 private:
  std::vector<ComponentEntry> entries_;
};

}  // namespace lam

/// Defines the plugin's two entry points; follow it with the body of the registration function.
#define LAM_PLUGIN(registrar)                                                         \
  extern "C" BOOST_SYMBOL_EXPORT int lam_plugin_api_version() { return ::lam::plugin_api_version; } \
  extern "C" BOOST_SYMBOL_EXPORT void lam_register_plugin(::lam::PluginRegistrar& registrar)
