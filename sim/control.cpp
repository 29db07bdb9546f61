// The control step: the arm's impedance law (thesis eq. 2.9) with eq. 2.14's force loop, the
// hand's drives (positions, closing and opening speeds, a held squeeze), one physics step.

#include "world.hpp"

#include <algorithm>
#include <cmath>

namespace lam::sim {

double World::joint_angle(int link) const { return joint_position(hinge[link]) + hinge_reference[link]; }

void World::read_arm() {
  q_arm.resize(arm_links.size());
  qd_arm.resize(arm_links.size());
  for (std::size_t k = 0; k < arm_links.size(); ++k) {
    q_arm[k] = joint_angle(arm_links[k]);
    qd_arm[k] = joint_rate(hinge[arm_links[k]]);
  }
  arm_state = controller->state(q_arm, qd_arm);
  tcp = {robot_base * arm_state.tcp.position, Eigen::Quaterniond(robot_base.linear()) * arm_state.tcp.orientation};
  tcp_velocity = robot_base.linear() * arm_state.twist.head<3>();
}

std::vector<double> World::hand_positions() const {
  std::vector<double> q;
  for (int l : hand_links) q.push_back(joint_angle(l));
  return q;
}

void World::drive_hand() {
  const std::vector<double> q = hand_positions();
  std::vector<double> vel(hand_links.size(), 0.0);
  const bool force_hold = hand_mode == HandMode::hold && grasp_force > 0.0;
  hold_force.assign(hand_links.size(), 0.0);
  for (std::size_t k = 0; k < hand_links.size(); ++k) {
    const int kind = hand_joints[k].kind == HandJoint::Kind::revolute ? 0 : 1;
    const double top = hand_joints[k].velocity > 0.0 ? hand_joints[k].velocity : 1e9;  // the drive's own top speed
    switch (hand_mode) {
      case HandMode::position: vel[k] = std::clamp(10.0 * (hand_target[k] - q[k]), -std::min(hand_speed, top), std::min(hand_speed, top)); break;
      case HandMode::velocity: vel[k] = std::clamp(hand_speed_cmd[k], -top, top); break;
      case HandMode::hold:  // a holding hand keeps squeezing what it closed on, where it closed
        vel[k] = std::clamp(10.0 * (hand_target[k] + hold_squeeze[k] - q[k]), -kHoldSpeed[kind], kHoldSpeed[kind]);
        break;
    }
    hold_force[k] = force_hold && hold_squeeze[k] != 0.0 ? std::copysign(grasp_force, hold_squeeze[k]) : 0.0;
    // A force-controlled hold pushes with its force, the motor off: ODE's iterative solver does
    // not build a stalled velocity motor's force up to its limit within a step's iterations.
    set_joint_param(hinge[hand_links[k]], dParamVel, vel[k]);
    set_joint_param(hinge[hand_links[k]], dParamFMax, hold_force[k] != 0.0 ? 0.0 : hand_effort[k]);
    if (hold_force[k] != 0.0) add_joint_force(hinge[hand_links[k]], hold_force[k]);
  }
  for (int l : mimic_links) {
    const ModelJoint& j = model.links[l].joint;
    const int leader = model.find_joint_link(j.mimic);
    const double q_leader = joint_angle(leader);
    const double q_self = joint_angle(l);
    double v_leader = 0.0, f_leader = 0.0;
    for (std::size_t k = 0; k < hand_links.size(); ++k)
      if (hand_links[k] == leader) v_leader = vel[k], f_leader = hold_force[k];
    set_joint_param(hinge[l], dParamVel, j.multiplier * v_leader + 20.0 * (j.multiplier * q_leader - q_self));
    set_joint_param(hinge[l], dParamFMax, f_leader != 0.0 ? 0.0 : j.effort);
    if (f_leader != 0.0) add_joint_force(hinge[l], j.multiplier * f_leader);
  }
}

bool World::hand_touches_loose_object() const {
  const auto loose = [&](const GeomInfo* g) { return g->kind == GeomInfo::Kind::object && g->object != attached; };
  return std::any_of(contacts.begin(), contacts.end(),
                     [&](const Contact& c) { return (c.a->hand && loose(c.b)) || (c.b->hand && loose(c.a)); });
}

void World::step_once() {
  read_arm();
  // The commands are in the world; the arm's law works in its base's frame.
  const Eigen::Matrix3d to_base = robot_base.linear().transpose();
  const Eigen::Vector3d force = to_base * force_control->command(force_cmd, -wrist, kStep);
  const motion::Pose goal{robot_base.inverse() * desired.position, Eigen::Quaterniond(to_base) * desired.orientation};
  const std::vector<double> tau = controller->torques(arm_state, q_arm, qd_arm, goal, force);
  for (std::size_t k = 0; k < arm_links.size(); ++k) {
    dJointID j = hinge[arm_links[k]];
    if (slider(j)) dJointAddSliderForce(j, tau[k]);
    else dJointAddHingeTorque(j, tau[k]);
  }
  drive_hand();
  drive_threads();
  contacts.clear();
  dSpaceCollide(space, this, &near_callback);
  // An object the hand presses and drags creeps out from under the pads unless the solver sweeps
  // long enough for friction to hold through the pads and the object's own support.
  const bool pressing = hand_touches_loose_object();
  if (pressing) dWorldSetQuickStepNumIterations(world, kPressingSolverSweeps);
  dWorldQuickStep(world, kStep);
  if (pressing) dWorldSetQuickStepNumIterations(world, kSolverSweeps);
  watch_divergence();
  sense();
  break_bonds();
  turn_threads();
  cut();
  draw_liquids();
  update_attachment();
  dJointGroupEmpty(contact_group);
  time += kStep;
}

}  // namespace lam::sim
