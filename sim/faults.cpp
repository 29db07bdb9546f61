#include "world.hpp"

#include <cmath>
#include <stdexcept>

#include <fmt/format.h>

namespace lam::sim {

// The fault operations of a task (thesis chapter 4; docs/dsl.md): the world's objects moved,
// removed, or taken out of the hand, at the moments the task says.
void OdeBackend::apply_fault(const Call& op) {
  World& w = *world_;
  if (op.name == "snatch") {
    // The held object is taken out of the hand and set on the table nearby, out of the fingers'
    // reach and where nothing else stands (thesis Figure 4.4).
    if (w.attached < 0) return;
    const int index = w.attached;
    World::Object& o = w.objects[index];
    w.detach();
    Eigen::Isometry3d pose = body_pose(o.body);
    pose.linear() = Eigen::Matrix3d::Identity();
    const Eigen::Vector3d from = pose.translation();
    for (int k = 0; k < 16; ++k) {  // out of the fingers' reach: 12 cm away or more
      const double a = M_PI / 4 * k, r = 0.12 + 0.06 * (k / 8);
      const Eigen::Vector3d at = from + r * Eigen::Vector3d(std::cos(a), std::sin(a), 0.0);
      if (w.free_on_table(o, at, index)) {
        pose.translation() = Eigen::Vector3d(at.x(), at.y(), w.rest_height(o, at) + o.half().z() + 5e-4);
        break;
      }
    }
    set_body_pose(o.body, pose);
    return;
  }
  const std::string name = op.args.empty() || !op.args[0].value.symbol() ? std::string() : op.args[0].value.symbol()->name;
  auto it = w.object_index.find(name);
  if (it == w.object_index.end() || w.objects[it->second].removed)
    throw std::invalid_argument(fmt::format("{}: there is no object '{}'", op.name, name));
  World::Object& o = w.objects[it->second];
  if (!o.particles.empty()) throw std::invalid_argument(fmt::format("{}: '{}' is a liquid; faults act on solid objects", op.name, name));
  if (!o.body) throw std::invalid_argument(fmt::format("{}: '{}' is fixed in the world", op.name, name));
  if (w.attached == it->second) w.detach();
  if (op.name == "remove") {
    for (dGeomID g : o.geoms) dGeomDestroy(g);
    dBodyDestroy(o.body);
    o.geoms.clear();
    o.body = nullptr;
    o.removed = true;
    return;
  }
  const Value* by = op.arg("by");
  const Value* to = op.arg("to");
  const auto& e = (by ? by : to)->vector()->elements;
  const Eigen::Vector3d v(e[0].value, e[1].value, e.size() > 2 ? e[2].value : 0.0);
  Eigen::Isometry3d pose = body_pose(o.body);
  if (by) pose.translation() += v;
  else pose.translation() = Eigen::Vector3d(v.x(), v.y(), e.size() > 2 ? v.z() : pose.translation().z());
  if (e.size() == 2 || (by && v.z() == 0.0)) {
    // Set down on whatever is at the new place (lifting it out of the way of the old one).
    const Eigen::Vector3d at = pose.translation();
    pose.translation().z() = 10.0;
    set_body_pose(o.body, pose);
    pose.translation().z() = w.rest_height(o, at) + o.half().z() + 5e-4;
  }
  set_body_pose(o.body, pose);
}

}  // namespace lam::sim
