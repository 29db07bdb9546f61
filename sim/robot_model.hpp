#pragma once
// A robot's links and joints as urdfdom reads them from URDF, flattened in tree order (every
// link after its parent): what the simulation builds bodies and hinges from, forward kinematics
// over the whole tree, and the arm's KDL chain for the controller (kdl_parser would pull in ROS 1,
// docs/simulation.md).

#include <string>
#include <vector>

#include <Eigen/Geometry>
#include <kdl/chain.hpp>

namespace lam::sim {

struct ModelGeometry {
  enum class Shape { box, cylinder, sphere };
  Shape shape = Shape::box;
  Eigen::Vector3d size = Eigen::Vector3d::Zero();  ///< box: full sizes; cylinder: radius, length; sphere: radius
  Eigen::Isometry3d origin = Eigen::Isometry3d::Identity();  ///< in the link frame
};

struct ModelJoint {
  enum class Type { fixed, revolute, prismatic };
  bool moves() const { return type != Type::fixed; }
  std::string name;
  Type type = Type::fixed;
  Eigen::Isometry3d origin = Eigen::Isometry3d::Identity();  ///< the child frame in the parent frame at q = 0
  Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();           ///< in the child frame
  double lower = 0, upper = 0, velocity = 0, effort = 0;
  std::string mimic;  ///< the joint this one follows, if any
  double multiplier = 1.0;
};

struct ModelLink {
  std::string name;
  int parent = -1;   ///< index into RobotModel::links; -1 for the root
  ModelJoint joint;  ///< to the parent (unused for the root)
  double mass = 0.0; ///< 0: no inertial (a frame, a pad)
  Eigen::Vector3d com = Eigen::Vector3d::Zero();          ///< in the link frame
  Eigen::Matrix3d inertia = Eigen::Matrix3d::Zero();      ///< about the centre of mass, link axes
  std::vector<ModelGeometry> collisions;
};

class RobotModel {
 public:
  /// Reads a URDF file; throws std::invalid_argument naming the path and the element at fault.
  static RobotModel load(const std::string& path);

  /// Hangs `child`'s tree under the link `at` with a fixed joint (a hand on an arm's flange).
  void mount(const RobotModel& child, const std::string& at);

  /// The index of a link, or -1.
  int find(const std::string& link) const;
  /// The index of the link a joint leads to, or -1.
  int find_joint_link(const std::string& joint) const;

  /// World transforms of every link for joint angles by name (missing joints at 0; mimic joints
  /// follow their leader).
  std::vector<Eigen::Isometry3d> forward(const Eigen::Isometry3d& base, const std::vector<double>& q) const;

  /// The moving (revolute or prismatic) joints that are not mimics, in tree order: the order of q
  /// for forward(); radians for revolute joints, metres for prismatic ones.
  const std::vector<int>& actuated() const { return actuated_; }
  /// The value of a link's joint given the actuated joints' values.
  double joint_value(int link, const std::vector<double>& q) const;

  /// The serial chain from `root` to `tip` (the arm) with every link's inertia; what hangs below
  /// `tip` (the hand) is lumped into tip's segment at its q = 0 pose; `tcp` is a last fixed segment.
  KDL::Chain chain(const std::string& root, const std::string& tip, const Eigen::Vector3d& tcp) const;

  std::vector<ModelLink> links;
  std::string path;

 private:
  void index();
  std::vector<int> actuated_;
};

}  // namespace lam::sim
