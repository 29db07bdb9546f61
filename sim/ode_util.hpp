#pragma once
// Small helpers over ODE's C API for the simulation: vectors, poses and rotations of bodies and
// geoms, a conservative gap between two shapes, and the joints of a robot (a hinge for a revolute
// joint, a slider for a prismatic one) read and driven alike.

#include <string_view>

#include <Eigen/Geometry>
#include <ode/ode.h>


namespace lam::sim {

/// dInitODE2, once per process; dCloseODE when the library unloads.
void init_ode();
inline Eigen::Vector3d vec(const dReal* v) { return {v[0], v[1], v[2]}; }
/// ODE's rotation (row-major 3 × 4, as dGeomGetRotation gives it) as a matrix.
inline Eigen::Matrix3d rotation(const dReal* m) {
  Eigen::Matrix3d r;
  for (int row = 0; row < 3; ++row)
    for (int col = 0; col < 3; ++col) r(row, col) = m[4 * row + col];
  return r;
}
/// A geom's rotation (`offset`: relative to its body).
void set_rotation(dGeomID g, const Eigen::Matrix3d& r, bool offset);
/// A body's pose, at rest.
void set_body_pose(dBodyID b, const Eigen::Isometry3d& t);
Eigen::Isometry3d body_pose(dBodyID b);
/// The distance between two shapes, from above: the gap between their bounding boxes, and for two
/// boxes the nearest of points spread over each one's edges to the other box (exact where a
/// corner or an edge is nearest, as for a tilted spoon's tip over a rim; never less than the truth,
/// so near shapes are not taken for touching ones); exact for a ball and a box or two balls when
/// `exact_balls`.
double geom_gap(dGeomID a, dGeomID b, bool exact_balls = true);

// A robot joint is an ODE hinge (revolute) or slider (prismatic); these read and set either.
bool slider(dJointID j);
double joint_position(dJointID j);
double joint_rate(dJointID j);
void set_joint_param(dJointID j, int parameter, double value);
/// Adds a torque (hinge) or force (slider) along the joint's axis to its child, the opposite to its parent.
void add_joint_force(dJointID j, double force);
/// What a joint's drive and stops exert on its child, along (or about) its axis: from the joint's
/// force feedback.
double joint_effort(dJointID j, const dJointFeedback& f);

}  // namespace lam::sim
