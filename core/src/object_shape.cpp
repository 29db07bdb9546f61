#include "lam/core/object_shape.hpp"

#include <stdexcept>

#include <fmt/format.h>

namespace lam {
namespace {

double length_arg(const Call& call, std::string_view arg) {
  const Value* v = call.arg(arg);
  if (!v || !v->quantity()) throw std::invalid_argument(fmt::format("{}(…) needs {} = a length", call.name, arg));
  return v->quantity()->value;
}

Eigen::Vector3d vector_arg(const Value& v, const Call& call, std::string_view arg) {
  if (!v.vector() || v.vector()->elements.size() != 3)
    throw std::invalid_argument(fmt::format("{}(…) needs {} = (x, y, z)", call.name, arg));
  const auto& e = v.vector()->elements;
  return {e[0].value, e[1].value, e[2].value};
}

}  // namespace

ObjectShape ObjectShape::from(const Call& call) {
  ObjectShape s;
  if (call.name == "box") {
    s.kind = Kind::box;
    const Value* size = call.arg("size");
    if (!size) throw std::invalid_argument("box(…) needs size = (x, y, z)");
    s.size = vector_arg(*size, call, "size");
    if (const Value* h = call.arg("handle")) s.handle = vector_arg(*h, call, "handle");
  } else if (call.name == "sphere") {
    s.kind = Kind::sphere;
    s.radius = length_arg(call, "radius");
  } else if (call.name == "cylinder" || call.name == "capsule") {
    s.kind = call.name == "cylinder" ? Kind::cylinder : Kind::capsule;
    s.radius = length_arg(call, "radius");
    s.length = length_arg(call, "length");
  } else if (call.name == "vessel") {
    s.kind = Kind::vessel;
    s.radius = length_arg(call, "radius");
    s.height = length_arg(call, "height");
    s.wall = length_arg(call, "wall");
    if (const Value* h = call.arg("handle")) s.handle = vector_arg(*h, call, "handle");
  } else {
    throw std::invalid_argument(fmt::format("there is no shape '{}' (box, sphere, cylinder, capsule, vessel)", call.name));
  }
  return s;
}

std::string_view ObjectShape::name() const {
  switch (kind) {
    case Kind::box: return "box";
    case Kind::sphere: return "sphere";
    case Kind::cylinder: return "cylinder";
    case Kind::capsule: return "capsule";
    case Kind::vessel: return "vessel";
  }
  return "box";
}

Eigen::Vector3d ObjectShape::half_extents() const {
  switch (kind) {
    case Kind::box: return size / 2;
    case Kind::sphere: return Eigen::Vector3d::Constant(radius);
    case Kind::cylinder: return {radius, radius, length / 2};
    case Kind::capsule: return {length / 2 + radius, radius, radius};  // lying along x
    case Kind::vessel: return {radius, radius, height / 2};
  }
  return Eigen::Vector3d::Zero();
}

std::optional<Eigen::Vector3d> ObjectShape::handle_centre() const {
  if (!handle) return std::nullopt;
  const Eigen::Vector3d half = half_extents();
  const double x = -half.x() - handle->x() / 2;
  // A box's handle stands just over its bottom (a paddle board's); a vessel's is flush with its
  // rim (a saucepan's, a scoop's), so that the open vessel hangs under it.
  if (kind == Kind::vessel) return Eigen::Vector3d(x, 0.0, half.z() - handle->z() / 2);
  return Eigen::Vector3d(x, 0.0, -half.z() + handle->z() / 2 + kHandleClearance);
}

Eigen::Vector3d ObjectShape::bounds_half_extents() const {
  Eigen::Vector3d half = half_extents();
  if (handle) half.x() += handle->x() / 2;
  return half;
}

Eigen::Vector3d ObjectShape::bounds_centre() const {
  return handle ? Eigen::Vector3d(-handle->x() / 2, 0.0, 0.0) : Eigen::Vector3d::Zero();
}

bool ObjectShape::elongated() const {
  if (kind == Kind::capsule || handle) return true;
  return kind == Kind::box && size.x() > kElongation * size.y();
}

double ObjectShape::inner_radius() const { return kind == Kind::vessel ? radius - wall : 0.0; }

}  // namespace lam
