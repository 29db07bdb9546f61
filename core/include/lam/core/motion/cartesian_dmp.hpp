#pragma once
// A Cartesian movement: one DMP per axis for the position and one for the rotation angle about a
// fixed axis (axis/angle, thesis 2.1.2.3: "a single DMP for θ(t) from zero to θ_eq", weights zero).

#include <array>
#include <optional>

#include <Eigen/Geometry>

#include "lam/core/motion/dmp.hpp"

namespace lam::motion {

struct Pose {
  Eigen::Vector3d position = Eigen::Vector3d::Zero();
  Eigen::Quaterniond orientation = Eigen::Quaterniond::Identity();
};

class CartesianDmp {
 public:
  /// From `start` to `goal` in about `duration` seconds; `weights[axis]` shape each position
  /// axis (empty: straight), scaled by α_ω (eq. 2.8) from `learned_distance` when it is > 0.
  CartesianDmp(const Pose& start, const Pose& goal, double duration,
               const std::array<std::vector<double>, 3>& weights = {}, double learned_distance = 0.0,
               DmpParams params = {});

  /// A turn in place from `start` by `turn`, the whole of its angle (past a half turn, too: the
  /// shortest way to the pose it ends in may be the other way round).
  CartesianDmp(const Pose& start, const Eigen::AngleAxisd& turn, double duration, DmpParams params = {});

  /// The same turn about `pivot` instead of the start position: the position keeps its place on
  /// the circle about the pivot through the whole turn (a held scoop tipped about its own middle).
  CartesianDmp(const Pose& start, const Eigen::AngleAxisd& turn, const Eigen::Vector3d& pivot, double duration,
               DmpParams params = {});

  /// Joining: continue from the current position and velocity of the movement before.
  void join(const Eigen::Vector3d& position, const Eigen::Vector3d& velocity);

  /// Advances by dt and returns the new desired pose.
  Pose step(double dt);
  Pose pose() const;
  Eigen::Vector3d velocity() const;
  double time() const { return axes_[0].time(); }
  /// Position within `tolerance` of the goal and at rest (speed below 1 mm/s).
  bool reached(double tolerance) const;

 private:
  std::array<Dmp, 3> axes_;
  Dmp angle_;
  Eigen::Vector3d axis_ = Eigen::Vector3d::UnitZ();
  Eigen::Quaterniond start_orientation_;
  Eigen::Vector3d goal_;
  std::optional<Eigen::Vector3d> pivot_;  ///< a turn about this point: the position follows the angle
  Eigen::Vector3d start_position_ = Eigen::Vector3d::Zero();
};

}  // namespace lam::motion
