#pragma once
// A reach as a person makes it: minimum-jerk submovements (Flash and Hogan 1985) whose
// displacements add, each starting before the one before has ended (Flash and Henis 1991) — a
// first one towards a via point off the straight line, one that ends a little over or short of
// the goal, and a small correction — while the hand turns to the goal's orientation on one
// minimum-jerk profile. A hesitation is a pause between two submovements.

#include <random>
#include <vector>

#include <Eigen/Geometry>

#include "lam/core/motion/cartesian_dmp.hpp"
#include "lam/demonstrator/operator_model.hpp"

namespace lam::demonstrator {

/// The minimum-jerk profile 10s³ − 15s⁴ + 6s⁵ at s in [0, 1] (0 before, 1 after).
double minimum_jerk(double s);

class HumanReach {
 public:
  struct Submovement {
    double start = 0.0, duration = 1.0;  ///< s
    Eigen::Vector3d displacement = Eigen::Vector3d::Zero();
  };

  HumanReach() = default;
  HumanReach(const motion::Pose& from, const motion::Pose& to, std::vector<Submovement> submovements,
             double turn_start, double turn_duration);

  /// A reach from `from` to `to` as `model`'s operator makes it, drawn from `rng`.
  static HumanReach plan(const motion::Pose& from, const motion::Pose& to, const OperatorModel& model,
                         std::mt19937& rng);

  /// Where the hand is `t` seconds after the reach began.
  motion::Pose at(double t) const;
  /// When the last submovement and the turn are over.
  double end() const;
  const std::vector<Submovement>& submovements() const { return submovements_; }

 private:
  motion::Pose from_, to_;
  std::vector<Submovement> submovements_;
  double turn_start_ = 0.0, turn_duration_ = 1.0;
};

}  // namespace lam::demonstrator
