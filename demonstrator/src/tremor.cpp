#include "lam/demonstrator/tremor.hpp"

#include <cmath>

namespace lam::demonstrator {

Tremor::Tremor(double amplitude, std::mt19937& rng) {
  std::uniform_real_distribution<double> band(8.0, 12.0), phase(0.0, 2.0 * M_PI);
  std::normal_distribution<double> gauss;
  for (Component& c : components_) {
    c.frequency = band(rng);
    c.phase = phase(rng);
    Eigen::Vector3d d(gauss(rng), gauss(rng), gauss(rng));
    if (d.norm() < 1e-9) d = Eigen::Vector3d::UnitX();
    c.direction = d.normalized() * amplitude / components_.size();
  }
}

Eigen::Vector3d Tremor::at(double t) const {
  Eigen::Vector3d offset = Eigen::Vector3d::Zero();
  for (const Component& c : components_) offset += c.direction * std::sin(2.0 * M_PI * c.frequency * t + c.phase);
  return offset;
}

}  // namespace lam::demonstrator
