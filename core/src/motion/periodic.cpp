#include "lam/core/motion/periodic.hpp"

#include <cmath>

namespace lam::motion {

Eigen::Vector3d PeriodicMotion::at(double t) const {
  return origin + a * std::sin(omega * t) + b * std::cos(omega * t) - b;
}

Eigen::Vector3d PeriodicMotion::velocity(double t) const {
  return omega * (a * std::cos(omega * t) - b * std::sin(omega * t));
}

double PeriodicMotion::period() const { return 2.0 * M_PI / omega; }

}  // namespace lam::motion
