// Parts joined to their whole (docs/simulation.md, "Breaking off"): an object whose class sets
// `break_force` is held by a fixed joint to each object it touches when the scene starts, and the
// joint breaks once the force or the torque it carries passes the class's thresholds.

#include "world.hpp"

#include <cmath>
#include <stdexcept>

#include <fmt/format.h>

namespace lam::sim {

namespace {
// A part stands against its whole face to face; the scene checks allow 1 mm between faces.
constexpr double kJoinGap = 0.002;
// The joint's load is low-pass filtered over 50 ms: the iterative solver's constraint forces
// jitter by about a newton from step to step while fingers squeeze the part, which is no pull.
constexpr double kBondFilter = 0.05;
}  // namespace

void World::join_parts() {
  for (std::size_t i = 0; i < objects.size(); ++i) {
    Object& part = objects[i];
    if (!part.model.break_force || !part.solid()) continue;
    std::size_t joined = 0;
    for (std::size_t j = 0; j < objects.size(); ++j) {
      const Object& whole = objects[j];
      if (j == i || !whole.solid() || whole.removed) continue;
      if (distance(static_cast<int>(i), static_cast<int>(j)) > kJoinGap) continue;
      ++joined;
      // Two parts against each other are joined once, with the first one's thresholds.
      if (whole.model.break_force && j < i) continue;
      Bond b;
      b.part = static_cast<int>(i);
      b.whole = static_cast<int>(j);
      b.break_force = *part.model.break_force;
      // Where the part meets the whole: the middle of its face towards the whole's centre.
      const Eigen::Isometry3d pose = body_pose(part.body);
      const Eigen::Vector3d toward = pose.linear().transpose() * (body_pose(whole.body).translation() - pose.translation());
      Eigen::Index axis = 0;
      toward.cwiseAbs().cwiseQuotient(part.half()).maxCoeff(&axis);
      b.face = Eigen::Vector3d::Zero();
      b.face[axis] = std::copysign(part.half()[axis], toward[axis]);
      // Absent, the torque that breaks it is the break force at the part's centre, levered about
      // the face: it snaps as readily bent as pulled.
      b.break_torque = part.model.break_torque.value_or(b.break_force * part.half()[axis]);
      bonds.push_back(b);
    }
    if (joined == 0)
      throw std::invalid_argument(fmt::format(
          "object {}: break_force makes it a part of what it touches, and it touches nothing but the table "
          "(place it face to face against its whole)",
          part.name));
  }
  // The joints are made once every part's neighbours are known, so that a part joined to a part
  // is found either way round.
  for (Bond& b : bonds) {
    b.joint = dJointCreateFixed(world, nullptr);
    dJointAttach(b.joint, objects[b.part].body, objects[b.whole].body);
    dJointSetFixed(b.joint);
    dJointSetFeedback(b.joint, &b.feedback);
  }
}

void World::break_bonds() {
  const double a = kStep / (kBondFilter + kStep);
  for (Bond& b : bonds) {
    if (!b.joint) continue;
    const Object& part = objects[b.part];
    bool broke = part.removed || objects[b.whole].removed;  // cut, or taken away by a fault
    if (!broke) {
      // The load on the part, and its torque about the face it is joined at.
      const Eigen::Isometry3d pose = body_pose(part.body);
      const Eigen::Vector3d f = vec(b.feedback.f1);
      const Eigen::Vector3d lever = pose.translation() - pose * b.face;
      const Eigen::Vector3d t = vec(b.feedback.t1) + lever.cross(f);
      b.force += a * (f.norm() - b.force);
      b.torque += a * (t.norm() - b.torque);
      broke = b.force > b.break_force || b.torque > b.break_torque;
    }
    if (broke) {
      dJointDestroy(b.joint);
      b.joint = nullptr;
    }
  }
}

}  // namespace lam::sim
