#pragma once
// Physiological tremor: the hand's small involuntary oscillation at 8–12 Hz, a few millimetres.
// Three sinusoids of frequencies, directions and phases drawn once; their amplitudes add up to
// the one asked for, the most the hand is ever off.

#include <array>
#include <random>

#include <Eigen/Core>

namespace lam::demonstrator {

class Tremor {
 public:
  Tremor() = default;
  Tremor(double amplitude, std::mt19937& rng);
  /// The hand's offset at time t, m.
  Eigen::Vector3d at(double t) const;

 private:
  struct Component {
    double frequency = 10.0, phase = 0.0;  ///< Hz, rad
    Eigen::Vector3d direction = Eigen::Vector3d::Zero();  ///< times the amplitude
  };
  std::array<Component, 3> components_{};
};

}  // namespace lam::demonstrator
