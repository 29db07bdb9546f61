// Building the robot in the ODE world from its URDF models (docs/simulation.md): one body per group
// of links joined by fixed joints, hinges and sliders at a reference posture, pads, the
// controller, the start.

#include "world.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <fmt/format.h>

namespace lam::sim {

void World::build_robot(const RobotDecl& robot, const Eigen::Isometry3d& base) {
  robot_base = base;
  const std::string arm_path = robot.model_path("arm"), hand_path = robot.model_path("hand");
  if (arm_path.empty()) throw std::invalid_argument(fmt::format("robot {}: the arm names no urdf = \"…\" model", robot.name));
  model = RobotModel::load(arm_path);
  const std::string flange = model.links.back().name;
  const std::string arm_root = model.links.front().name;
  arm_link_count = model.links.size();
  if (!hand_path.empty()) model.mount(RobotModel::load(hand_path), flange);
  const std::vector<int>& actuated = model.actuated();
  for (int l : actuated) (static_cast<std::size_t>(l) < arm_link_count ? arm_links : hand_links).push_back(l);
  for (std::size_t i = 0; i < model.links.size(); ++i)
    if (!model.links[i].joint.mimic.empty()) mimic_links.push_back(static_cast<int>(i));

  const Eigen::Vector3d tcp_offset = robot.vector3("tcp");
  ImpedanceGains gains;
  gains.stiffness = robot.vector3("stiffness");
  gains.rotational_stiffness = robot.vector3("rotational_stiffness");
  gains.damping_ratio = robot.number("damping_ratio");
  ArmLimits limits;
  for (int l : arm_links) {
    limits.effort.push_back(model.links[l].joint.effort);
    limits.velocity.push_back(model.links[l].joint.velocity);
    limits.lower.push_back(model.links[l].joint.lower);
    limits.upper.push_back(model.links[l].joint.upper);
  }
  for (int l : hand_links) hand_effort.push_back(model.links[l].joint.effort);
  controller = std::make_unique<ArmController>(model.chain(arm_root, flange, tcp_offset), gains, limits);
  force_control = std::make_unique<motion::ForceController>(robot.number("force_kp"), robot.number("force_ki"), kForceIntegralLimit);

  // Bodies: one per group of links joined by fixed joints, at its centre of mass, built at a
  // reference posture: q = 0, except that a revolute joint whose range reaches past ±π stands at
  // its range's middle. ODE reads a hinge's angle from where it was built, within ±π, so that the
  // whole range (the Panda's joint 6 turns to 3.75 rad) is read and stopped where it ends.
  std::vector<double> reference;
  for (int l : actuated) {
    const ModelJoint& j = model.links[l].joint;
    const bool past_pi = j.type == ModelJoint::Type::revolute && (j.lower < -M_PI || j.upper > M_PI);
    reference.push_back(past_pi ? 0.5 * (j.lower + j.upper) : 0.0);
  }
  hinge_reference.assign(model.links.size(), 0.0);
  for (std::size_t i = 0; i < model.links.size(); ++i)
    if (model.links[i].joint.moves()) hinge_reference[i] = model.joint_value(static_cast<int>(i), reference);
  const std::vector<Eigen::Isometry3d> zero = model.forward(base, reference);
  link_group.assign(model.links.size(), -1);
  for (std::size_t i = 0; i < model.links.size(); ++i) {
    const ModelLink& l = model.links[i];
    if (l.parent >= 0 && l.joint.type == ModelJoint::Type::fixed) {
      link_group[i] = link_group[l.parent];
    } else {
      link_group[i] = static_cast<int>(groups.size());
      groups.push_back({nullptr, static_cast<int>(i), Eigen::Vector3d::Zero()});
    }
  }
  palm_group = hand_path.empty() ? link_group[model.find(flange)] : link_group[arm_link_count];
  for (std::size_t g = 0; g < groups.size(); ++g) {
    Group& group = groups[g];
    const Eigen::Isometry3d root_inv = zero[group.root].inverse();
    double mass = 0.0;
    Eigen::Vector3d com = Eigen::Vector3d::Zero();
    std::vector<std::size_t> members;
    for (std::size_t i = 0; i < model.links.size(); ++i) {
      if (link_group[i] != static_cast<int>(g)) continue;
      members.push_back(i);
      const ModelLink& l = model.links[i];
      mass += l.mass;
      com += l.mass * (root_inv * zero[i] * l.com);
    }
    if (g == 0) {
      group.body = nullptr;  // the base stands fixed on the world
    } else {
      if (mass <= 0.0) throw std::invalid_argument(fmt::format("{}: link '{}' moves but has no <inertial>", model.path, model.links[group.root].name));
      com /= mass;
      group.com = com;
      Eigen::Matrix3d inertia = Eigen::Matrix3d::Zero();
      for (std::size_t i : members) {
        const ModelLink& l = model.links[i];
        if (l.mass <= 0.0) continue;
        const Eigen::Isometry3d t = root_inv * zero[i];
        const Eigen::Vector3d d = t * l.com - com;
        inertia += t.linear() * l.inertia * t.linear().transpose() +
                   l.mass * (d.squaredNorm() * Eigen::Matrix3d::Identity() - d * d.transpose());
      }
      group.body = dBodyCreate(world);
      dMass m;
      dMassSetParameters(&m, mass, 0, 0, 0, inertia(0, 0), inertia(1, 1), inertia(2, 2), inertia(0, 1), inertia(0, 2), inertia(1, 2));
      dBodySetMass(group.body, &m);
      Eigen::Isometry3d pose = zero[group.root];
      pose.translate(com);
      set_body_pose(group.body, pose);
    }
    // Collision shapes, offset from the body.
    Eigen::Isometry3d body_frame = zero[group.root];
    body_frame.translate(group.com);
    for (std::size_t i : members) {
      const ModelLink& l = model.links[i];
      for (const ModelGeometry& c : l.collisions) {
        dGeomID geom = nullptr;
        switch (c.shape) {
          case ModelGeometry::Shape::box: geom = dCreateBox(space, c.size.x(), c.size.y(), c.size.z()); break;
          case ModelGeometry::Shape::cylinder: geom = dCreateCylinder(space, c.size.x(), c.size.y()); break;
          case ModelGeometry::Shape::sphere: geom = dCreateSphere(space, c.size.x()); break;
        }
        GeomInfo& info = infos.emplace_back();
        info.kind = GeomInfo::Kind::robot;
        info.hand = i >= arm_link_count;
        if (l.name.find("_pad") != std::string::npos) {
          info.pad = static_cast<int>(pad_fingers.size());
          info.friction = kPadFriction;
          // Its finger: the pad's ancestor just below the palm.
          int finger_root = static_cast<int>(i);
          while (model.links[finger_root].parent >= 0 && link_group[model.links[finger_root].parent] != palm_group)
            finger_root = model.links[finger_root].parent;
          auto it = std::find(finger_roots.begin(), finger_roots.end(), finger_root);
          if (it == finger_roots.end()) it = finger_roots.insert(finger_roots.end(), finger_root);
          pad_fingers.push_back(static_cast<int>(it - finger_roots.begin()));
        }
        dGeomSetData(geom, &info);
        dGeomSetCategoryBits(geom, kRobotBits);
        dGeomSetCollideBits(geom, group.body ? (kObjectBits | kTableBits) : kObjectBits);
        const Eigen::Isometry3d world_pose = zero[i] * c.origin;
        if (group.body) {
          dGeomSetBody(geom, group.body);
          const Eigen::Isometry3d off = body_frame.inverse() * world_pose;
          dGeomSetOffsetPosition(geom, off.translation().x(), off.translation().y(), off.translation().z());
          set_rotation(geom, off.linear(), true);
        } else {
          dGeomSetPosition(geom, world_pose.translation().x(), world_pose.translation().y(), world_pose.translation().z());
          set_rotation(geom, world_pose.linear(), false);
        }
        robot_geoms.push_back(geom);
      }
    }
  }
  // Hinges and sliders, at the reference posture: the child is body 1, so the angle (or position)
  // and torque (or force) are the child's about (along) the axis, from the reference.
  hinge.assign(model.links.size(), nullptr);
  for (std::size_t i = 0; i < model.links.size(); ++i) {
    const ModelLink& l = model.links[i];
    if (l.parent < 0 || !l.joint.moves()) continue;
    const Eigen::Vector3d anchor = zero[i].translation(), axis = zero[i].linear() * l.joint.axis;
    dJointID j = nullptr;
    if (l.joint.type == ModelJoint::Type::revolute) {
      j = dJointCreateHinge(world, nullptr);
      dJointAttach(j, groups[link_group[i]].body, groups[link_group[l.parent]].body);
      dJointSetHingeAnchor(j, anchor.x(), anchor.y(), anchor.z());
      dJointSetHingeAxis(j, axis.x(), axis.y(), axis.z());
      dJointSetHingeParam(j, dParamLoStop, std::max(l.joint.lower - hinge_reference[i], -M_PI + 1e-3));
      dJointSetHingeParam(j, dParamHiStop, std::min(l.joint.upper - hinge_reference[i], M_PI - 1e-3));
    } else {
      j = dJointCreateSlider(world, nullptr);
      dJointAttach(j, groups[link_group[i]].body, groups[link_group[l.parent]].body);
      dJointSetSliderAxis(j, axis.x(), axis.y(), axis.z());
      dJointSetSliderParam(j, dParamLoStop, l.joint.lower);
      dJointSetSliderParam(j, dParamHiStop, l.joint.upper);
    }
    hinge[i] = j;
  }
  hand_feedback.resize(hand_links.size());
  for (std::size_t k = 0; k < hand_links.size(); ++k) {
    const ModelJoint& j = model.links[hand_links[k]].joint;
    dJointSetFeedback(hinge[hand_links[k]], &hand_feedback[k]);
    hand_joints.push_back({j.name, j.type == ModelJoint::Type::revolute ? HandJoint::Kind::revolute : HandJoint::Kind::prismatic,
                           j.lower, j.upper, j.velocity});
  }
  // The Cartesian impedance law holds the hand's position and orientation: six degrees of freedom.
  if (arm_links.size() < 6)
    throw std::invalid_argument(fmt::format("robot {}: its arm {} has {} moving joint{}; the arm's control holds the "
                                            "hand's position and orientation (6 degrees of freedom) and needs at least 6",
                                            robot.name, arm_path, arm_links.size(), arm_links.size() == 1 ? "" : "s"));
  // What the hand is: its fingers are the links below the palm that carry pads; whether it
  // reports the pads' forces as touch is the declaration's (`tactile = none`: rubber that grips
  // but feels nothing, as the Franka Hand's fingertips).
  const int fingers = static_cast<int>(finger_roots.size());
  if (robot.fingers() > 0 && robot.fingers() != fingers)
    throw std::invalid_argument(fmt::format("robot {}: the hand declares fingers = {}, but its model {} has {} with pads "
                                            "(links named *_pad)", robot.name, robot.fingers(), hand_path, fingers));
  tactile = robot.tactile().value_or(!pad_fingers.empty());
  grasp_force = robot.grasp_force();
  hold_force.assign(hand_links.size(), 0.0);
  if (tactile && pad_fingers.empty())
    throw std::invalid_argument(fmt::format("robot {}: the hand declares tactile = pads, but its model {} has no pad links "
                                            "(links named *_pad)", robot.name, hand_path));
  // The start: the hand pointing down (tool x along −x) at the declared start, from a posture
  // searched from the declared one.
  const motion::Pose start{base * robot.start(),
                           Eigen::Quaterniond(base.linear()) * Eigen::Quaterniond(Eigen::AngleAxisd(M_PI, Eigen::Vector3d::UnitY()))};
  const motion::Pose local{base.inverse() * start.position, Eigen::Quaterniond(base.linear().transpose()) * start.orientation};
  std::vector<double> seed = robot.posture();
  if (!seed.empty() && seed.size() != arm_links.size())
    throw std::invalid_argument(fmt::format("robot {}: posture has {} joint angles, the arm {} has {} joints", robot.name,
                                            seed.size(), arm_path, arm_links.size()));
  seed.resize(arm_links.size(), 0.0);
  const std::vector<double> q0 = controller->inverse(local, seed);
  if (q0.empty())
    throw std::invalid_argument(fmt::format("robot {}: no arm posture within the joint limits reaches the start pose "
                                            "({:.2f}, {:.2f}, {:.2f}) m from the base; set start = (…) or posture = (…)",
                                            robot.name, robot.start().x(), robot.start().y(), robot.start().z()));
  controller->set_rest(q0);

  // Then into the start posture: the arm at q0, the hand straight. A posture with every hand
  // joint turned first checks that the simulation reads each joint as the model defines it.
  auto pose_all = [&](const std::vector<double>& q) {
    const std::vector<Eigen::Isometry3d> t = model.forward(base, q);
    for (Group& g : groups) {
      if (!g.body) continue;
      Eigen::Isometry3d pose = t[g.root];
      pose.translate(g.com);
      set_body_pose(g.body, pose);
    }
    for (std::size_t i = 0; i < model.links.size(); ++i) {
      if (!hinge[i]) continue;
      const double read = joint_angle(static_cast<int>(i)), expected = model.joint_value(static_cast<int>(i), q);
      if (std::abs(read - expected) > 1e-6)
        throw std::logic_error(fmt::format("joint {}: the simulation reads {} rad for {} rad", model.links[i].joint.name, read, expected));
    }
  };
  std::vector<double> q = q0;
  for (std::size_t k = q0.size(); k < model.actuated().size(); ++k)
    q.push_back(model.links[model.actuated()[k]].joint.type == ModelJoint::Type::revolute ? 0.2 : 0.01);
  pose_all(q);
  std::fill(q.begin() + static_cast<long>(q0.size()), q.end(), 0.0);
  pose_all(q);
  hand_target.assign(hand_links.size(), 0.0);
  hand_speed_cmd.assign(hand_links.size(), 0.0);
  pad_force.assign(pad_fingers.size(), 0.0);
  read_arm();
  desired = tcp;
}

}  // namespace lam::sim
