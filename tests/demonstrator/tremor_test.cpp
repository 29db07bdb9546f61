// Physiological tremor (docs/learning.md): a few millimetres at 8–12 Hz.

#include <gtest/gtest.h>

#include <cmath>
#include <complex>

#include "lam/demonstrator/tremor.hpp"

namespace lam::demonstrator {
namespace {

TEST(Tremor, StaysWithinItsAmplitudeAndItsPowerLiesIn8To12Hz) {
  for (unsigned seed : {1u, 2u, 3u}) {
    std::mt19937 rng(seed);
    const Tremor tremor(0.002, rng);
    const int n = 2000;
    const double dt = 0.001;  // 2 s at 1 kHz: 0.5 Hz bins
    std::vector<double> x(n);
    double most = 0.0;
    for (int k = 0; k < n; ++k) {
      const Eigen::Vector3d o = tremor.at(k * dt);
      most = std::max(most, o.norm());
      x[k] = (o.x() + o.y() + o.z()) * (0.5 - 0.5 * std::cos(2.0 * M_PI * k / n));  // Hann window
    }
    EXPECT_LE(most, 0.002 + 1e-12);
    EXPECT_GT(most, 0.0002);
    // The spectrum's energy: nearly all of it inside the band (the window spreads it 1 Hz).
    double in_band = 0.0, all = 0.0;
    for (int bin = 1; bin < n / 2; ++bin) {
      std::complex<double> c = 0.0;
      for (int k = 0; k < n; ++k) c += x[k] * std::polar(1.0, -2.0 * M_PI * bin * k / n);
      const double f = bin / (n * dt), power = std::norm(c);
      all += power;
      if (f >= 7.0 && f <= 13.0) in_band += power;
    }
    EXPECT_GT(in_band / all, 0.95) << "seed " << seed;
  }
}

}  // namespace
}  // namespace lam::demonstrator
