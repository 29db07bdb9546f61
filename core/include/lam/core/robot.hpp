#pragma once
// A robot declaration (`robot lwr_sdh { … }`): which arm and hand plugins, where the base is,
// the preshapes, the detection thresholds D_ij of thesis Table 2.3 and the controller gains.

#include <span>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Core>

#include "lam/core/primitive.hpp"
#include "lam/core/value.hpp"

namespace lam {

/// The properties a robot declaration may set (`preshape` may be given more than once).
std::span<const ParamSpec> robot_property_specs();

struct RobotDecl {
  std::string name;
  std::vector<std::pair<std::string, Value>> properties;  ///< in the order written
  std::string source_dir;  ///< the folder of the file that declares it; model paths are relative to it

  const Value* property(std::string_view name) const;
  /// A numeric property in SI units, or `fallback` when it is not set.
  double number(std::string_view name, double fallback) const;
  /// A three-element vector property in SI units (`base = (0, 0, 0)`), or `fallback`.
  Eigen::Vector3d vector3(std::string_view name, const Eigen::Vector3d& fallback) const;
  /// The names of the declared preshapes (`preshape = power(…)`).
  std::vector<std::string> preshapes() const;
  /// The joint angles of a preshape (radians); empty when the robot has none of that name.
  std::vector<double> preshape(std::string_view name) const;
  /// How the joints move when the hand grasps from that preshape: a relative speed per joint
  /// (`close = (…)`); empty when the preshape does not say (then every finger joint closes alike).
  std::vector<double> preshape_closing(std::string_view name) const;
  /// The height above an object's bottom at which the grasp centre takes it from above
  /// (`height = …`): for flat objects, so that the fingertips clear what the object lies on.
  std::optional<double> preshape_height(std::string_view name) const;
  /// A text property naming a file (a URDF), resolved against source_dir; empty when not set.
  std::string model_path(std::string_view component) const;
};

}  // namespace lam
