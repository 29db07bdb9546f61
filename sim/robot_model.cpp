#include "robot_model.hpp"

#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <stdexcept>

#include <fmt/format.h>
#include <kdl/frames.hpp>
#include <kdl/rigidbodyinertia.hpp>
#include <kdl/rotationalinertia.hpp>
#include <tinyxml2.h>
#include <urdf_parser/urdf_parser.h>

namespace lam::sim {

namespace {

Eigen::Isometry3d to_eigen(const urdf::Pose& p) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.translation() = Eigen::Vector3d(p.position.x, p.position.y, p.position.z);
  t.linear() = Eigen::Quaterniond(p.rotation.w, p.rotation.x, p.rotation.y, p.rotation.z).normalized().toRotationMatrix();
  return t;
}

KDL::Frame to_kdl(const Eigen::Isometry3d& t) {
  const Eigen::Matrix3d& r = t.linear();
  return KDL::Frame(KDL::Rotation(r(0, 0), r(0, 1), r(0, 2), r(1, 0), r(1, 1), r(1, 2), r(2, 0), r(2, 1), r(2, 2)),
                    KDL::Vector(t.translation().x(), t.translation().y(), t.translation().z()));
}

/// A link's inertia as KDL has it: in the link frame, about the link origin.
KDL::RigidBodyInertia kdl_inertia(const ModelLink& l) {
  if (l.mass <= 0.0) return KDL::RigidBodyInertia::Zero();
  const Eigen::Matrix3d& i = l.inertia;
  return KDL::RigidBodyInertia(l.mass, KDL::Vector(l.com.x(), l.com.y(), l.com.z()),
                               KDL::RotationalInertia(i(0, 0), i(1, 1), i(2, 2), i(0, 1), i(0, 2), i(1, 2)));
}

}  // namespace

RobotModel RobotModel::load(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::invalid_argument(fmt::format("{}: cannot read the robot model", path));
  std::stringstream text;
  text << in.rdbuf();
  const urdf::ModelInterfaceSharedPtr m = urdf::parseURDF(text.str());
  if (!m) throw std::invalid_argument(fmt::format("{}: not a valid URDF model (urdfdom could not read it)", path));
  const urdf::LinkConstSharedPtr root = m->getRoot();
  if (!root) throw std::invalid_argument(fmt::format("{}: the model has no root link", path));

  // urdfdom keeps children in no particular order; the model's own order of <joint> elements is
  // the order of a hand's joints in its preshapes.
  std::map<std::string, int> joint_order;
  {
    tinyxml2::XMLDocument doc;
    doc.Parse(text.str().c_str());
    int k = 0;
    if (const tinyxml2::XMLElement* robot = doc.FirstChildElement("robot"))
      for (const tinyxml2::XMLElement* j = robot->FirstChildElement("joint"); j; j = j->NextSiblingElement("joint"))
        if (const char* name = j->Attribute("name")) joint_order[name] = k++;
  }
  auto order_of = [&](const urdf::LinkSharedPtr& l) {
    auto it = l->parent_joint ? joint_order.find(l->parent_joint->name) : joint_order.end();
    return it == joint_order.end() ? 1 << 30 : it->second;
  };

  RobotModel out;
  out.path = path;
  // A depth-first walk from the root, each link after its parent and each subtree whole (so a
  // hand's joints come finger by finger, the order of its preshapes).
  std::vector<std::pair<urdf::LinkConstSharedPtr, int>> todo{{root, -1}};
  while (!todo.empty()) {
    const auto [link, parent] = todo.back();
    todo.pop_back();
    ModelLink l;
    l.name = link->name;
    l.parent = parent;
    if (const urdf::JointConstSharedPtr j = link->parent_joint) {
      l.joint.name = j->name;
      l.joint.origin = to_eigen(j->parent_to_joint_origin_transform);
      l.joint.axis = Eigen::Vector3d(j->axis.x, j->axis.y, j->axis.z);
      if (j->type == urdf::Joint::REVOLUTE || j->type == urdf::Joint::PRISMATIC) {
        const bool revolute = j->type == urdf::Joint::REVOLUTE;
        l.joint.type = revolute ? ModelJoint::Type::revolute : ModelJoint::Type::prismatic;
        if (!j->limits)
          throw std::invalid_argument(fmt::format("{}: joint '{}': a {} joint needs <limit>", path, j->name, revolute ? "revolute" : "prismatic"));
        if (j->limits->lower > j->limits->upper)
          throw std::invalid_argument(fmt::format("{}: joint '{}': <limit> lower {} is above upper {}", path, j->name, j->limits->lower, j->limits->upper));
        l.joint.lower = j->limits->lower;
        l.joint.upper = j->limits->upper;
        l.joint.velocity = j->limits->velocity;
        l.joint.effort = j->limits->effort;
        if (l.joint.axis.norm() < 1e-9) throw std::invalid_argument(fmt::format("{}: joint '{}': the axis is zero", path, j->name));
        l.joint.axis.normalize();
      } else if (j->type != urdf::Joint::FIXED) {
        throw std::invalid_argument(fmt::format("{}: joint '{}': only revolute, prismatic and fixed joints are simulated", path, j->name));
      }
      if (j->mimic) {
        l.joint.mimic = j->mimic->joint_name;
        l.joint.multiplier = j->mimic->multiplier;
      }
    }
    if (link->inertial) {
      const urdf::Inertial& i = *link->inertial;
      if (i.mass <= 0.0) throw std::invalid_argument(fmt::format("{}: link '{}': <mass> must be positive", path, link->name));
      l.mass = i.mass;
      const Eigen::Isometry3d o = to_eigen(i.origin);
      l.com = o.translation();
      Eigen::Matrix3d inertia;
      inertia << i.ixx, i.ixy, i.ixz, i.ixy, i.iyy, i.iyz, i.ixz, i.iyz, i.izz;
      l.inertia = o.linear() * inertia * o.linear().transpose();
    }
    for (const urdf::CollisionSharedPtr& c : link->collision_array) {
      if (!c || !c->geometry) continue;
      ModelGeometry g;
      g.origin = to_eigen(c->origin);
      switch (c->geometry->type) {
        case urdf::Geometry::BOX: {
          const auto& b = static_cast<const urdf::Box&>(*c->geometry);
          g.shape = ModelGeometry::Shape::box;
          g.size = {b.dim.x, b.dim.y, b.dim.z};
          break;
        }
        case urdf::Geometry::CYLINDER: {
          const auto& cy = static_cast<const urdf::Cylinder&>(*c->geometry);
          g.shape = ModelGeometry::Shape::cylinder;
          g.size = {cy.radius, cy.length, 0.0};
          break;
        }
        case urdf::Geometry::SPHERE:
          g.shape = ModelGeometry::Shape::sphere;
          g.size = {static_cast<const urdf::Sphere&>(*c->geometry).radius, 0.0, 0.0};
          break;
        default:
          throw std::invalid_argument(
              fmt::format("{}: link '{}': a <collision> must be a box, cylinder or sphere (meshes are not simulated)", path,
                          link->name));
      }
      l.collisions.push_back(g);
    }
    const int index = static_cast<int>(out.links.size());
    out.links.push_back(std::move(l));
    std::vector<urdf::LinkSharedPtr> children = link->child_links;
    std::stable_sort(children.begin(), children.end(), [&](const auto& a, const auto& b) { return order_of(a) < order_of(b); });
    for (auto child = children.rbegin(); child != children.rend(); ++child) todo.push_back({*child, index});
  }
  out.index();
  for (const ModelLink& l : out.links) {
    if (!l.joint.mimic.empty() && out.find_joint_link(l.joint.mimic) < 0)
      throw std::invalid_argument(fmt::format("{}: joint '{}' mimics '{}', which does not exist", path, l.joint.name, l.joint.mimic));
  }
  return out;
}

int RobotModel::find_joint_link(const std::string& joint) const {
  for (std::size_t i = 0; i < links.size(); ++i) {
    if (links[i].parent >= 0 && links[i].joint.name == joint) return static_cast<int>(i);
  }
  return -1;
}

void RobotModel::index() {
  actuated_.clear();
  for (std::size_t i = 0; i < links.size(); ++i) {
    const ModelJoint& j = links[i].joint;
    if (links[i].parent >= 0 && j.moves() && j.mimic.empty()) actuated_.push_back(static_cast<int>(i));
  }
}

void RobotModel::mount(const RobotModel& child, const std::string& at) {
  const int parent = find(at);
  if (parent < 0) throw std::invalid_argument(fmt::format("{}: no link '{}' to mount {} on", path, at, child.path));
  const int offset = static_cast<int>(links.size());
  for (ModelLink l : child.links) {
    if (l.parent < 0) {
      l.parent = parent;
      l.joint = ModelJoint{};
      l.joint.name = l.name + "_mount";
    } else {
      l.parent += offset;
    }
    links.push_back(std::move(l));
  }
  index();
}

int RobotModel::find(const std::string& link) const {
  for (std::size_t i = 0; i < links.size(); ++i) {
    if (links[i].name == link) return static_cast<int>(i);
  }
  return -1;
}

double RobotModel::joint_value(int link, const std::vector<double>& q) const {
  const ModelJoint& j = links[link].joint;
  if (!j.moves()) return 0.0;
  int leader = link;
  double factor = 1.0;
  if (!j.mimic.empty()) {
    leader = find_joint_link(j.mimic);
    factor = j.multiplier;
  }
  for (std::size_t k = 0; k < actuated_.size(); ++k) {
    if (actuated_[k] == leader) return k < q.size() ? factor * q[k] : 0.0;
  }
  return 0.0;
}

std::vector<Eigen::Isometry3d> RobotModel::forward(const Eigen::Isometry3d& base, const std::vector<double>& q) const {
  std::vector<Eigen::Isometry3d> out(links.size(), base);
  for (std::size_t i = 0; i < links.size(); ++i) {
    const ModelLink& l = links[i];
    if (l.parent < 0) continue;
    Eigen::Isometry3d t = out[l.parent] * l.joint.origin;
    if (l.joint.type == ModelJoint::Type::revolute)
      t.rotate(Eigen::AngleAxisd(joint_value(static_cast<int>(i), q), l.joint.axis));
    else if (l.joint.type == ModelJoint::Type::prismatic)
      t.translate(joint_value(static_cast<int>(i), q) * l.joint.axis);
    out[i] = t;
  }
  return out;
}

KDL::Chain RobotModel::chain(const std::string& root, const std::string& tip, const Eigen::Vector3d& tcp) const {
  const int r = find(root), t = find(tip);
  if (r < 0 || t < 0) throw std::invalid_argument(fmt::format("{}: no links '{}' and '{}' for the arm chain", path, root, tip));
  std::vector<int> path_links;
  for (int i = t; i != r; i = links[i].parent) {
    if (i < 0) throw std::invalid_argument(fmt::format("{}: '{}' is not below '{}'", path, tip, root));
    path_links.insert(path_links.begin(), i);
  }
  // What hangs below the tip, at q = 0, in the tip's frame.
  KDL::RigidBodyInertia below = KDL::RigidBodyInertia::Zero();
  {
    const std::vector<Eigen::Isometry3d> pose = forward(Eigen::Isometry3d::Identity(), {});
    const Eigen::Isometry3d tip_inv = pose[t].inverse();
    for (std::size_t i = 0; i < links.size(); ++i) {
      int a = static_cast<int>(i);
      while (a >= 0 && a != t) a = links[a].parent;
      if (a != t || static_cast<int>(i) == t) continue;
      below = below + to_kdl(tip_inv * pose[i]) * kdl_inertia(links[i]);
    }
  }
  KDL::Chain chain;
  for (int i : path_links) {
    const ModelLink& l = links[i];
    const KDL::Frame origin = to_kdl(l.joint.origin);
    KDL::Joint joint(l.joint.name, KDL::Joint::Fixed);
    if (l.joint.moves()) {
      const Eigen::Vector3d axis = l.joint.origin.linear() * l.joint.axis;
      joint = KDL::Joint(l.joint.name, origin.p, KDL::Vector(axis.x(), axis.y(), axis.z()),
                         l.joint.type == ModelJoint::Type::revolute ? KDL::Joint::RotAxis : KDL::Joint::TransAxis);
    }
    KDL::RigidBodyInertia inertia = kdl_inertia(l);
    if (i == t) inertia = inertia + below;
    chain.addSegment(KDL::Segment(l.name, joint, origin, inertia));
  }
  chain.addSegment(KDL::Segment("tcp", KDL::Joint("tcp", KDL::Joint::Fixed), KDL::Frame(KDL::Vector(tcp.x(), tcp.y(), tcp.z()))));
  return chain;
}

}  // namespace lam::sim
