#include "lam/core/object_model.hpp"

#include <cmath>
#include <stdexcept>

#include <fmt/format.h>

namespace lam {
namespace {

std::optional<double> quantity(const SceneObject& o, const ClassLibrary& classes, std::string_view property) {
  const Value* v = object_property(o, classes, property);
  return v && v->quantity() ? std::optional<double>(v->quantity()->value) : std::nullopt;
}

std::optional<std::string> word(const SceneObject& o, const ClassLibrary& classes, std::string_view property) {
  const Value* v = object_property(o, classes, property);
  if (v && v->symbol()) return v->symbol()->name;
  if (v && v->text()) return v->text()->text;
  return std::nullopt;
}

std::optional<DeclaredFrame> declared_frame(const SceneObject& o, const ClassLibrary& classes) {
  const Value* frame = object_property(o, classes, "frame");
  const Value* at = frame && frame->call() ? frame->call()->arg("at") : nullptr;
  if (!at || !at->vector() || at->vector()->elements.size() != 3) return std::nullopt;
  const auto& e = at->vector()->elements;
  return DeclaredFrame{frame->call()->name, Eigen::Vector3d(e[0].value, e[1].value, e[2].value)};
}

}  // namespace

ObjectModel object_model(const SceneObject& o, const ClassLibrary& classes) {
  const auto refuse = [&](const std::string& why) { return std::invalid_argument(fmt::format("object {}: {}", o.name, why)); };
  ObjectModel m;
  m.name = o.name;
  m.cls = o.cls;
  const Value* shape = object_property(o, classes, "shape");
  if (!shape || !shape->call()) throw refuse(fmt::format("its class {} has no shape", o.cls));
  try {
    m.shape = ObjectShape::from(*shape->call());
  } catch (const std::invalid_argument& e) {
    throw refuse(e.what());
  }
  m.mass = quantity(o, classes, "mass").value_or(ObjectModel::kDefaultMass);
  m.friction = quantity(o, classes, "friction").value_or(ObjectModel::kDefaultFriction);
  m.grasp = word(o, classes, "grasp");
  m.color = word(o, classes, "color");
  m.cut_resistance = quantity(o, classes, "cut_resistance");
  m.capacity = quantity(o, classes, "capacity");
  m.break_force = quantity(o, classes, "break_force");
  m.break_torque = quantity(o, classes, "break_torque");
  m.frame = declared_frame(o, classes);
  m.blade = classes.is_a(o.cls, "knife");
  m.draws = classes.is_a(o.cls, "pipette");
  m.flows = classes.is_a(o.cls, "liquid");

  const double particles = quantity(o, classes, "particles").value_or(1.0);
  if (particles < 1.0 || particles > ObjectModel::kMaxParticles || particles != std::floor(particles))
    throw refuse(fmt::format("particles = {} must be a whole number from 1 to {}", particles, ObjectModel::kMaxParticles));
  m.particles = static_cast<int>(particles);
  if (m.liquid() && m.shape.kind != ObjectShape::Kind::sphere)
    throw refuse("a class with particles needs shape = sphere(radius = …)");
  if (m.liquid() && m.break_force) throw refuse("break_force needs a solid object, not a liquid");

  const auto pitch = quantity(o, classes, "thread_pitch"), turns = quantity(o, classes, "thread_turns");
  if (pitch || turns) {
    if (!pitch || !turns) throw refuse("a thread needs both thread_pitch and thread_turns");
    if (*pitch <= 0.0 || *turns <= 0.0) throw refuse("thread_pitch and thread_turns must be above 0");
    if (m.liquid()) throw refuse("a thread needs a solid object, not a liquid");
    m.thread = ThreadSpec{*pitch, *turns};
  }
  return m;
}

std::optional<ObjectShape> class_shape(std::string_view cls, const ClassLibrary& classes) {
  const Value* shape = classes.property(cls, "shape");
  if (!shape || !shape->call()) return std::nullopt;
  return ObjectShape::from(*shape->call());
}

}  // namespace lam
