#include "lam/core/grip.hpp"

#include <cmath>

namespace lam {

int leading_joint(const std::vector<double>& closing) {
  int best = -1;
  for (std::size_t j = 0; j < closing.size(); ++j)
    if (closing[j] != 0.0 && (best < 0 || std::abs(closing[j]) > std::abs(closing[best]))) best = static_cast<int>(j);
  return best;
}

double release_travel(HandJoint::Kind kind) { return kind == HandJoint::Kind::revolute ? 0.3 : 0.01; }

bool at_limit(const HandJoint& joint, double position, double speed) {
  constexpr double kTolerance = 1e-6;
  return (speed > 0.0 && position >= joint.upper - kTolerance) || (speed < 0.0 && position <= joint.lower + kTolerance);
}

}  // namespace lam
