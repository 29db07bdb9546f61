#pragma once
// A class's `shape = …` (docs/dsl.md, shapes) resolved once into its geometry: the one place the
// rules live that both backends, the scene checks, campaigns, the object repository and the
// compiler read — how big an object is, where a handle sits, what lies along its x axis.

#include <optional>
#include <string_view>

#include <Eigen/Core>

#include "lam/core/value.hpp"

namespace lam {

struct ObjectShape {
  enum class Kind { box, sphere, cylinder, capsule, vessel };

  /// How far a box's handle stands over the bottom of the box (m): it does not bear on what the
  /// box stands on. A vessel's handle is flush with its rim.
  static constexpr double kHandleClearance = 0.002;
  /// A box this many times longer (x) than wide (y) lies along its x axis.
  static constexpr double kElongation = 2.5;

  Kind kind = Kind::box;
  Eigen::Vector3d size = Eigen::Vector3d::Zero();  ///< box: edge lengths along x, y, z
  double radius = 0.0;                             ///< sphere, cylinder, capsule; vessel: outer
  double length = 0.0;                             ///< cylinder: along z; capsule: its cylindrical part, along x
  double height = 0.0;                             ///< vessel: outer height
  double wall = 0.0;                               ///< vessel: wall and bottom thickness
  std::optional<Eigen::Vector3d> handle;           ///< box, vessel: a handle's edge lengths, out of its −x side

  /// From `box(…)`, `sphere(…)`, …; throws std::invalid_argument for another name or a missing
  /// or ill-typed argument (lowering has checked the arguments of what a file writes).
  static ObjectShape from(const Call& call);

  std::string_view name() const;
  /// Half extents of the body itself (the handle left out), in the object's frame.
  Eigen::Vector3d half_extents() const;
  /// A handle's middle in the object's frame.
  std::optional<Eigen::Vector3d> handle_centre() const;
  /// The box round the body and its handle: its half extents and its centre, object frame.
  Eigen::Vector3d bounds_half_extents() const;
  Eigen::Vector3d bounds_centre() const;
  /// Whether the object lies along its x axis, so that its heading can be seen and aimed along: a
  /// capsule, a box much longer than wide, anything with a handle.
  bool elongated() const;
  /// A vessel's inside radius; 0 for the other shapes.
  double inner_radius() const;
  /// Whether its top is flat enough to set something on or lean on (not a ball or a capsule).
  bool flat_top() const { return kind != Kind::sphere && kind != Kind::capsule; }
};

}  // namespace lam
