#include "ode_util.hpp"

#include <algorithm>

namespace lam::sim {

void init_ode() {
  // Closed again when the plugin unloads (or the process ends): ODE's global and per-thread data
  // go with it, and nothing it allocated is left behind, unreachable, in an unmapped library.
  struct Ode {
    Ode() { dInitODE2(0); }
    ~Ode() { dCloseODE(); }
  };
  static const Ode ode;
}

void set_rotation(dGeomID g, const Eigen::Matrix3d& r, bool offset) {
  dMatrix3 m;
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) m[i * 4 + j] = r(i, j);
    m[i * 4 + 3] = 0.0;
  }
  if (offset) dGeomSetOffsetRotation(g, m);
  else dGeomSetRotation(g, m);
}

void set_body_pose(dBodyID b, const Eigen::Isometry3d& t) {
  dBodySetPosition(b, t.translation().x(), t.translation().y(), t.translation().z());
  const Eigen::Quaterniond q(t.linear());
  const dQuaternion dq = {q.w(), q.x(), q.y(), q.z()};
  dBodySetQuaternion(b, dq);
  dBodySetLinearVel(b, 0, 0, 0);
  dBodySetAngularVel(b, 0, 0, 0);
}

namespace {

struct Box {
  Eigen::Matrix3d r;
  Eigen::Vector3d c, h;
};

Box box_of(dGeomID g) {
  Box out;
  dVector3 size;
  dGeomBoxGetLengths(g, size);
  out.c = vec(dGeomGetPosition(g));
  out.r = rotation(dGeomGetRotation(g));
  out.h = Eigen::Vector3d(size[0], size[1], size[2]) / 2;
  return out;
}

/// A point's distance to a box (0 inside it).
double to_box(const Box& x, const Eigen::Vector3d& p) {
  const Eigen::Vector3d local = x.r.transpose() * (p - x.c);
  return (local.cwiseAbs() - x.h).cwiseMax(0.0).norm();
}

/// The least distance from 9 points on each of `from`'s 12 edges to `to`.
double edge_gap(const Box& from, const Box& to) {
  constexpr int kPerEdge = 9;
  double best = 1e9;
  for (int axis = 0; axis < 3; ++axis) {
    const int u = (axis + 1) % 3, v = (axis + 2) % 3;
    for (int su = -1; su <= 1; su += 2)
      for (int sv = -1; sv <= 1; sv += 2)
        for (int k = 0; k < kPerEdge; ++k) {
          Eigen::Vector3d local;
          local[axis] = from.h[axis] * (2.0 * k / (kPerEdge - 1) - 1.0);
          local[u] = su * from.h[u];
          local[v] = sv * from.h[v];
          best = std::min(best, to_box(to, from.c + from.r * local));
        }
  }
  return best;
}

}  // namespace

double geom_gap(dGeomID a, dGeomID b, bool exact_balls) {
  dReal ba[6], bb[6];
  dGeomGetAABB(a, ba);
  dGeomGetAABB(b, bb);
  const Eigen::Vector3d lo_a(ba[0], ba[2], ba[4]), hi_a(ba[1], ba[3], ba[5]);
  const Eigen::Vector3d lo_b(bb[0], bb[2], bb[4]), hi_b(bb[1], bb[3], bb[5]);
  const double boxes = (lo_a - hi_b).cwiseMax(lo_b - hi_a).cwiseMax(0.0).norm();
  const int ca = dGeomGetClass(a), cb = dGeomGetClass(b);
  // A ball and a box, or two balls: exactly (a tilted box's axis-aligned box reaches far past it:
  // an apricot seen touching a scoop lying on its side 1.5 cm away).
  if (exact_balls && ca == dSphereClass && cb == dSphereClass)
    return std::max(0.0, (vec(dGeomGetPosition(a)) - vec(dGeomGetPosition(b))).norm() - dGeomSphereGetRadius(a) - dGeomSphereGetRadius(b));
  if (exact_balls && ((ca == dSphereClass && cb == dBoxClass) || (ca == dBoxClass && cb == dSphereClass))) {
    const dGeomID ball = ca == dSphereClass ? a : b, other = ball == a ? b : a;
    return std::max(0.0, to_box(box_of(other), vec(dGeomGetPosition(ball))) - dGeomSphereGetRadius(ball));
  }
  if (ca != dBoxClass || cb != dBoxClass) return boxes;
  const Box x = box_of(a), y = box_of(b);
  return std::max(boxes, std::min(edge_gap(x, y), edge_gap(y, x)));
}

bool slider(dJointID j) { return dJointGetType(j) == dJointTypeSlider; }
double joint_position(dJointID j) { return slider(j) ? dJointGetSliderPosition(j) : dJointGetHingeAngle(j); }
double joint_rate(dJointID j) { return slider(j) ? dJointGetSliderPositionRate(j) : dJointGetHingeAngleRate(j); }
void set_joint_param(dJointID j, int parameter, double value) {
  if (slider(j)) dJointSetSliderParam(j, parameter, value);
  else dJointSetHingeParam(j, parameter, value);
}
void add_joint_force(dJointID j, double force) {
  if (slider(j)) dJointAddSliderForce(j, force);
  else dJointAddHingeTorque(j, force);
}

double joint_effort(dJointID j, const dJointFeedback& f) {
  dVector3 axis;
  if (slider(j)) {
    dJointGetSliderAxis(j, axis);
    return f.f1[0] * axis[0] + f.f1[1] * axis[1] + f.f1[2] * axis[2];
  }
  dJointGetHingeAxis(j, axis);
  return f.t1[0] * axis[0] + f.t1[1] * axis[1] + f.t1[2] * axis[2];
}

Eigen::Isometry3d body_pose(dBodyID b) {
  const dReal* p = dBodyGetPosition(b);
  const dReal* q = dBodyGetQuaternion(b);
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.translation() = vec(p);
  t.linear() = Eigen::Quaterniond(q[0], q[1], q[2], q[3]).normalized().toRotationMatrix();
  return t;
}

}  // namespace lam::sim
