#include "mjcf_scene.hpp"

#include <map>
#include <stdexcept>

#include <fmt/format.h>

#include "lam/core/object_model.hpp"
#include "robot_model.hpp"

namespace lam::bench {

namespace {

std::string vec(const Eigen::Vector3d& v) { return fmt::format("{:.6g} {:.6g} {:.6g}", v.x(), v.y(), v.z()); }
std::string quat(const Eigen::Quaterniond& q) { return fmt::format("{:.6g} {:.6g} {:.6g} {:.6g}", q.w(), q.x(), q.y(), q.z()); }

// Which pairs collide, as in the ODE world: the robot with objects and the table, objects with
// everything, never the robot with itself (MuJoCo: contype of one & conaffinity of the other).
constexpr int kRobot = 1, kObject = 2, kTable = 4;
std::string collision_bits(int kind) {
  const int affinity = kind == kRobot ? kObject | kTable : kind == kObject ? kRobot | kObject | kTable : kRobot | kObject;
  return fmt::format("contype=\"{}\" conaffinity=\"{}\"", kind, affinity);
}

std::string geom(const sim::ModelGeometry& g) {
  const Eigen::Quaterniond q(g.origin.rotation());
  const Eigen::Vector3d p = g.origin.translation();
  switch (g.shape) {
    case sim::ModelGeometry::Shape::box:
      return fmt::format("<geom type=\"box\" size=\"{}\" pos=\"{}\" quat=\"{}\" mass=\"0\" {}/>", vec(g.size / 2), vec(p),
                         quat(q), collision_bits(kRobot));
    case sim::ModelGeometry::Shape::cylinder:
      return fmt::format("<geom type=\"cylinder\" size=\"{:.6g} {:.6g}\" pos=\"{}\" quat=\"{}\" mass=\"0\" {}/>", g.size.x(),
                         g.size.y() / 2, vec(p), quat(q), collision_bits(kRobot));
    case sim::ModelGeometry::Shape::sphere:
      return fmt::format("<geom type=\"sphere\" size=\"{:.6g}\" pos=\"{}\" mass=\"0\" {}/>", g.size.x(), vec(p),
                         collision_bits(kRobot));
  }
  return {};
}

std::string geom(const ViewShape& s, double mass, int kind) {
  const std::string where = fmt::format("pos=\"{}\" quat=\"{}\"", vec(s.position), quat(s.orientation));
  const std::string m = mass > 0 ? fmt::format(" mass=\"{:.6g}\"", mass) : "";
  switch (s.kind) {
    case ViewShape::Kind::box:
      return fmt::format("<geom type=\"box\" size=\"{}\" {}{} {}/>", vec(s.size / 2), where, m, collision_bits(kind));
    case ViewShape::Kind::sphere:
      return fmt::format("<geom type=\"sphere\" size=\"{:.6g}\" {}{} {}/>", s.size.x(), where, m, collision_bits(kind));
    case ViewShape::Kind::cylinder:
      return fmt::format("<geom type=\"cylinder\" size=\"{:.6g} {:.6g}\" {}{} {}/>", s.size.x(), s.size.y() / 2, where, m,
                         collision_bits(kind));
    case ViewShape::Kind::capsule:
      return fmt::format("<geom type=\"capsule\" size=\"{:.6g} {:.6g}\" {}{} {}/>", s.size.x(), s.size.y() / 2, where, m,
                         collision_bits(kind));
  }
  return {};
}

/// A link and everything below it, as nested MJCF bodies in the link frames.
void write_link(const sim::RobotModel& model, std::size_t arm_links, int l, const std::vector<std::vector<int>>& children,
                std::string& out, std::vector<int>& joints) {
  const sim::ModelLink& link = model.links[l];
  const Eigen::Quaterniond q(link.joint.origin.rotation());
  out += fmt::format("<body name=\"{}\" pos=\"{}\" quat=\"{}\">", link.name, vec(link.joint.origin.translation()), quat(q));
  if (link.parent >= 0 && link.joint.moves()) {
    const bool hinge = link.joint.type == sim::ModelJoint::Type::revolute;
    const std::string range = link.joint.lower < link.joint.upper
                                  ? fmt::format(" range=\"{:.6g} {:.6g}\"", link.joint.lower, link.joint.upper)
                                  : "";
    // Rotor inertia and damping, the damping integrated implicitly: an explicit damping law on
    // the light wrist and fingers at 1 ms diverges (ODE's hand motors are implicit too).
    const bool finger = static_cast<std::size_t>(l) >= arm_links;
    out += fmt::format("<joint name=\"{}\" type=\"{}\" axis=\"{}\"{} armature=\"{}\" damping=\"{}\"/>", link.joint.name,
                       hinge ? "hinge" : "slide", vec(link.joint.axis), range, finger ? 0.001 : 0.05, finger ? 0.05 : 10.0);
    joints.push_back(l);
  }
  if (link.mass > 0) {
    const Eigen::Matrix3d& i = link.inertia;
    out += fmt::format("<inertial pos=\"{}\" mass=\"{:.6g}\" fullinertia=\"{:.6g} {:.6g} {:.6g} {:.6g} {:.6g} {:.6g}\"/>",
                       vec(link.com), link.mass, i(0, 0), i(1, 1), i(2, 2), i(0, 1), i(0, 2), i(1, 2));
  }
  for (const sim::ModelGeometry& g : link.collisions) out += geom(g);
  for (int c : children[l]) write_link(model, arm_links, c, children, out, joints);
  out += "</body>\n";
}

}  // namespace

MjcfScene mjcf_scene(const RobotDecl& robot, const Scene& scene, const ClassLibrary& classes,
                     const sim::OdeBackend& world) {
  sim::RobotModel model = sim::RobotModel::load(robot.model_path("arm"));
  const std::string flange = model.links.back().name;
  const std::size_t arm_links = model.links.size();
  if (const std::string hand = robot.model_path("hand"); !hand.empty()) model.mount(sim::RobotModel::load(hand), flange);

  MjcfScene out;
  std::string& x = out.xml;
  // ODE's settings where MuJoCo has them: the step, the sweeps of an iterative (PGS) solver,
  // a friction pyramid; MuJoCo's own soft contacts otherwise.
  x += "<mujoco model=\"lam\">\n<compiler angle=\"radian\" autolimits=\"true\" inertiafromgeom=\"auto\" balanceinertia=\"true\"/>\n"
       "<option timestep=\"0.001\" iterations=\"30\" solver=\"PGS\" cone=\"pyramidal\" gravity=\"0 0 -9.81\"/>\n"
       "<size njmax=\"4000\" nconmax=\"1000\"/>\n<worldbody>\n";
  std::vector<std::vector<int>> children(model.links.size());
  for (std::size_t l = 1; l < model.links.size(); ++l) children[model.links[l].parent].push_back(static_cast<int>(l));
  x += fmt::format("<body name=\"robot_base\" pos=\"{}\">", vec(robot.base()));
  std::vector<int> joint_links;
  write_link(model, arm_links, 0, children, x, joint_links);
  x += "</body>\n";

  // The objects, the drops and the table as the ODE world made them, where they are now.
  std::map<std::string, int> bodies_of;  // a scene object → its bodies (a liquid's drops)
  const std::vector<ViewPose> poses = world.view_poses();
  std::vector<std::pair<ViewPose, ViewBody>> things;
  for (const ViewPose& p : poses) {
    ViewBody b = world.view_body(p.id);
    if (b.part == ViewBody::Part::arm || b.part == ViewBody::Part::hand) continue;
    const std::string root = b.name.substr(0, b.name.find('.'));
    ++bodies_of[root];
    things.emplace_back(p, std::move(b));
  }
  int n = 0;
  for (const auto& [pose, body] : things) {
    if (body.part == ViewBody::Part::table) {
      for (const ViewShape& s : body.shapes) x += geom(s, 0.0, kTable) + "\n";
      continue;
    }
    const std::string root = body.name.substr(0, body.name.find('.'));
    const SceneObject* o = scene.find(root);
    const double mass = (o ? object_model(*o, classes).mass : ObjectModel::kDefaultMass) / bodies_of[root];
    x += fmt::format("<body name=\"b{}_{}\" pos=\"{}\" quat=\"{}\"><freejoint/>", n++, body.name, vec(pose.position),
                     quat(pose.orientation));
    for (const ViewShape& s : body.shapes) x += geom(s, mass / static_cast<double>(body.shapes.size()), kObject);
    x += "</body>\n";
  }
  x += "</worldbody>\n";
  // Mimic joints follow their leader, as the ODE world's hand drives them.
  std::string equalities;
  for (const sim::ModelLink& l : model.links) {
    if (l.joint.mimic.empty()) continue;
    const int leader = model.find_joint_link(l.joint.mimic);
    if (leader < 0) continue;
    equalities += fmt::format("<joint joint1=\"{}\" joint2=\"{}\" polycoef=\"0 {:.6g} 0 0 0\"/>", l.joint.name,
                              model.links[leader].joint.name, l.joint.multiplier);
  }
  if (!equalities.empty()) x += "<equality>" + equalities + "</equality>\n";
  x += "</mujoco>\n";

  // The arm at its posture (its joints in the model's order), the hand open.
  const std::vector<double> posture = robot.posture();
  std::map<int, double> arm_q;
  for (std::size_t k = 0, j = 0; k < arm_links; ++k)
    if (k > 0 && model.links[k].joint.moves() && j < posture.size()) arm_q[static_cast<int>(k)] = posture[j++];
  for (int l : joint_links) {
    out.robot_joints.push_back(model.links[l].joint.name);
    out.robot_q.push_back(arm_q.contains(l) ? arm_q[l] : 0.0);
  }
  return out;
}

}  // namespace lam::bench
