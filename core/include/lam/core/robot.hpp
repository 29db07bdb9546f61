#pragma once
// A robot declaration (`robot NAME { … }`): which arm and hand plugins and models, what the
// hand is (fingers, tactile pads), where the base is, the grasp types' preshapes and closing, the
// start pose and posture, the reach, the detection thresholds D_ij of thesis Table 2.3 and the
// controller gains (docs/robots.md).

#include <span>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Core>

#include "lam/core/primitive.hpp"
#include "lam/core/rules.hpp"
#include "lam/core/value.hpp"

namespace lam {

/// The properties a robot declaration may set (`preshape` may be given more than once), with the
/// value of each that has one when a declaration leaves it out: the one place those are written.
std::span<const ParamSpec> robot_property_specs();

struct RobotDecl {
  std::string name;
  std::vector<std::pair<std::string, Value>> properties;  ///< in the order written
  std::string source_dir;  ///< the folder of the file that declares it; model paths are relative to it

  const Value* property(std::string_view name) const;
  /// A numeric property in SI units, or its default (robot_property_specs) when it is not set;
  /// std::logic_error for a property that has no default.
  double number(std::string_view name) const;
  /// A three-element vector property in SI units (`base = (0, 0, 0)`), or its default.
  Eigen::Vector3d vector3(std::string_view name) const;
  /// How many recoveries the robot allows before an action fails (`retries = …`); unset: the
  /// engine's own number.
  std::optional<int> retries() const;
  /// The names of the declared preshapes (`preshape = power(…)`).
  std::vector<std::string> preshapes() const;
  /// The joint angles of a preshape (radians); empty when the robot has none of that name.
  std::vector<double> preshape(std::string_view name) const;
  /// How the joints move when the hand grasps from that preshape: a relative speed per joint
  /// (`close = (…)`); empty when the preshape does not say (then every finger joint closes alike).
  std::vector<double> preshape_closing(std::string_view name) const;
  /// The relative speed of each of `joints` hand joints when the hand closes from that preshape:
  /// its `close = (…)`, joints it leaves out at 0; every joint at 1 when it does not say.
  std::vector<double> closing(std::string_view name, std::size_t joints) const;
  /// How the joints move when the open hand narrows from that preshape to fit into a vessel
  /// (`narrow = (…)`): a relative speed per joint; as it closes when the preshape does not say.
  std::vector<double> narrowing(std::string_view name, std::size_t joints) const;
  /// The height above an object's bottom at which the grasp centre takes it from above
  /// (`height = …`): for flat objects, so that the fingertips clear what the object lies on.
  std::optional<double> preshape_height(std::string_view name) const;
  /// Where that preshape's grasp centre is, from the tool centre point in the hand's axes
  /// (`centre = (…)`): a pinch between two fingers that meet off the hand's axis. Unset: the tool
  /// centre point.
  std::optional<Eigen::Vector3d> preshape_centre(std::string_view name) const;
  /// Which side that preshape leaves open between its fingers, a unit direction in the hand's axes
  /// (`opens = (…)`): what arm_move's `facing` turns towards an object. Unset: the hand's −y.
  Eigen::Vector3d preshape_opens(std::string_view name) const;
  /// The arm's base in the world (`base = (…)`; the origin when not set): the one place it is read.
  Eigen::Vector3d base() const { return vector3("base"); }
  /// The robot as a scene places it: `robot NAME at (x, y[, z])` sets the base; `at` empty: as declared.
  RobotDecl placed_at(const std::vector<double>& at) const;
  /// Where the tool centre point starts and rests, from the base (`start = (…)`).
  Eigen::Vector3d start() const { return vector3("start"); }
  /// The distance thresholds D_ij of thesis Table 2.3 (`d11 = …`), the defaults where unset.
  RuleThresholds thresholds() const;
  /// How far from the base, horizontally, the hand can go (`reach = …`).
  double reach() const { return number("reach"); }
  /// The hand's heading (measured as arm_move's heading is) with which the wrist can tip a held
  /// object about the hand's y axis (`tip_heading = …`): a posture preference.
  double tip_heading() const { return number("tip_heading"); }
  /// `mount = floating`: no arm carries the hand (a virtual-reality demonstration's hand).
  bool floating() const;
  /// The number of fingers the hand declares (`hand = NAME(…, fingers = 3)`); 0 when it does not.
  int fingers() const;
  /// Whether the hand declares tactile pads (`tactile = pads`) or none (`tactile = none`); unset
  /// when it does not say.
  std::optional<bool> tactile() const;
  /// The force (N; Nm for a turning finger) each finger drive holds with once the hand has closed
  /// on something, for a force-controlled gripper (`hand = NAME(…, grasp_force = 70 N)`); 0 when
  /// the hand holds by squeezing its joints a little past where they stopped.
  double grasp_force() const;
  /// The arm's preferred joint angles (`posture = (…)`); empty when not set.
  std::vector<double> posture() const;
  /// A text property naming a file (a URDF), resolved against source_dir; empty when not set.
  std::string model_path(std::string_view component) const;
};

}  // namespace lam
