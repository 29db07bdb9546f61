#pragma once
// Periodic motion (thesis eqs. 2.10–2.12): x(t) = x(0) + a sin(ωt) + b cos(ωt) − b, per axis.

#include <Eigen/Core>

namespace lam::motion {

struct PeriodicMotion {
  Eigen::Vector3d origin = Eigen::Vector3d::Zero();  ///< x(0)
  Eigen::Vector3d a = Eigen::Vector3d::Zero();       ///< sine amplitudes
  Eigen::Vector3d b = Eigen::Vector3d::Zero();       ///< cosine amplitudes
  double omega = 1.0;                                ///< rad/s

  Eigen::Vector3d at(double t) const;
  Eigen::Vector3d velocity(double t) const;
  double period() const;
};

}  // namespace lam::motion
