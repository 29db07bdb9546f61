#include "ode_util.hpp"

#include <algorithm>
#include <optional>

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

/// A capsule's axis: the segment its balls' centres run along, and its radius.
struct Capsule {
  Eigen::Vector3d a, b;
  double radius = 0.0;
  Eigen::Vector3d at(double t) const { return a + t * (b - a); }
};

Capsule capsule_of(dGeomID g) {
  dReal radius = 0.0, length = 0.0;
  dGeomCapsuleGetParams(g, &radius, &length);
  const Eigen::Vector3d axis = rotation(dGeomGetRotation(g)).col(2) * (length / 2);  // along its z
  const Eigen::Vector3d c = vec(dGeomGetPosition(g));
  return {c - axis, c + axis, radius};
}

/// A point's distance to a segment.
double to_segment(const Capsule& s, const Eigen::Vector3d& p) {
  const Eigen::Vector3d d = s.b - s.a;
  const double t = d.squaredNorm() > 0.0 ? std::clamp((p - s.a).dot(d) / d.squaredNorm(), 0.0, 1.0) : 0.0;
  return (p - s.at(t)).norm();
}

/// The least of `distance` along the segment: the distance to a convex body is convex along a
/// line, so a golden-section search finds it (to well under a micrometre over a 30 cm capsule).
template <class Distance>
double along_segment(const Capsule& s, Distance distance) {
  constexpr double kGolden = 0.6180339887498949;
  double lo = 0.0, hi = 1.0;
  for (int i = 0; i < 48; ++i) {
    const double m1 = hi - kGolden * (hi - lo), m2 = lo + kGolden * (hi - lo);
    if (distance(s.at(m1)) < distance(s.at(m2))) hi = m2;
    else lo = m1;
  }
  return std::min({distance(s.a), distance(s.b), distance(s.at((lo + hi) / 2))});
}

/// A capsule's gap to a box, a ball or another capsule, exactly; nullopt for other shapes.
std::optional<double> capsule_gap(dGeomID capsule, dGeomID other) {
  const Capsule s = capsule_of(capsule);
  double centres = 0.0, radii = s.radius;
  switch (dGeomGetClass(other)) {
    case dBoxClass: {
      const Box x = box_of(other);
      centres = along_segment(s, [&](const Eigen::Vector3d& p) { return to_box(x, p); });
      break;
    }
    case dSphereClass:
      centres = to_segment(s, vec(dGeomGetPosition(other)));
      radii += dGeomSphereGetRadius(other);
      break;
    case dCapsuleClass: {
      const Capsule t = capsule_of(other);
      centres = along_segment(s, [&](const Eigen::Vector3d& p) { return to_segment(t, p); });
      radii += t.radius;
      break;
    }
    default: return std::nullopt;
  }
  return std::max(0.0, centres - radii);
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
  // A capsule (a cucumber, a banana) with a box, a ball or a capsule: exactly too (a turned
  // cucumber's axis-aligned box reaches a board's corner that its surface is 5 cm from).
  if (exact_balls && (ca == dCapsuleClass || cb == dCapsuleClass)) {
    const std::optional<double> gap = ca == dCapsuleClass ? capsule_gap(a, b) : capsule_gap(b, a);
    if (gap) return std::max(boxes, *gap);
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
