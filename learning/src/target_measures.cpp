#include "lam/learning/target_measures.hpp"

#include <cmath>

namespace lam::learning {

TargetMeasures target_measures(const Eigen::Vector3d& start, const Eigen::Vector3d& end,
                               const std::vector<Eigen::Vector3d>& objects, double alpha, double at_object,
                               const std::vector<std::optional<Eigen::Vector3d>>& along,
                               double directionless) {
  TargetMeasures m;
  const Eigen::Vector3d l = end - start;  // eq. 3.3
  for (std::size_t j = 0; j < objects.size(); ++j) {
    const Eigen::Vector3d& p = objects[j];
    Eigen::Vector3d a = p - start;  // eq. 3.4
    if (a.norm() < at_object) a = p - end;  // from E back to the object: |cos| is 1 straight away from it
    if (j < along.size() && along[j]) a = *along[j];
    const double norms = l.norm() * a.norm();
    const double c = norms > 0.0 ? l.dot(a) / norms : 0.0;  // eq. 3.5
    const double dir = l.norm() < directionless ? 0.0 : 1.0 - std::abs(c);  // eq. 3.6
    const double dist = (p - end).norm();                   // eqs. 3.7–3.8
    m.direction.push_back(dir);
    m.distance.push_back(dist);
    m.combined.push_back(alpha * dist + (1.0 - alpha) * dir);  // eq. 3.9
    if (m.best < 0 || m.combined.back() < m.combined[static_cast<std::size_t>(m.best)])
      m.best = static_cast<int>(m.combined.size()) - 1;
  }
  return m;
}

}  // namespace lam::learning
