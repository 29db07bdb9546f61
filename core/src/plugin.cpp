#include "lam/core/plugin.hpp"

namespace lam {

std::string_view component_kind_name(ComponentKind kind) {
  switch (kind) {
    case ComponentKind::primitive: return "primitive";
    case ComponentKind::sensor: return "sensor";
    case ComponentKind::perception: return "perception";
    case ComponentKind::arm_driver: return "arm driver";
    case ComponentKind::hand_driver: return "hand driver";
    case ComponentKind::backend: return "backend";
  }
  return "?";
}

void PluginRegistrar::add_primitive(PrimitiveSignature signature, ComponentFactory factory) {
  std::string name = signature.name, doc = signature.doc;
  entries_.push_back({ComponentKind::primitive, std::move(name), std::move(doc), std::move(factory), std::move(signature)});
}

void PluginRegistrar::add(ComponentKind kind, std::string name, std::string doc, ComponentFactory factory) {
  entries_.push_back({kind, std::move(name), std::move(doc), std::move(factory), std::nullopt});
}

}  // namespace lam
