#include "lam/core/scene_checks.hpp"

#include <cmath>

#include <Eigen/Core>

#include <fmt/format.h>

#include <optional>

#include "lam/core/object_shape.hpp"
#include "lam/core/scene.hpp"

namespace lam {

namespace {

/// An object's footprint: the box around its shape seen from above, turned by its yaw.
struct Footprint {
  double x = 0, y = 0;    ///< centre
  double hx = 0, hy = 0;  ///< half sizes along the object's own axes
  double yaw = 0;         ///< rad
  double inner = 0;       ///< a vessel's inner radius, else 0
  bool flat = true;       ///< a flat top (box, cylinder, vessel), not a ball's or a lying capsule's

  /// A world offset from the centre, in the object's own axes.
  Eigen::Vector2d local(double wx, double wy) const {
    const double dx = wx - x, dy = wy - y, c = std::cos(yaw), s = std::sin(yaw);
    return {c * dx + s * dy, -s * dx + c * dy};
  }
  /// Half the width of the footprint seen along the world direction (ux, uy).
  double half_width_along(double ux, double uy) const {
    const double c = std::cos(yaw), s = std::sin(yaw);
    return hx * std::abs(c * ux + s * uy) + hy * std::abs(-s * ux + c * uy);
  }
};

/// How far off a round top's crest a resting object may be centred and still stay (m).
constexpr double kCrestTolerance = 0.01;
/// Footprints that meet within this are touching, not overlapping (m): side-by-side placements.
constexpr double kTouching = 0.001;

/// nullopt for an object without a shape (lowering refuses it, saying so).
std::optional<Footprint> footprint(const SceneObject& o, const ClassLibrary& classes) {
  Footprint f;
  f.x = o.at.size() > 0 ? o.at[0] : 0.0;
  f.y = o.at.size() > 1 ? o.at[1] : 0.0;
  f.yaw = o.yaw.value_or(0.0);
  const Value* value = object_property(o, classes, "shape");
  if (!value || !value->call()) return std::nullopt;
  const ObjectShape shape = ObjectShape::from(*value->call());
  const Eigen::Vector3d c = shape.bounds_centre();  // a handle moves the box off the object's position
  f.x += c.x() * std::cos(f.yaw) - c.y() * std::sin(f.yaw);
  f.y += c.x() * std::sin(f.yaw) + c.y() * std::cos(f.yaw);
  f.hx = shape.bounds_half_extents().x();
  f.hy = shape.bounds_half_extents().y();
  f.flat = shape.flat_top();
  if (shape.kind == ObjectShape::Kind::vessel) f.inner = shape.inner_radius();
  return f;
}

/// How deep two footprints overlap (separating axes of the two rectangles); <= 0 when apart.
double overlap_depth(const Footprint& a, const Footprint& b) {
  double depth = 1e9;
  for (const Footprint* f : {&a, &b}) {
    for (double angle : {f->yaw, f->yaw + M_PI / 2}) {
      const double ux = std::cos(angle), uy = std::sin(angle);
      const double gap = std::abs((b.x - a.x) * ux + (b.y - a.y) * uy);
      depth = std::min(depth, a.half_width_along(ux, uy) + b.half_width_along(ux, uy) - gap);
    }
  }
  return depth;
}

std::string place(double x, double y) { return fmt::format("({:.2f}, {:.2f})", x, y); }

}  // namespace

std::string off_table(const Scene& scene, const ClassLibrary& classes, double x, double y) {
  const SceneObject* table = scene.find("table");
  const std::optional<Footprint> table_footprint = table ? footprint(*table, classes) : std::nullopt;
  if (!table_footprint) return {};
  const Footprint& t = *table_footprint;
  const Eigen::Vector2d p = t.local(x, y);
  if (std::abs(p.x()) <= t.hx && std::abs(p.y()) <= t.hy) return {};
  return fmt::format("{} is off the table (its top spans x {:.2f} to {:.2f} m, y {:.2f} to {:.2f} m)", place(x, y),
                     t.x - t.half_width_along(1, 0), t.x + t.half_width_along(1, 0), t.y - t.half_width_along(0, 1),
                     t.y + t.half_width_along(0, 1));
}

std::string beyond_reach(const RobotDecl& robot, double x, double y) {
  const Eigen::Vector3d base = robot.base();
  const double d = std::hypot(x - base.x(), y - base.y());
  if (d <= robot.reach()) return {};
  return fmt::format("{:.2f} m from the base of {}, which reaches {:.2f} m", d, robot.name, robot.reach());
}

std::vector<PlacementProblem> check_placements(const Scene& scene, const ClassLibrary& classes) {
  std::vector<PlacementProblem> out;
  std::vector<std::pair<const SceneObject*, Footprint>> below;  // resting objects, in the order they are placed
  for (const SceneObject& o : scene.objects) {
    if (o.name == "table") continue;
    const std::optional<Footprint> shaped = footprint(o, classes);
    if (!shaped) continue;
    const Footprint& f = *shaped;
    if (std::string why = off_table(scene, classes, f.x, f.y); !why.empty()) {
      out.push_back({o.name, fmt::format("{} at {}", o.name, why)});
      continue;
    }
    if (o.at.size() != 2) continue;  // placed at a height of its own: not rested on anything
    for (const auto& [other, g] : below) {
      const double depth = overlap_depth(f, g);
      if (depth <= kTouching) continue;
      const Eigen::Vector2d c = g.local(f.x, f.y);
      const bool inside = g.inner > 0 && c.norm() + std::hypot(f.hx, f.hy) <= g.inner;
      const bool centred = g.flat ? std::abs(c.x()) <= g.hx && std::abs(c.y()) <= g.hy : c.norm() <= kCrestTolerance;
      if (inside || centred) continue;
      const double apart = depth;
      const std::string message =
          fmt::format("{} at {} overlaps {} at {}: it would rest on {}'s {}; move it {:.1f} cm apart, or centre it on {}",
                      o.name, place(f.x, f.y), other->name, place(g.x, g.y), other->name, g.inner > 0 ? "rim" : "edge",
                      100 * apart, other->name);
      out.push_back({o.name, message});
      break;
    }
    below.push_back({&o, f});
  }
  return out;
}

}  // namespace lam
