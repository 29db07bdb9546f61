// Threads (docs/simulation.md, "Threads"): a lid (a class with `thread_pitch` and `thread_turns`)
// screwed onto a vessel is held to it by a piston joint along the vessel's axis whose slide
// follows its turn, pitch per turn; turned out by its turns it comes free. A free lid set centred
// on a vessel's rim sits on the thread's start: turned the tightening way it goes down the thread,
// lifted before the thread has bitten it comes off.

#include "world.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <fmt/format.h>

namespace lam::sim {

namespace {
constexpr double kThreadForce = 200.0;    // N the thread holds along its axis: a screwed lid lifts its jar
constexpr double kThreadFriction = 0.01;  // N m against turning in the thread
constexpr double kSeatedTorque = 0.05;    // N m: seated, it turns only this hard (tight, or to break it loose)
constexpr double kThreadTrack = 0.02;     // s in which the slide catches up with the turn
constexpr double kCatchOffset = 0.004;    // m a free lid's axis may be off the vessel's for the thread to catch
constexpr double kCatchTilt = 0.17;       // rad (10°) between the two axes
constexpr double kCatchGap = 0.005;       // m between the lid's bottom and the rim
constexpr double kStart = 0.17;           // rad (10°): the thread's start, where a lid only sits on it
constexpr double kBite = 0.35;            // rad (20°) beyond the start before it holds fully
constexpr double kLiftOff = 0.002;        // m a lid not yet bitten rises off the thread's start to come free

Eigen::Vector3d axis_of(dBodyID b) { return body_pose(b).linear().col(2); }
// How fast a lid turns on a vessel, anticlockwise about the vessel's axis.
double turn_rate(dBodyID lid, dBodyID vessel) {
  return (vec(dBodyGetAngularVel(lid)) - vec(dBodyGetAngularVel(vessel))).dot(axis_of(vessel));
}
}  // namespace

bool World::catches_thread(const Thread& t, int vessel) const {
  const Object& lid = objects[t.lid];
  const Object& v = objects[vessel];
  if (!v.is_vessel() || v.removed || !v.body || !lid.body) return false;
  const Eigen::Isometry3d vp = body_pose(v.body), lp = body_pose(lid.body);
  const Eigen::Vector3d axis = vp.linear().col(2);
  if (std::acos(std::clamp(axis.dot(lp.linear().col(2)), -1.0, 1.0)) > kCatchTilt) return false;
  const Eigen::Vector3d d = lp.translation() - vp.translation();
  if ((d - d.dot(axis) * axis).norm() > kCatchOffset) return false;
  // The lid's bottom on the rim.
  const double gap = d.dot(axis) - lid.half().z() - v.half().z();
  return std::abs(gap) < kCatchGap;
}

void World::engage_thread(Thread& t, int vessel, double turned) {
  const Object& v = objects[vessel];
  t.vessel = vessel;
  t.joint = dJointCreatePiston(world, nullptr);
  dJointAttach(t.joint, objects[t.lid].body, v.body);
  const Eigen::Vector3d c = body_pose(v.body).translation(), axis = axis_of(v.body);
  dJointSetPistonAnchor(t.joint, c.x(), c.y(), c.z());
  dJointSetPistonAxis(t.joint, axis.x(), axis.y(), axis.z());
  t.turned = turned;
  t.seat = dJointGetPistonPosition(t.joint) - t.pitch * turned / (2 * M_PI);
}

bool World::sit_on_thread(Thread& t, double turned) {
  for (std::size_t v = 0; v < objects.size(); ++v) {
    if (static_cast<int>(v) == t.lid || !catches_thread(t, static_cast<int>(v))) continue;
    engage_thread(t, static_cast<int>(v), turned);
    return true;
  }
  return false;
}

void World::screw_lids_on() {
  for (std::size_t i = 0; i < objects.size(); ++i) {
    const Object& lid = objects[i];
    if (!lid.model.thread || !lid.solid()) continue;
    Thread t;
    t.lid = static_cast<int>(i);
    t.pitch = lid.model.thread->pitch;
    t.turns = lid.model.thread->turns;
    threads.push_back(t);
    sit_on_thread(threads.back(), 0.0);  // a lid that starts centred on a vessel's rim is screwed on tight
  }
}

void World::drive_threads() {
  for (Thread& t : threads) {
    if (!t.joint) continue;
    const double rate = turn_rate(objects[t.lid].body, objects[t.vessel].body);
    const double below = t.height() - dJointGetPistonPosition(t.joint);  // pressed down the thread
    // The slide follows the turn. Pressed down, the thread bears it in full; pulled up, within its
    // first 10° it does not hold (a lid set on a jar lifts off again), and fully 20° further in.
    const double bitten = std::clamp((t.free_at() - t.turned - kStart) / kBite, 0.0, 1.0);
    dJointSetPistonParam(t.joint, dParamVel, t.pitch / (2 * M_PI) * rate + below / kThreadTrack);
    dJointSetPistonParam(t.joint, dParamFMax, below > 0.0 ? kThreadForce : kThreadForce * bitten);
    dJointSetPistonParam(t.joint, dParamVel2, 0.0);
    dJointSetPistonParam(t.joint, dParamFMax2, t.turned <= 0.0 ? kSeatedTorque : kThreadFriction);
  }
}

void World::turn_threads() {
  for (Thread& t : threads) {
    const Object& lid = objects[t.lid];
    if (t.joint && (lid.removed || objects[t.vessel].removed)) {
      dJointDestroy(t.joint);
      t.joint = nullptr;
    }
    if (lid.removed) continue;
    if (t.joint) {
      // Turning the loosening way (anticlockwise about the vessel's axis, a right-hand thread)
      // raises it; seated, it goes no further in; turned out to the thread's start, it sits there
      // turning until it is lifted off.
      t.turned = std::clamp(t.turned + turn_rate(lid.body, objects[t.vessel].body) * kStep, 0.0, t.free_at());
      const double risen = dJointGetPistonPosition(t.joint) - t.height();
      if (t.free_at() - t.turned < kStart && risen > kLiftOff) {
        dJointDestroy(t.joint);
        t.joint = nullptr;
        t.vessel = -1;
      }
      continue;
    }
    sit_on_thread(t, t.free_at());  // a free lid set on a rim sits on the start of the vessel's thread
  }
}

}  // namespace lam::sim
