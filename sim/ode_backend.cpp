#include "ode_backend.hpp"

#include <algorithm>
#include <cmath>
#include <deque>
#include <map>
#include <mutex>
#include <random>
#include <set>
#include <stdexcept>

#include <fmt/format.h>
#include <ode/ode.h>

#include "arm_controller.hpp"
#include "lam/core/motion/force_control.hpp"
#include "robot_model.hpp"

namespace lam::sim {

namespace {

constexpr unsigned kRobotBits = 1, kObjectBits = 2, kTableBits = 4;
constexpr std::size_t kMaxContacts = 4096;  // contact joints with force feedback per step
constexpr int kContactsPerPair = 4;         // enough for a face resting on a face
constexpr double kPadFriction = 1.0;        // rubber pads
constexpr double kRobotFriction = 0.5;
constexpr double kAttachForce = 0.3;       // N on a finger's pads before it counts as pressing
constexpr double kReleaseForce = 0.05;     // N on all pads below which the grip has let go
// How far past where a holding joint stopped it keeps pushing to, the way it closed, and how fast
// it moves at most: it squeezes, it does not strike. Per joint kind: turning fingers, sliding ones.
constexpr double kHoldSqueeze[2] = {0.15, 0.01};  // rad, m
constexpr double kHoldSpeed[2] = {0.2, 0.02};      // rad/s, m/s
constexpr double kWristFilter = 0.01;      // s, the force sensor's low-pass time constant
constexpr double kForceIntegralLimit = 60.0;  // N the force loop's integral may add to arm_exert: 4 cm of spring
constexpr double kTactileFilter = 0.01;    // s, the pads' low-pass time constant
constexpr double kLeaveVessel = 0.01;      // m beyond a vessel's rim or wall an object in it must go to be out
constexpr double kRollingFriction = 0.01;  // m: rolling torque per newton of normal force
constexpr double kHandleClearance = 0.002;  // m a handle's bottom stands over its box's
constexpr double kNearGap = 0.05;          // m: bounding boxes nearer than this are looked at shape by shape
constexpr double kSawFilter = 0.05;        // s, the low-pass on the blade's force and stroke speed
constexpr double kMaxSawSpeed = 0.2;       // m/s

void init_ode() {
  static std::once_flag once;
  std::call_once(once, [] { dInitODE2(0); });
}

Eigen::Vector3d vec(const dReal* v) { return {v[0], v[1], v[2]}; }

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

/// The distance between two shapes, from above: the gap between their bounding boxes, and for two
/// boxes the nearest of points spread over each one's edges to the other box (exact where a
/// corner or an edge is nearest, as for a tilted spoon's tip over a rim; never less than the truth,
/// so near shapes are not taken for touching ones).
double geom_gap(dGeomID a, dGeomID b) {
  dReal ba[6], bb[6];
  dGeomGetAABB(a, ba);
  dGeomGetAABB(b, bb);
  const Eigen::Vector3d lo_a(ba[0], ba[2], ba[4]), hi_a(ba[1], ba[3], ba[5]);
  const Eigen::Vector3d lo_b(bb[0], bb[2], bb[4]), hi_b(bb[1], bb[3], bb[5]);
  const double boxes = (lo_a - hi_b).cwiseMax(lo_b - hi_a).cwiseMax(0.0).norm();
  if (dGeomGetClass(a) != dBoxClass || dGeomGetClass(b) != dBoxClass) return boxes;
  struct Box {
    Eigen::Matrix3d r;
    Eigen::Vector3d c, h;
  };
  auto box = [](dGeomID g) {
    Box out;
    const dReal* p = dGeomGetPosition(g);
    const dReal* m = dGeomGetRotation(g);  // row-major 3 × 4
    dVector3 size;
    dGeomBoxGetLengths(g, size);
    out.c = Eigen::Vector3d(p[0], p[1], p[2]);
    for (int row = 0; row < 3; ++row)
      for (int col = 0; col < 3; ++col) out.r(row, col) = m[4 * row + col];
    out.h = Eigen::Vector3d(size[0], size[1], size[2]) / 2;
    return out;
  };
  auto to_box = [](const Box& x, const Eigen::Vector3d& p) {  // a point's distance to a box
    const Eigen::Vector3d local = x.r.transpose() * (p - x.c);
    return (local.cwiseAbs() - x.h).cwiseMax(0.0).norm();
  };
  auto nearest = [&](const Box& from, const Box& to) {  // over 9 points on each of from's 12 edges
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
  };
  const Box x = box(a), y = box(b);
  return std::max(boxes, std::min(nearest(x, y), nearest(y, x)));
}

// A robot joint is an ODE hinge (revolute) or slider (prismatic); these read and set either.
bool slider(dJointID j) { return dJointGetType(j) == dJointTypeSlider; }
double joint_position(dJointID j) { return slider(j) ? dJointGetSliderPosition(j) : dJointGetHingeAngle(j); }
double joint_rate(dJointID j) { return slider(j) ? dJointGetSliderPositionRate(j) : dJointGetHingeAngleRate(j); }
void set_joint_param(dJointID j, int parameter, double value) {
  if (slider(j)) dJointSetSliderParam(j, parameter, value);
  else dJointSetHingeParam(j, parameter, value);
}
/// What a joint's drive and stops exert on its child, along (or about) its axis: from the joint's
/// force feedback.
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

double number(const Call& c, std::string_view arg) {
  const Value* v = c.arg(arg);
  return v && v->quantity() ? v->quantity()->value : 0.0;
}

}  // namespace

// ---- the world's state

struct OdeBackend::World {
  struct GeomInfo {
    enum class Kind { robot, object, table };
    Kind kind = Kind::robot;
    int object = -1;   ///< index into objects
    int pad = -1;      ///< tactile pad index
    bool hand = false; ///< palm, finger or pad
    double friction = kRobotFriction;
  };
  struct Object {
    std::string name, cls;
    dBodyID body = nullptr;  ///< nullptr: static (the table)
    std::vector<dGeomID> geoms;
    double friction = 0.5;
    bool elongated = false;
    bool vessel = false;
    double inner_radius = 0.0, wall = 0.0;
    Eigen::Vector3d half = Eigen::Vector3d::Zero();  ///< half extents of the shape's bounding box, body frame
    bool removed = false;
    SceneObject spec;             ///< as the scene declared it (a cut piece: with its own shape and mass)
    bool blade = false;           ///< a knife
    double cut_resistance = 0.0;  ///< N/m; 0: not cuttable
    double cut_depth = 0.0;       ///< how far a blade has sunk into it, m
    bool just_cut = false;        ///< cut and still under the blade: no new cut until it leaves
    double saw_force = 0.0;       ///< the blade's normal force on it, low-pass filtered, N
    Eigen::Vector3d saw_velocity = Eigen::Vector3d::Zero();  ///< the blade's speed over it, filtered
    std::string root;             ///< the scene object it was cut from (itself if never cut)
    double mass = 0.0;
    double capsule_radius = 0.0, capsule_length = 0.0;  ///< for capsules, which can be cut in two
    // A liquid (a class with `particles = N`) is N small bodies: the liquid itself has none, its
    // particles are objects of their own that the world outside the simulation never sees.
    std::optional<Eigen::Vector3d> handle;  ///< a handle's middle, body frame
    std::vector<int> particles;  ///< for a liquid: its particles
    int liquid = -1;             ///< for a particle: its liquid
  };
  struct Group {  ///< links joined by fixed joints: one ODE body
    dBodyID body = nullptr;
    int root = 0;
    Eigen::Vector3d com = Eigen::Vector3d::Zero();  ///< in the root link's frame
  };
  struct Contact {
    dJointFeedback feedback;
    const GeomInfo* a = nullptr;
    const GeomInfo* b = nullptr;
    dBodyID body_a = nullptr, body_b = nullptr;
    Eigen::Vector3d normal = Eigen::Vector3d::Zero();  ///< pushes a away from b
    Eigen::Vector3d position = Eigen::Vector3d::Zero();
    /// The force on a's side.
    Eigen::Vector3d force_on_a() const { return body_a ? vec(feedback.f1) : -vec(feedback.f2); }
  };

  dWorldID world = nullptr;
  dSpaceID space = nullptr;
  dJointGroupID contact_group = nullptr;
  double time = 0.0;
  std::mt19937 rng;
  double position_noise = 0.0, yaw_noise = 0.0;

  // Robot
  RobotModel model;
  std::vector<Group> groups;
  std::vector<int> link_group;
  std::vector<dJointID> hinge;  ///< per link: a hinge or a slider; nullptr where the joint is fixed
  std::vector<int> arm_links, hand_links, mimic_links;
  std::unique_ptr<ArmController> controller;
  std::unique_ptr<motion::ForceController> force_control;
  std::deque<GeomInfo> infos;
  std::vector<dGeomID> robot_geoms;
  int palm_group = -1;
  std::vector<int> pad_fingers;
  std::vector<double> hand_effort;
  std::vector<HandJoint> hand_joints;                ///< the hand's commanded joints, as its driver reports them
  std::deque<dJointFeedback> hand_feedback;          ///< per hand joint: the force its drive exerts
  bool tactile = true;                               ///< whether the hand reports its pads' forces (tactile = pads)

  // Objects
  std::vector<Object> objects;
  std::map<std::string, int> object_index;

  // Commands
  motion::Pose desired;
  Eigen::Vector3d force_cmd = Eigen::Vector3d::Zero();
  enum class HandMode { position, velocity, hold };
  HandMode hand_mode = HandMode::position;
  std::vector<double> hand_target, hand_speed_cmd;
  std::vector<double> hold_squeeze;  ///< per joint: how far past where it stopped a holding joint pushes
  double hand_speed = 0.5;
  bool closing = false;  ///< the fingers close to grasp (HandDriver::Motion::closing)

  // Sensing, from the last step
  std::vector<Contact> contacts;
  std::vector<double> pad_force;
  Eigen::Vector3d wrist = Eigen::Vector3d::Zero();
  std::map<std::pair<int, int>, bool> touching;
  std::map<int, int> support;
  std::vector<double> q_arm, qd_arm;
  ArmState arm_state;
  motion::Pose tcp;
  Eigen::Vector3d tcp_velocity = Eigen::Vector3d::Zero();

  // The grasp attachment
  dJointID attachment = nullptr;
  dJointFeedback attachment_feedback{};
  int attached = -1;
  double slack_time = 0.0, slip_time = 0.0;

  ~World() { destroy(); }

  void destroy() {
    if (contact_group) dJointGroupDestroy(contact_group);
    if (space) dSpaceDestroy(space);  // destroys the geoms in it
    if (world) dWorldDestroy(world);  // and the bodies and joints
    contact_group = nullptr;
    space = nullptr;
    world = nullptr;
  }

  // ---- building

  void build_robot(const RobotDecl& robot, const Eigen::Isometry3d& base) {
    const std::string arm_path = robot.model_path("arm"), hand_path = robot.model_path("hand");
    if (arm_path.empty()) throw std::invalid_argument(fmt::format("robot {}: the arm names no urdf = \"…\" model", robot.name));
    model = RobotModel::load(arm_path);
    const std::string flange = model.links.back().name;
    const std::string arm_root = model.links.front().name;
    const std::size_t arm_link_count = model.links.size();
    if (!hand_path.empty()) model.mount(RobotModel::load(hand_path), flange);
    const std::vector<int>& actuated = model.actuated();
    for (int l : actuated) (static_cast<std::size_t>(l) < arm_link_count ? arm_links : hand_links).push_back(l);
    for (std::size_t i = 0; i < model.links.size(); ++i)
      if (!model.links[i].joint.mimic.empty()) mimic_links.push_back(static_cast<int>(i));

    const Eigen::Vector3d tcp_offset = robot.vector3("tcp", Eigen::Vector3d(0, 0, 0.15));
    ImpedanceGains gains;
    gains.stiffness = robot.vector3("stiffness", gains.stiffness);
    gains.rotational_stiffness = robot.vector3("rotational_stiffness", gains.rotational_stiffness);
    gains.damping_ratio = robot.number("damping_ratio", gains.damping_ratio);
    ArmLimits limits;
    for (int l : arm_links) {
      limits.effort.push_back(model.links[l].joint.effort);
      limits.velocity.push_back(model.links[l].joint.velocity);
      limits.lower.push_back(model.links[l].joint.lower);
      limits.upper.push_back(model.links[l].joint.upper);
    }
    for (int l : hand_links) hand_effort.push_back(model.links[l].joint.effort);
    controller = std::make_unique<ArmController>(model.chain(arm_root, flange, tcp_offset), gains, limits);
    force_control = std::make_unique<motion::ForceController>(robot.number("force_kp", 0.5), robot.number("force_ki", 4.0), kForceIntegralLimit);

    // Bodies: one per group of links joined by fixed joints, at its centre of mass, built at q = 0.
    const std::vector<Eigen::Isometry3d> zero = model.forward(base, {});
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
    // Hinges and sliders, at q = 0: the child is body 1, so the angle (or position) and torque
    // (or force) are the child's about (along) the axis.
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
        dJointSetHingeParam(j, dParamLoStop, std::max(l.joint.lower, -M_PI + 1e-3));
        dJointSetHingeParam(j, dParamHiStop, std::min(l.joint.upper, M_PI - 1e-3));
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
    // What the hand is: its fingers are the links below the palm that carry pads; whether it
    // reports the pads' forces as touch is the declaration's (`tactile = none`: rubber that grips
    // but feels nothing, as the Franka Hand's fingertips).
    const int fingers = static_cast<int>(finger_roots.size());
    if (robot.fingers() > 0 && robot.fingers() != fingers)
      throw std::invalid_argument(fmt::format("robot {}: the hand declares fingers = {}, but its model {} has {} with pads "
                                              "(links named *_pad)", robot.name, robot.fingers(), hand_path, fingers));
    tactile = robot.tactile().value_or(!pad_fingers.empty());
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
        const double read = joint_position(hinge[i]), expected = model.joint_value(static_cast<int>(i), q);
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
  std::vector<int> finger_roots;  ///< the first link of each finger

  int add_object(const SceneObject& o, const ClassLibrary& classes, const Eigen::Vector3d& at, bool rest) {
    Object ob;
    ob.name = o.name;
    ob.cls = o.cls;
    const Value* shape = object_property(o, classes, "shape");
    if (!shape || !shape->call()) throw std::invalid_argument(fmt::format("object {}: its class {} has no shape", o.name, o.cls));
    const Value* f = object_property(o, classes, "friction");
    ob.friction = f && f->quantity() ? f->quantity()->value : 0.5;
    const Value* m = object_property(o, classes, "mass");
    const double mass = m && m->quantity() ? m->quantity()->value : 0.1;
    ob.spec = o;
    ob.root = o.name;
    ob.mass = mass;
    ob.blade = classes.is_a(o.cls, "knife");
    if (const Value* r = object_property(o, classes, "cut_resistance"); r && r->quantity()) ob.cut_resistance = r->quantity()->value;
    const bool is_table = o.name == "table";
    const int index = static_cast<int>(objects.size());
    GeomInfo& info = infos.emplace_back();
    info.kind = is_table ? GeomInfo::Kind::table : GeomInfo::Kind::object;
    info.object = index;
    info.friction = ob.friction;
    const Call& s = *shape->call();
    dMass dm;
    dMassSetZero(&dm);
    auto add = [&](dGeomID g, const Eigen::Vector3d& offset = Eigen::Vector3d::Zero(),
                   const Eigen::Matrix3d& rot = Eigen::Matrix3d::Identity()) {
      dGeomSetData(g, &info);
      dGeomSetCategoryBits(g, is_table ? kTableBits : kObjectBits);
      dGeomSetCollideBits(g, is_table ? (kRobotBits | kObjectBits) : (kRobotBits | kObjectBits | kTableBits));
      ob.geoms.push_back(g);
      pending_offsets_.push_back({offset, rot});
    };
    pending_offsets_.clear();
    if (s.name == "box") {
      const auto& e = s.arg("size")->vector()->elements;
      ob.half = {e[0].value / 2, e[1].value / 2, e[2].value / 2};
      ob.elongated = e[0].value > 2.5 * e[1].value;
      add(dCreateBox(space, e[0].value, e[1].value, e[2].value));
      dMassSetBoxTotal(&dm, mass, e[0].value, e[1].value, e[2].value);
      if (const Value* h = s.arg("handle"); h && h->vector()) {
        // A handle out of the -x end, its bottom 2 mm over the box's (it does not bear on what the
        // box stands on: fewer contacts); the mass stays the box's.
        const auto& g = h->vector()->elements;
        ob.handle = Eigen::Vector3d(-e[0].value / 2 - g[0].value / 2, 0.0, -e[2].value / 2 + g[2].value / 2 + kHandleClearance);
        add(dCreateBox(space, g[0].value, g[1].value, g[2].value), *ob.handle);
        ob.elongated = true;  // the handle says which way it lies
      }
    } else if (s.name == "sphere") {
      const double r = number(s, "radius");
      ob.half = Eigen::Vector3d::Constant(r);
      add(dCreateSphere(space, r));
      dMassSetSphereTotal(&dm, mass, r);
    } else if (s.name == "cylinder") {
      const double r = number(s, "radius"), l = number(s, "length");
      ob.half = {r, r, l / 2};
      add(dCreateCylinder(space, r, l));
      dMassSetCylinderTotal(&dm, mass, 3, r, l);
    } else if (s.name == "capsule") {
      // Lying along x (DESIGN §7.1); ODE's capsule runs along z.
      const double r = number(s, "radius"), l = number(s, "length");
      ob.half = {l / 2 + r, r, r};
      ob.elongated = true;
      ob.capsule_radius = r;
      ob.capsule_length = l;
      add(dCreateCapsule(space, r, l), Eigen::Vector3d::Zero(), Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitY()).toRotationMatrix());
      dMassSetCapsuleTotal(&dm, mass, 1, r, l);
    } else if (s.name == "vessel") {
      // A bottom and a ring of sixteen wall boxes standing on it (so that only the bottom meets
      // what the vessel stands on: fewer contacts).
      const double r = number(s, "radius"), h = number(s, "height"), w = number(s, "wall");
      ob.half = {r, r, h / 2};
      ob.vessel = true;
      ob.inner_radius = r - w;
      ob.wall = w;
      add(dCreateCylinder(space, r, w), Eigen::Vector3d(0, 0, -h / 2 + w / 2));
      constexpr int kWalls = 16;
      const double chord = 2 * r * std::tan(M_PI / kWalls) + 1e-4;
      for (int k = 0; k < kWalls; ++k) {
        const double a = 2 * M_PI * k / kWalls;
        add(dCreateBox(space, w, chord, h - w), Eigen::Vector3d((r - w / 2) * std::cos(a), (r - w / 2) * std::sin(a), w / 2),
            Eigen::AngleAxisd(a, Eigen::Vector3d::UnitZ()).toRotationMatrix());
      }
      dMassSetCylinderTotal(&dm, mass, 3, r, h);
    } else {
      throw std::invalid_argument(fmt::format("object {}: the simulation has no shape '{}'", o.name, s.name));
    }
    Eigen::Vector3d position = at;
    if (rest) position.z() = rest_height(ob, at) + ob.half.z() + 5e-4;
    const double yaw = o.yaw.value_or(0.0);
    const Eigen::Matrix3d r = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    if (!is_table) {
      ob.body = dBodyCreate(world);
      dBodySetMass(ob.body, &dm);
      dBodySetAngularDamping(ob.body, 0.002);
      Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
      pose.translation() = position;
      pose.linear() = r;
      set_body_pose(ob.body, pose);
    }
    for (std::size_t k = 0; k < ob.geoms.size(); ++k) {
      const auto& [offset, rot] = pending_offsets_[k];
      dGeomID g = ob.geoms[k];
      if (ob.body) {
        dGeomSetBody(g, ob.body);
        dGeomSetOffsetPosition(g, offset.x(), offset.y(), offset.z());
        set_rotation(g, rot, true);
      } else {
        const Eigen::Vector3d p = position + r * offset;
        dGeomSetPosition(g, p.x(), p.y(), p.z());
        set_rotation(g, r * rot, false);
      }
    }
    objects.push_back(std::move(ob));
    object_index[o.name] = index;
    return index;
  }
  std::vector<std::pair<Eigen::Vector3d, Eigen::Matrix3d>> pending_offsets_;

  /// The height an object set down at (x, y) rests at: the highest top below its footprint, or a
  /// vessel's inner bottom when it fits through the opening.
  /// A liquid of `count` particles (the class's shape, the mass split among them), poured in at
  /// (x, y): layer on layer on what is there, inside a vessel whose opening is there.
  void add_liquid(const SceneObject& o, const ClassLibrary& classes, const Eigen::Vector3d& at, int count) {
    const Value* shape = object_property(o, classes, "shape");
    if (!shape || !shape->call() || shape->call()->name != "sphere")
      throw std::invalid_argument(fmt::format("object {}: a class with particles needs shape = sphere(radius = …)", o.name));
    const double r = number(*shape->call(), "radius");
    const Value* m = object_property(o, classes, "mass");
    const double mass = m && m->quantity() ? m->quantity()->value : 0.01;
    Object parent;
    parent.name = o.name;
    parent.cls = o.cls;
    parent.spec = o;
    parent.root = o.name;
    parent.mass = mass;
    parent.half = Eigen::Vector3d::Constant(r);
    const int index = static_cast<int>(objects.size());
    objects.push_back(std::move(parent));
    object_index[o.name] = index;
    // Where they go: a square grid of columns inside the vessel (or a 4 × 4 heap on a surface).
    const Object* vessel = nullptr;
    for (const Object& v : objects)
      if (v.vessel && v.body && (vec(dBodyGetPosition(v.body)) - at).head<2>().norm() < v.inner_radius) vessel = &v;
    const double pitch = 2 * r + 0.001;
    std::vector<Eigen::Vector2d> columns;
    const double reach = vessel ? vessel->inner_radius - r - 0.001 : 2 * pitch;
    const Eigen::Vector2d centre = vessel ? Eigen::Vector2d(vec(dBodyGetPosition(vessel->body)).head<2>()) : at.head<2>();
    for (double x = -reach; x <= reach + 1e-9; x += pitch)
      for (double y = -reach; y <= reach + 1e-9; y += pitch)
        if (std::hypot(x, y) <= reach + 1e-9) columns.push_back(centre + Eigen::Vector2d(x, y));
    if (columns.empty()) columns.push_back(centre);
    Object probe;
    probe.half = Eigen::Vector3d::Constant(r);
    const double floor = rest_height(probe, Eigen::Vector3d(centre.x(), centre.y(), 0.0));
    SceneObject spec = o;
    spec.overrides["mass"] = Value{Quantity{mass / count, Dimension::mass}};
    for (int k = 0; k < count; ++k) {
      spec.name = fmt::format("{}~{}", o.name, k + 1);
      const Eigen::Vector2d xy = columns[static_cast<std::size_t>(k) % columns.size()];
      const double z = floor + r + 5e-4 + pitch * static_cast<double>(static_cast<std::size_t>(k) / columns.size());
      const int p = add_object(spec, classes, Eigen::Vector3d(xy.x(), xy.y(), z), false);
      objects[p].liquid = index;
      objects[index].particles.push_back(p);
    }
  }

  /// Whether a point lies inside a vessel's walls, below its rim; `margin` beyond both.
  bool inside(const Object& vessel, const Eigen::Vector3d& point, double margin = 0.0) const {
    if (!vessel.vessel || !vessel.body) return false;
    const Eigen::Vector3d local = body_pose(vessel.body).inverse() * point;
    return local.head<2>().norm() < vessel.inner_radius + margin && local.z() > -vessel.half.z() &&
           local.z() < vessel.half.z() + margin;
  }

  /// Whether an object is in a vessel, as vision sees it: its centre goes in below the rim and
  /// counts as out only once 1 cm beyond it (thesis Table 2.3's touching and leaving thresholds):
  /// a spoon that stops just as it dips in does not flicker in and out.
  bool in_vessel(int vessel, int object) const {
    const Object& v = objects[vessel];
    const Object& o = objects[object];
    if (!o.body || !v.vessel) return false;
    const bool was = in_vessel_.count({vessel, object}) > 0;
    const bool now = inside(v, vec(dBodyGetPosition(o.body)), was ? kLeaveVessel : 0.0);
    if (now != was) now ? (void)in_vessel_.insert({vessel, object}) : (void)in_vessel_.erase({vessel, object});
    return now;
  }
  mutable std::set<std::pair<int, int>> in_vessel_;  ///< (vessel, object) pairs vision last saw inside

  /// The gap between two objects' surfaces, or 0 when they touch (or one is in the other, a vessel): the
  /// gap between their bounding boxes, and where those are near, the nearest of their shapes'
  /// gaps (a long spoon held tilted over a cup has a bounding box far bigger than itself).
  double distance(int i, int j) const {
    if (touching.count({std::min(i, j), std::max(i, j)})) return 0.0;
    const Object& a = objects[i];
    const Object& b = objects[j];
    if (in_vessel(j, i) || in_vessel(i, j)) return 0.0;
    const auto [la, ha] = aabb(a);
    const auto [lb, hb] = aabb(b);
    const double boxes = (la - hb).cwiseMax(lb - ha).cwiseMax(0.0).norm();
    if (boxes > kNearGap) return boxes;
    double nearest = 1e9;
    for (dGeomID ga : a.geoms)
      for (dGeomID gb : b.geoms) nearest = std::min(nearest, geom_gap(ga, gb));
    return std::max(boxes, nearest);
  }

  /// Where a liquid is, seen from an object: its middle particle's distance (half of it is nearer).
  double liquid_distance(const Object& liquid, int other) const {
    std::vector<double> d;
    for (int p : liquid.particles) d.push_back(distance(p, other));
    if (d.empty()) return 1e9;
    std::nth_element(d.begin(), d.begin() + static_cast<long>(d.size() / 2), d.end());
    return d[d.size() / 2];
  }

  /// The box around a liquid's particles.
  std::pair<Eigen::Vector3d, Eigen::Vector3d> liquid_box(const Object& liquid) const {
    Eigen::Vector3d lo = Eigen::Vector3d::Constant(1e9), hi = Eigen::Vector3d::Constant(-1e9);
    for (int p : liquid.particles) {
      const auto [l, h] = aabb(objects[p]);
      lo = lo.cwiseMin(l);
      hi = hi.cwiseMax(h);
    }
    return {lo, hi};
  }

  double rest_height(const Object& ob, const Eigen::Vector3d& at) const {
    double surface = -1e9;
    for (const Object& other : objects) {
      if (other.removed || &other == &ob) continue;
      const auto [lo, hi] = aabb(other);
      if (at.x() + ob.half.x() <= lo.x() || at.x() - ob.half.x() >= hi.x() || at.y() + ob.half.y() <= lo.y() ||
          at.y() - ob.half.y() >= hi.y())
        continue;
      double top = hi.z();
      if (other.vessel) {
        const Eigen::Vector3d c = (lo + hi) / 2;
        if (std::hypot(at.x() - c.x(), at.y() - c.y()) + std::hypot(ob.half.x(), ob.half.y()) <= other.inner_radius)
          top = lo.z() + other.wall;
      }
      surface = std::max(surface, top);
    }
    return surface > -1e8 ? surface : 0.0;
  }

  /// Whether an object set down at (x, y) would stand on the table alone, clear of the others.
  bool free_on_table(const Object& ob, const Eigen::Vector3d& at, int self) const {
    for (std::size_t i = 0; i < objects.size(); ++i) {
      const Object& other = objects[i];
      if (other.removed || static_cast<int>(i) == self) continue;
      const auto [lo, hi] = aabb(other);
      const bool over = at.x() + ob.half.x() > lo.x() - 0.02 && at.x() - ob.half.x() < hi.x() + 0.02 &&
                        at.y() + ob.half.y() > lo.y() - 0.02 && at.y() - ob.half.y() < hi.y() + 0.02;
      if (other.body == nullptr) {  // the table: it must be under the object
        if (at.x() < lo.x() || at.x() > hi.x() || at.y() < lo.y() || at.y() > hi.y()) return false;
      } else if (over) {
        return false;
      }
    }
    return true;
  }

  std::pair<Eigen::Vector3d, Eigen::Vector3d> aabb(const Object& ob) const {
    Eigen::Vector3d lo = Eigen::Vector3d::Constant(1e9), hi = Eigen::Vector3d::Constant(-1e9);
    for (dGeomID g : ob.geoms) {
      dReal box[6];
      dGeomGetAABB(g, box);
      lo = lo.cwiseMin(Eigen::Vector3d(box[0], box[2], box[4]));
      hi = hi.cwiseMax(Eigen::Vector3d(box[1], box[3], box[5]));
    }
    return {lo, hi};
  }

  // ---- stepping

  void read_arm() {
    q_arm.resize(arm_links.size());
    qd_arm.resize(arm_links.size());
    for (std::size_t k = 0; k < arm_links.size(); ++k) {
      q_arm[k] = joint_position(hinge[arm_links[k]]);
      qd_arm[k] = joint_rate(hinge[arm_links[k]]);
    }
    arm_state = controller->state(q_arm, qd_arm);
    tcp = arm_state.tcp;
    tcp_velocity = arm_state.twist.head<3>();
  }

  std::vector<double> hand_positions() const {
    std::vector<double> q;
    for (int l : hand_links) q.push_back(joint_position(hinge[l]));
    return q;
  }

  void drive_hand() {
    const std::vector<double> q = hand_positions();
    std::vector<double> vel(hand_links.size(), 0.0);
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
      set_joint_param(hinge[hand_links[k]], dParamVel, vel[k]);
      set_joint_param(hinge[hand_links[k]], dParamFMax, hand_effort[k]);
    }
    for (int l : mimic_links) {
      const ModelJoint& j = model.links[l].joint;
      const int leader = model.find_joint_link(j.mimic);
      const double q_leader = joint_position(hinge[leader]);
      const double q_self = joint_position(hinge[l]);
      double v_leader = 0.0;
      for (std::size_t k = 0; k < hand_links.size(); ++k)
        if (hand_links[k] == leader) v_leader = vel[k];
      set_joint_param(hinge[l], dParamVel, j.multiplier * v_leader + 20.0 * (j.multiplier * q_leader - q_self));
      set_joint_param(hinge[l], dParamFMax, j.effort);
    }
  }

  static void near_callback(void* data, dGeomID a, dGeomID b) { static_cast<World*>(data)->collide(a, b); }

  void collide(dGeomID ga, dGeomID gb) {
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

  void step_once() {
    read_arm();
    const Eigen::Vector3d force = force_control->command(force_cmd, -wrist, kStep);
    const std::vector<double> tau = controller->torques(arm_state, q_arm, qd_arm, desired, force);
    for (std::size_t k = 0; k < arm_links.size(); ++k) {
      dJointID j = hinge[arm_links[k]];
      if (slider(j)) dJointAddSliderForce(j, tau[k]);
      else dJointAddHingeTorque(j, tau[k]);
    }
    drive_hand();
    contacts.clear();
    dSpaceCollide(space, this, &near_callback);
    dWorldQuickStep(world, kStep);
    sense();
    cut();
    update_attachment();
    dJointGroupEmpty(contact_group);
    time += kStep;
  }

  void sense() {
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

  void update_attachment() {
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
      const double mu = std::sqrt(kPadFriction * objects[attached].friction);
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
      if (!objects[object].body || objects[object].liquid >= 0) continue;  // a grip holds solids only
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

  // ---- cutting (thesis 2.4.2, Table B.9)

  /// A held knife pressed on a cuttable object and drawn across it sinks in by
  /// F·|v_t|·dt / (cut_resistance · thickness) a step (F the blade's normal force, v_t the
  /// blade's speed over the object's surface); once through, the object is in two.
  void cut() {
    if (attached < 0 || !objects[attached].blade) return;
    std::map<int, std::pair<double, Eigen::Vector3d>> pressed;  // object → (force, force-weighted point)
    for (const Contact& c : contacts) {
      const GeomInfo* blade = c.a->object == attached ? c.a : c.b->object == attached ? c.b : nullptr;
      const GeomInfo* other = blade == c.a ? c.b : c.a;
      if (!blade || other->object < 0 || other->object == attached) continue;
      if (objects[other->object].cut_resistance <= 0.0) continue;
      const double f = std::abs(c.force_on_a().dot(c.normal));
      // (Eigen leaves a default-made vector unset: start the sum at zero.)
      auto& [force, point] = pressed.try_emplace(other->object, 0.0, Eigen::Vector3d::Zero()).first->second;
      force += f;
      point += f * c.position;
    }
    for (Object& o : objects) {
      if (pressed.count(static_cast<int>(&o - objects.data()))) continue;
      o.just_cut = false;  // the blade left it
      o.saw_force = 0.0;
      o.saw_velocity.setZero();
    }
    for (auto& [index, fp] : pressed) {
      Object& o = objects[index];
      if (fp.first <= 0.0 || !o.body || o.just_cut) continue;
      const Eigen::Vector3d at = fp.second / fp.first;
      dVector3 vb, vo;
      dBodyGetPointVel(objects[attached].body, at.x(), at.y(), at.z(), vb);
      dBodyGetPointVel(o.body, at.x(), at.y(), at.z(), vo);
      Eigen::Vector3d v = vec(vb) - vec(vo);
      v.z() = 0.0;
      // A blade does not saw faster than a hand draws it (and a glitch of the solver does not saw).
      if (!v.allFinite()) continue;
      if (v.norm() > kMaxSawSpeed) v *= kMaxSawSpeed / v.norm();
      // Filtered, so that the solver's contact jitter does not saw: the stroke does.
      const double a = kStep / (kSawFilter + kStep);
      o.saw_force += a * (fp.first - o.saw_force);
      o.saw_velocity += a * (v - o.saw_velocity);
      const double thickness = 2 * o.half.z();
      o.cut_depth += o.saw_force * o.saw_velocity.norm() * kStep / (o.cut_resistance * thickness);
      if (o.cut_depth >= thickness) split(index);
    }
  }

  /// Cuts a capsule in two across its axis under the held blade: the larger piece keeps the name, the other is
  /// NAME.1 (NAME.2, … as cutting goes on).
  void split(int index) {
    Object& o = objects[index];
    if (o.capsule_radius <= 0.0) return;  // only elongated fruit splits in this simulation
    const Eigen::Isometry3d pose = body_pose(o.body);
    const double r = o.capsule_radius, half = o.capsule_length / 2 + r;
    // Where the blade's middle is along the axis: the pieces go to either side of the whole blade.
    const double s = std::clamp((pose.inverse() * vec(dBodyGetPosition(objects[attached].body))).x(), -half + 0.01, half - 0.01);
    dVector3 v, w;
    std::copy_n(dBodyGetLinearVel(o.body), 3, v);
    std::copy_n(dBodyGetAngularVel(o.body), 3, w);
    struct Piece {
      double from, to;
    };
    // The blade stands in the cut: the pieces lie on either side of it, 3 mm clear.
    const Eigen::Vector3d axis = pose.linear() * Eigen::Vector3d::UnitX();
    const Eigen::Matrix3d blade = body_pose(objects[attached].body).linear();
    double blade_half = 0.0;
    for (int k = 0; k < 3; ++k) blade_half += std::abs(axis.dot(blade.col(k))) * objects[attached].half[k];
    const double kerf = blade_half + 0.003;
    Piece a{-half, s}, b{s, half};
    if (a.to - a.from < b.to - b.from) std::swap(a, b);  // a: the larger, keeps the name
    const SceneObject spec = o.spec;
    const std::string root = o.root;
    const double mass = o.mass, length = 2 * half;
    for (dGeomID g : o.geoms) dGeomDestroy(g);
    dBodyDestroy(o.body);
    o.geoms.clear();
    o.body = nullptr;
    o.removed = true;
    int& count = pieces[root];
    const Piece both[2] = {a, b};
    for (int n = 0; n < 2; ++n) {
      const Piece& p = both[n];
      SceneObject piece = spec;
      if (n == 1) piece.name = fmt::format("{}.{}", root, ++count);
      const double extent = p.to - p.from;
      Call shape{"capsule", {{"radius", Value{Quantity{r, Dimension::length}}},
                             {"length", Value{Quantity{std::max(0.0, extent - 2 * r - 0.002), Dimension::length}}}}};
      piece.overrides["shape"] = Value{CallBox(std::move(shape))};
      piece.overrides["mass"] = Value{Quantity{mass * extent / length, Dimension::mass}};
      const int k = add_object(piece, *classes, Eigen::Vector3d::Zero(), false);
      objects[k].root = root;
      objects[k].just_cut = true;
      Eigen::Isometry3d t = pose;
      t.translate(Eigen::Vector3d((p.from + p.to) / 2 + (p.to <= s + 1e-9 ? -kerf : kerf), 0, 0));
      set_body_pose(objects[k].body, t);
      dBodySetLinearVel(objects[k].body, v[0], v[1], v[2]);
      dBodySetAngularVel(objects[k].body, w[0], w[1], w[2]);
    }
  }
  std::map<std::string, int> pieces;  ///< pieces cut off each object so far
  const ClassLibrary* classes = nullptr;

  void detach() {
    if (attachment) dJointDestroy(attachment);
    attachment = nullptr;
    attached = -1;
  }

  const Object* find(const std::string& name) const {
    auto it = object_index.find(name);
    return it == object_index.end() || objects[it->second].removed ? nullptr : &objects[it->second];
  }

  /// What an object rests on: the object that holds it up hardest (from the contacts); for a
  /// liquid, what most of its particles are in or rest on.
  std::optional<std::string> support_of(const std::string& object) const {
    const Object* o = find(object);
    if (!o) return std::nullopt;
    if (!o->particles.empty()) {
      // A liquid is held by what most of its particles are in, or rest on past the other particles.
      std::map<int, int> votes;
      for (int p : o->particles) {
        int holder = -1;
        for (std::size_t v = 0; v < objects.size() && holder < 0; ++v)
          if (inside(objects[v], vec(dBodyGetPosition(objects[p].body)))) holder = static_cast<int>(v);
        for (int at = p, hops = 0; holder < 0 && hops < 64; ++hops) {
          auto it = support.find(at);
          if (it == support.end()) break;
          if (objects[it->second].liquid < 0) holder = it->second;
          at = it->second;
        }
        if (holder >= 0) ++votes[holder];
      }
      if (votes.empty()) return std::nullopt;
      const auto most = std::max_element(votes.begin(), votes.end(), [](const auto& a, const auto& b) { return a.second < b.second; });
      return objects[most->first].name;
    }
    auto it = support.find(static_cast<int>(o - objects.data()));
    if (it == support.end()) return std::nullopt;
    return objects[it->second].name;
  }

  // ---- drivers

  class Arm : public ArmDriver {
   public:
    explicit Arm(World& w) : w_(w) {}
    motion::Pose pose() const override { return w_.tcp; }
    Eigen::Vector3d velocity() const override { return w_.tcp_velocity; }
    void command_pose(const motion::Pose& desired) override { w_.desired = desired; }
    void command_force(const Eigen::Vector3d& force) override { w_.force_cmd = force; }
    Eigen::Vector3d external_force() const override { return w_.wrist; }

   private:
    World& w_;
  };

  class Hand : public HandDriver {
   public:
    explicit Hand(World& w) : w_(w) {}
    std::vector<double> positions() const override { return w_.hand_positions(); }
    void command_positions(const std::vector<double>& q, double speed) override {
      w_.hand_target = q;
      w_.hand_target.resize(w_.hand_links.size(), 0.0);
      w_.hand_speed = speed;
      w_.hand_mode = HandMode::position;
    }
    void command_velocities(const std::vector<double>& qdot, Motion motion) override {
      w_.hand_speed_cmd = qdot;
      w_.hand_speed_cmd.resize(w_.hand_links.size(), 0.0);
      w_.hand_mode = HandMode::velocity;
      w_.closing = motion == Motion::closing;
      w_.hand_target = w_.hand_positions();
    }
    void stop_fingers() override {
      if (w_.hand_mode == HandMode::velocity && w_.closing) {
        // A hand that closed on something keeps its grip (as the SDH-2 keeps its motor current):
        // each joint keeps pushing the way it was closing (a pinch opens its distal joints).
        w_.hold_squeeze.assign(w_.hand_links.size(), 0.0);
        for (std::size_t k = 0; k < w_.hold_squeeze.size(); ++k) {
          const int kind = w_.hand_joints[k].kind == HandJoint::Kind::revolute ? 0 : 1;
          if (w_.hand_speed_cmd[k] != 0.0) w_.hold_squeeze[k] = std::copysign(kHoldSqueeze[kind], w_.hand_speed_cmd[k]);
        }
        w_.hand_mode = HandMode::hold;
      }
      if (w_.hand_mode == HandMode::hold) {
        w_.hand_target = w_.hand_positions();
        return;
      }
      w_.hand_speed_cmd.assign(w_.hand_links.size(), 0.0);
      w_.hand_mode = HandMode::velocity;
      w_.closing = false;
      w_.hand_target = w_.hand_positions();
    }
    std::vector<HandJoint> joints() const override { return w_.hand_joints; }
    std::vector<double> efforts() const override {
      std::vector<double> out;
      for (std::size_t k = 0; k < w_.hand_links.size(); ++k) out.push_back(joint_effort(w_.hinge[w_.hand_links[k]], w_.hand_feedback[k]));
      return out;
    }
    std::vector<double> tactile() const override { return w_.tactile ? w_.pad_force : std::vector<double>{}; }
    std::vector<int> pad_fingers() const override { return w_.tactile ? w_.pad_fingers : std::vector<int>{}; }

   private:
    World& w_;
  };

  class Vision : public Perception {
   public:
    explicit Vision(World& w) : w_(w) {}
    std::vector<PerceivedObject> perceive() override {
      std::vector<PerceivedObject> out;
      std::normal_distribution<double> noise(0.0, 1.0);
      for (const Object& o : w_.objects) {
        if (o.removed || o.liquid >= 0) continue;
        const auto [lo, hi] = o.particles.empty() ? w_.aabb(o) : w_.liquid_box(o);
        PerceivedObject p;
        p.name = o.name;
        p.position = o.body ? vec(dBodyGetPosition(o.body)) : Eigen::Vector3d((lo + hi) / 2);
        if (!o.particles.empty()) {  // a liquid: where its particles are on average
          p.position.setZero();
          for (int k : o.particles) p.position += vec(dBodyGetPosition(w_.objects[k].body));
          p.position /= static_cast<double>(o.particles.size());
        }
        p.top = hi.z();
        p.bottom = lo.z();
        p.extent = (hi - lo) / 2;
        if ((o.body || !o.particles.empty()) && w_.position_noise > 0)
          p.position += w_.position_noise * Eigen::Vector3d(noise(w_.rng), noise(w_.rng), noise(w_.rng));
        if (o.handle && o.body) p.handle = body_pose(o.body) * *o.handle;
        if (o.elongated && o.body) {
          // The yaw of the major axis (thesis 2.1.2.1).
          const Eigen::Vector3d major = body_pose(o.body).linear() * Eigen::Vector3d::UnitX();
          p.yaw = std::atan2(major.y(), major.x()) + (w_.yaw_noise > 0 ? w_.yaw_noise * noise(w_.rng) : 0.0);
        }
        out.push_back(std::move(p));
      }
      return out;
    }
    std::optional<std::string> support_of(const std::string& object) const override { return w_.support_of(object); }
    double surface_distance(const std::string& a, const std::string& b) const override {
      const Object* x = w_.find(a);
      const Object* y = w_.find(b);
      if (!x || !y) return 1e9;
      const int i = static_cast<int>(x - w_.objects.data()), j = static_cast<int>(y - w_.objects.data());
      if (!x->particles.empty() && y->particles.empty()) return w_.liquid_distance(*x, j);
      if (!y->particles.empty() && x->particles.empty()) return w_.liquid_distance(*y, i);
      if (!x->particles.empty()) {  // two liquids: their particle clouds' boxes
        const auto [la, ha] = w_.liquid_box(*x);
        const auto [lb, hb] = w_.liquid_box(*y);
        return (la - hb).cwiseMax(lb - ha).cwiseMax(0.0).norm();
      }
      return w_.distance(i, j);
    }

   private:
    World& w_;
  };

  std::unique_ptr<Arm> arm_driver;
  std::unique_ptr<Hand> hand_driver;
  std::unique_ptr<Vision> vision;
};

// ---- the backend

OdeBackend::OdeBackend() = default;
OdeBackend::~OdeBackend() = default;

void OdeBackend::load(const WorldSpec& spec) {
  if (!spec.scene || !spec.classes || !spec.robot) throw std::invalid_argument("the world needs a scene, classes and a robot");
  init_ode();
  world_ = std::make_unique<World>();
  World& w = *world_;
  w.world = dWorldCreate();
  dWorldSetGravity(w.world, 0, 0, -9.81);
  dWorldSetERP(w.world, 0.2);
  dWorldSetCFM(w.world, 1e-6);
  dWorldSetQuickStepNumIterations(w.world, 20);
  dWorldSetContactSurfaceLayer(w.world, 5e-4);
  dWorldSetContactMaxCorrectingVel(w.world, 1.0);
  w.space = dSimpleSpaceCreate(nullptr);  // pairs in insertion order: runs are reproducible
  w.contact_group = dJointGroupCreate(0);
  w.contacts.reserve(kMaxContacts);
  w.rng.seed(spec.seed);
  dRandSetSeed(spec.seed);  // QuickStep shuffles its constraints with ODE's global generator
  const Scene& scene = *spec.scene;
  if (auto it = scene.properties.find("noise"); it != scene.properties.end() && it->second.quantity())
    w.position_noise = it->second.quantity()->value;
  if (auto it = scene.properties.find("yaw_noise"); it != scene.properties.end() && it->second.quantity())
    w.yaw_noise = it->second.quantity()->value;

  Eigen::Isometry3d base = Eigen::Isometry3d::Identity();
  const std::vector<double>& at = scene.robot_at;
  if (at.size() >= 2) base.translation() = Eigen::Vector3d(at[0], at[1], at.size() > 2 ? at[2] : 0.0);
  else base.translation() = spec.robot->vector3("base", Eigen::Vector3d::Zero());
  w.classes = spec.classes;
  w.build_robot(*spec.robot, base);

  // The table first, then the objects in the order written, each resting on what is below it.
  std::vector<const SceneObject*> order;
  for (const SceneObject& o : scene.objects) {
    if (o.name == "table") order.insert(order.begin(), &o);
    else order.push_back(&o);
  }
  for (const SceneObject* o : order) {
    const bool rest = o->at.size() == 2;
    const Eigen::Vector3d p(o->at.size() > 0 ? o->at[0] : 0.0, o->at.size() > 1 ? o->at[1] : 0.0, o->at.size() > 2 ? o->at[2] : 0.0);
    const Value* particles = object_property(*o, *spec.classes, "particles");
    const double count = particles && particles->quantity() ? particles->quantity()->value : 1.0;
    if (count < 1.0 || count > 500.0 || count != std::floor(count))
      throw std::invalid_argument(fmt::format("object {}: particles = {} must be a whole number from 1 to 500", o->name, count));
    if (count > 1.0) w.add_liquid(*o, *spec.classes, p, static_cast<int>(count));
    else w.add_object(*o, *spec.classes, p, rest);
  }
  w.arm_driver = std::make_unique<World::Arm>(w);
  w.hand_driver = std::make_unique<World::Hand>(w);
  w.vision = std::make_unique<World::Vision>(w);
  // Let the objects settle onto their supports before the clock starts.
  for (int k = 0; k < 200; ++k) w.step_once();
  w.time = 0.0;
}

void OdeBackend::step(double dt) {
  if (!world_) throw std::logic_error("the ODE world is not loaded");
  // Fixed 1 ms physics steps; a longer control tick runs several.
  const int n = std::max(1, static_cast<int>(std::lround(dt / kStep)));
  for (int k = 0; k < n; ++k) world_->step_once();
}

double OdeBackend::time() const { return world_ ? world_->time : 0.0; }
ArmDriver& OdeBackend::arm() { return *world_->arm_driver; }
HandDriver& OdeBackend::hand() { return *world_->hand_driver; }
Perception& OdeBackend::perception() { return *world_->vision; }

std::vector<std::string> OdeBackend::objects() const {
  std::vector<std::string> out;
  for (const World::Object& o : world_->objects)
    if (!o.removed && o.liquid < 0) out.push_back(o.name);
  return out;
}

std::optional<std::string> OdeBackend::support_of(const std::string& object) const { return world_->support_of(object); }

void OdeBackend::apply_fault(const Call& op) {
  World& w = *world_;
  if (op.name == "snatch") {
    // The held object is taken out of the hand and set on the table nearby, out of the fingers'
    // reach and where nothing else stands (thesis Figure 4.4).
    if (w.attached < 0) return;
    const int index = w.attached;
    World::Object& o = w.objects[index];
    w.detach();
    Eigen::Isometry3d pose = body_pose(o.body);
    pose.linear() = Eigen::Matrix3d::Identity();
    const Eigen::Vector3d from = pose.translation();
    for (int k = 0; k < 16; ++k) {  // out of the fingers' reach: 12 cm away or more
      const double a = M_PI / 4 * k, r = 0.12 + 0.06 * (k / 8);
      const Eigen::Vector3d at = from + r * Eigen::Vector3d(std::cos(a), std::sin(a), 0.0);
      if (w.free_on_table(o, at, index)) {
        pose.translation() = Eigen::Vector3d(at.x(), at.y(), w.rest_height(o, at) + o.half.z() + 5e-4);
        break;
      }
    }
    set_body_pose(o.body, pose);
    return;
  }
  const std::string name = op.args.empty() || !op.args[0].value.symbol() ? std::string() : op.args[0].value.symbol()->name;
  auto it = w.object_index.find(name);
  if (it == w.object_index.end() || w.objects[it->second].removed)
    throw std::invalid_argument(fmt::format("{}: there is no object '{}'", op.name, name));
  World::Object& o = w.objects[it->second];
  if (!o.particles.empty()) throw std::invalid_argument(fmt::format("{}: '{}' is a liquid; faults act on solid objects", op.name, name));
  if (!o.body) throw std::invalid_argument(fmt::format("{}: '{}' is fixed in the world", op.name, name));
  if (w.attached == it->second) w.detach();
  if (op.name == "remove") {
    for (dGeomID g : o.geoms) dGeomDestroy(g);
    dBodyDestroy(o.body);
    o.geoms.clear();
    o.body = nullptr;
    o.removed = true;
    return;
  }
  const Value* by = op.arg("by");
  const Value* to = op.arg("to");
  const auto& e = (by ? by : to)->vector()->elements;
  const Eigen::Vector3d v(e[0].value, e[1].value, e.size() > 2 ? e[2].value : 0.0);
  Eigen::Isometry3d pose = body_pose(o.body);
  if (by) pose.translation() += v;
  else pose.translation() = Eigen::Vector3d(v.x(), v.y(), e.size() > 2 ? v.z() : pose.translation().z());
  if (e.size() == 2 || (by && v.z() == 0.0)) {
    // Set down on whatever is at the new place (lifting it out of the way of the old one).
    const Eigen::Vector3d at = pose.translation();
    pose.translation().z() = 10.0;
    set_body_pose(o.body, pose);
    pose.translation().z() = w.rest_height(o, at) + o.half.z() + 5e-4;
  }
  set_body_pose(o.body, pose);
}

std::optional<motion::Pose> OdeBackend::object_pose(const std::string& name) const {
  const World::Object* o = world_ ? world_->find(name) : nullptr;
  if (!o || !o->body) return std::nullopt;
  const Eigen::Isometry3d t = body_pose(o->body);
  return motion::Pose{t.translation(), Eigen::Quaterniond(t.linear())};
}

std::string OdeBackend::attached() const { return world_->attached >= 0 ? world_->objects[world_->attached].name : std::string(); }
std::size_t OdeBackend::contacts() const { return world_->contacts.size(); }

}  // namespace lam::sim

