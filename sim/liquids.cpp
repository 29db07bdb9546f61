// Liquids as particles (a class with `particles = N`): poured into a vessel, seen as one object.

#include "world.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <fmt/format.h>

namespace lam::sim {

void World::add_liquid(const SceneObject& o, ObjectModel model, const Eigen::Vector3d& at) {
  Object parent;
  parent.name = o.name;
  parent.cls = o.cls;
  parent.model = std::move(model);
  parent.spec = o;
  parent.root = o.name;
  const double r = parent.model.shape.radius, mass = parent.model.mass;
  const int count = parent.model.particles;
  const int index = static_cast<int>(objects.size());
  objects.push_back(std::move(parent));
  object_index[o.name] = index;
  // Where they go: a square grid of columns inside the vessel (or a 4 × 4 heap on a surface).
  const Object* vessel = nullptr;
  for (const Object& v : objects)
    if (v.is_vessel() && v.body && (vec(dBodyGetPosition(v.body)) - at).head<2>().norm() < v.shape().inner_radius()) vessel = &v;
  const double pitch = 2 * r + 0.001;
  std::vector<Eigen::Vector2d> columns;
  const double reach = vessel ? vessel->shape().inner_radius() - r - 0.001 : 2 * pitch;
  const Eigen::Vector2d centre = vessel ? Eigen::Vector2d(vec(dBodyGetPosition(vessel->body)).head<2>()) : at.head<2>();
  for (double x = -reach; x <= reach + 1e-9; x += pitch)
    for (double y = -reach; y <= reach + 1e-9; y += pitch)
      if (std::hypot(x, y) <= reach + 1e-9) columns.push_back(centre + Eigen::Vector2d(x, y));
  if (columns.empty()) columns.push_back(centre);
  Object probe;  // a particle, where the lowest would rest
  probe.model.shape = objects[index].shape();
  const double floor = rest_height(probe, Eigen::Vector3d(centre.x(), centre.y(), 0.0));
  SceneObject spec = o;
  ObjectModel particle = objects[index].model;  // the liquid's, its mass shared
  particle.mass = mass / count;
  for (int k = 0; k < count; ++k) {
    spec.name = particle.name = fmt::format("{}~{}", o.name, k + 1);
    const Eigen::Vector2d xy = columns[static_cast<std::size_t>(k) % columns.size()];
    const double z = floor + r + 5e-4 + pitch * static_cast<double>(static_cast<std::size_t>(k) / columns.size());
    const int p = add_object(spec, particle, Eigen::Vector3d(xy.x(), xy.y(), z), false);
    objects[p].liquid = index;
    objects[index].particles.push_back(p);
  }
}

double World::liquid_distance(const Object& liquid, int other) const {
  std::vector<double> d;
  for (int p : liquid.particles) d.push_back(distance(p, other));
  if (d.empty()) return 1e9;
  std::nth_element(d.begin(), d.begin() + static_cast<long>(d.size() / 2), d.end());
  return d[d.size() / 2];
}

std::pair<Eigen::Vector3d, Eigen::Vector3d> World::liquid_box(const Object& liquid) const {
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(1e9), hi = Eigen::Vector3d::Constant(-1e9);
  for (int p : liquid.particles) {
    const auto [l, h] = aabb(objects[p]);
    lo = lo.cwiseMin(l);
    hi = hi.cwiseMax(h);
  }
  return {lo, hi};
}

}  // namespace lam::sim
