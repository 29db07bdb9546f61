// Collisions and what the robot feels of them: contact friction, tactile pads, the wrist
// force sensor, and which objects touch and hold each other up.

#include "world.hpp"

#include <algorithm>
#include <cmath>

namespace lam::sim {

void World::collide(dGeomID ga, dGeomID gb) {
  dBodyID ba = dGeomGetBody(ga), bb = dGeomGetBody(gb);
  if (!ba && !bb) return;
  if (ba && bb && dAreConnectedExcluding(ba, bb, dJointTypeContact)) {
    // Bodies joined by a hinge (or the grasp attachment) do not collide, except a held object
    // with the fingers that press it.
    const auto* ia = static_cast<const GeomInfo*>(dGeomGetData(ga));
    const auto* ib = static_cast<const GeomInfo*>(dGeomGetData(gb));
    const bool grip = (ia->kind == GeomInfo::Kind::object && ib->hand) || (ib->kind == GeomInfo::Kind::object && ia->hand);
    if (!grip) return;
  }
  dContact c[kContactsPerPair];
  const int n = dCollide(ga, gb, kContactsPerPair, &c[0].geom, sizeof(dContact));
  if (n == 0) return;
  const auto* ia = static_cast<const GeomInfo*>(dGeomGetData(ga));
  const auto* ib = static_cast<const GeomInfo*>(dGeomGetData(gb));
  const bool soft = ia->pad >= 0 || ib->pad >= 0;
  // Fruit is not a perfect ball: a little rolling and spinning resistance between objects (not
  // for a liquid's drops, which run).
  const auto drop = [&](const GeomInfo* i) { return i->object >= 0 && objects[i->object].liquid >= 0; };
  const bool rolls = ia->kind != GeomInfo::Kind::robot && ib->kind != GeomInfo::Kind::robot && !drop(ia) && !drop(ib);
  for (int k = 0; k < n; ++k) {
    c[k].surface.mode = dContactApprox1 | dContactSoftERP | dContactSoftCFM;
    c[k].surface.mu = std::sqrt(ia->friction * ib->friction);
    if (rolls) {
      c[k].surface.mode |= dContactRolling;
      c[k].surface.rho = c[k].surface.rho2 = kRollingFriction;
      c[k].surface.rhoN = kRollingFriction;
    }
    c[k].surface.soft_erp = 0.2;
    c[k].surface.soft_cfm = soft ? 1e-3 : 1e-5;
    dJointID j = dJointCreateContact(world, contact_group, &c[k]);
    dJointAttach(j, ba, bb);
    if (contacts.size() < kMaxContacts) {
      Contact& rec = contacts.emplace_back();
      rec.a = ia;
      rec.b = ib;
      rec.body_a = ba;
      rec.body_b = bb;
      rec.normal = vec(c[k].geom.normal);  // ODE: the normal pushes geom 1 (a) away from geom 2
      rec.position = vec(c[k].geom.pos);
      dJointSetFeedback(j, &rec.feedback);
    }
  }
}

void World::sense() {
  std::vector<double> pads(pad_force.size(), 0.0);
  touching.clear();
  support.clear();
  std::map<std::pair<int, int>, double> support_force;  // (upper, lower) → the force holding upper up
  Eigen::Vector3d external = Eigen::Vector3d::Zero();
  for (const Contact& c : contacts) {
    const Eigen::Vector3d fa = c.force_on_a();
    // Tactile pads: the normal force on them.
    if (c.a->pad >= 0) pads[c.a->pad] += std::abs(fa.dot(c.normal));
    if (c.b->pad >= 0) pads[c.b->pad] += std::abs(fa.dot(c.normal));
    // The wrist sensor: forces from the world on the hand, and on the held object from
    // anything but the hand (the grip itself is internal).
    const bool a_held = c.a->object >= 0 && c.a->object == attached, b_held = c.b->object >= 0 && c.b->object == attached;
    auto outside = [&](const GeomInfo* g, bool held) { return g->kind != GeomInfo::Kind::robot && !held; };
    if (c.a->hand && outside(c.b, b_held)) external += fa;
    if (c.b->hand && outside(c.a, a_held)) external -= fa;
    if (a_held && !c.b->hand && c.b->kind != GeomInfo::Kind::robot) external += fa;
    if (b_held && !c.a->hand && c.a->kind != GeomInfo::Kind::robot) external -= fa;
    // Touching and support between objects (the table included).
    if (c.a->object >= 0 && c.b->object >= 0 && c.a->object != c.b->object) {
      touching[{std::min(c.a->object, c.b->object), std::max(c.a->object, c.b->object)}] = true;
      const double up = fa.dot(c.normal);
      if (c.normal.z() > 0.7) support_force[{c.a->object, c.b->object}] += up;   // b holds a up
      if (c.normal.z() < -0.7) support_force[{c.b->object, c.a->object}] += up;  // a holds b up
    }
  }
  for (const auto& [pair, f] : support_force) {
    const auto [upper, lower] = pair;
    auto it = support.find(upper);
    if (it == support.end() || f > support_force[{upper, it->second}]) support[upper] = lower;
  }
  const double alpha = kStep / (kWristFilter + kStep);
  // Filtered readings decay towards zero without reaching it: below a micronewton they are zero
  // (the trace then reads 0, not 1e-300, and the arithmetic stays out of slow denormals).
  auto settle = [](double& v) { if (std::abs(v) < 1e-6) v = 0.0; };
  wrist += alpha * (external - wrist);
  for (int k = 0; k < 3; ++k) settle(wrist[k]);
  const double beta = kStep / (kTactileFilter + kStep);
  for (std::size_t i = 0; i < pads.size(); ++i) {
    pad_force[i] += beta * (pads[i] - pad_force[i]);
    settle(pad_force[i]);
  }
}

}  // namespace lam::sim
