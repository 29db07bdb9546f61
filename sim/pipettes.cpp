// Pipettes (docs/simulation.md, "Pipettes"): a held pipette whose tip is in a liquid draws it up
// into its tube, where it stays, joined to the pipette, as the pipette is lifted and set down.

#include "world.hpp"

#include <algorithm>
#include <cmath>

namespace lam::sim {

void World::draw_liquids() {
  if (attached < 0 || !objects[attached].model.draws || !objects[attached].body) return;
  const Object& pipette = objects[attached];
  const Eigen::Isometry3d pose = body_pose(pipette.body);
  const Eigen::Vector3d up = pose.linear() * Eigen::Vector3d::UnitZ();
  if (up.z() < 0.5) return;  // tip down, or it would pour out again
  const double bore = pipette.shape().inner_radius();
  const double floor = -pipette.half().z() + pipette.shape().wall;  // the tube's inside bottom, its own frame
  const double length = 2 * pipette.half().z() - pipette.shape().wall;
  const Eigen::Vector3d tip = pose * Eigen::Vector3d(0, 0, -pipette.half().z());
  double filled = 0.0;  // how much of the tube the drawn drops take, from its floor up
  for (const Drawn& d : drawn)
    if (d.pipette == attached) filled += 2 * objects[d.object].half().x();
  constexpr double kReach = 0.005;  // m beyond a drop's radius: the tip is in it
  for (std::size_t i = 0; i < objects.size(); ++i) {
    Object& o = objects[i];
    const int index = static_cast<int>(i);
    if (!flows(o) || !o.body || o.removed || index == attached) continue;
    if (std::any_of(drawn.begin(), drawn.end(), [&](const Drawn& d) { return d.object == index; })) continue;
    const double r = o.half().x();
    if (r >= bore || filled + 2 * r > length) continue;
    if ((vec(dBodyGetPosition(o.body)) - tip).norm() > r + kReach) continue;
    // Into the tube, on what it has drawn already, and joined there.
    Eigen::Isometry3d inside = pose;
    inside.translation() = pose * Eigen::Vector3d(0, 0, floor + filled + r);
    set_body_pose(o.body, inside);
    dBodySetLinearVel(o.body, 0, 0, 0);
    dBodySetAngularVel(o.body, 0, 0, 0);
    dJointID joint = dJointCreateFixed(world, nullptr);
    dJointAttach(joint, pipette.body, o.body);
    dJointSetFixed(joint);
    drawn.push_back({index, attached, joint});
    filled += 2 * r;
  }
}

}  // namespace lam::sim
