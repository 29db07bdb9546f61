#pragma once
// What a replay draws of a simulated world (docs/output.md, replay.html): the bodies there are,
// each a few primitive shapes fixed in its frame, and where each body is. A simulation reports the
// shapes it simulates (the robot's links from its URDF collision geometry, each object from its
// class's shape), so the page shows what the physics touched, not a picture of it.

#include <string>
#include <vector>

#include <Eigen/Geometry>

namespace lam {

struct ViewShape {
  enum class Kind { box, sphere, cylinder, capsule };
  Kind kind = Kind::box;
  /// box: full sizes; sphere: radius; cylinder and capsule: radius, length (of the straight part), along z.
  Eigen::Vector3d size = Eigen::Vector3d::Zero();
  Eigen::Vector3d position = Eigen::Vector3d::Zero();  ///< in the body's frame
  Eigen::Quaterniond orientation = Eigen::Quaterniond::Identity();
};

struct ViewBody {
  enum class Part { arm, hand, object, drop, table };
  std::string name;   ///< the object, or the robot link the body starts at
  Part part = Part::object;
  std::string color;  ///< the class's `color` ("#rrggbb"); empty: the page chooses by part
  std::vector<ViewShape> shapes;
};

/// Where a body is at one instant; `id` names it for the whole run (a cut piece gets a new one).
struct ViewPose {
  int id = 0;
  Eigen::Vector3d position = Eigen::Vector3d::Zero();
  Eigen::Quaterniond orientation = Eigen::Quaterniond::Identity();
};

const char* part_name(ViewBody::Part part);

}  // namespace lam
