// The grasp attachment (docs/simulation.md): made when pads of two fingers press an object from
// opposite sides as the hand closes, broken when they let go or the load beats friction.

#include "world.hpp"

#include <algorithm>
#include <cmath>

namespace lam::sim {

void World::update_attachment() {
  if (attached >= 0) {
    // What the hand does to the object: the attachment's force plus the fingers' contact forces.
    // The squeeze cancels in it; the weight, the inertia and any push from outside do not.
    double pressed = 0.0;
    Eigen::Vector3d carried = vec(attachment_feedback.f2);
    for (const Contact& c : contacts) {
      const bool a_is = c.a->object == attached, b_is = c.b->object == attached;
      if ((a_is && c.b->hand) || (b_is && c.a->hand)) carried += a_is ? c.force_on_a() : Eigen::Vector3d(-c.force_on_a());
      if ((c.a->pad >= 0 && b_is) || (c.b->pad >= 0 && a_is)) pressed += std::abs(c.force_on_a().dot(c.normal));
    }
    // The fingers opened: let go. More load than friction at the pads holds: it slips.
    slack_time = pressed < kReleaseForce ? slack_time + kStep : 0.0;
    const double mu = std::sqrt(kPadFriction * objects[attached].model.friction);
    slip_time = carried.norm() > mu * pressed ? slip_time + kStep : 0.0;
    if (slack_time > 0.03 || slip_time > 0.05) detach();
    return;
  }
  // Pads of two fingers pressing one object from opposing sides make the grip, when the hand
  // closes to grasp (a preshape moving the fingers to positions never grips, as on a real hand
  // whose preshape is made in free space).
  const bool grasping = (hand_mode == HandMode::velocity && closing) || hand_mode == HandMode::hold;
  if (!grasping) return;
  std::map<int, std::vector<std::pair<double, Eigen::Vector3d>>> per_object;  // object → per finger (force, direction)
  const int fingers = pad_fingers.empty() ? 0 : *std::max_element(pad_fingers.begin(), pad_fingers.end()) + 1;
  for (const Contact& c : contacts) {
    const GeomInfo* pad = c.a->pad >= 0 ? c.a : (c.b->pad >= 0 ? c.b : nullptr);
    const GeomInfo* other = pad == c.a ? c.b : c.a;
    if (!pad || other->kind != GeomInfo::Kind::object) continue;
    auto& f = per_object[other->object];
    f.resize(fingers, {0.0, Eigen::Vector3d::Zero()});
    const Eigen::Vector3d fa = c.force_on_a();
    const Eigen::Vector3d on_pad = pad == c.a ? fa : Eigen::Vector3d(-fa);
    auto& [force, dir] = f[pad_fingers[pad->pad]];
    force += std::abs(on_pad.dot(c.normal));
    dir += on_pad;
  }
  for (const auto& [object, f] : per_object) {
    if (!objects[object].solid()) continue;  // a grip holds solids only
    // Opposing across the palm: the pushes' components square to the palm axis point apart.
    const Eigen::Vector3d palm_axis = tcp.orientation * Eigen::Vector3d::UnitZ();
    auto across = [&](const Eigen::Vector3d& v) { return Eigen::Vector3d(v - v.dot(palm_axis) * palm_axis).normalized(); };
    bool opposing = false;
    for (int i = 0; i < fingers; ++i) {
      for (int j = i + 1; j < fingers; ++j) {
        if (f[i].first < kAttachForce || f[j].first < kAttachForce) continue;
        if (across(f[i].second).dot(across(f[j].second)) < -0.3) opposing = true;
      }
    }
    if (!opposing) continue;
    attachment = dJointCreateFixed(world, nullptr);
    dJointAttach(attachment, groups[palm_group].body, objects[object].body);
    dJointSetFixed(attachment);
    dJointSetFeedback(attachment, &attachment_feedback);
    attached = object;
    slack_time = slip_time = 0.0;
    break;
  }
}

void World::detach() {
  if (attachment) dJointDestroy(attachment);
  attachment = nullptr;
  attached = -1;
}

}  // namespace lam::sim
