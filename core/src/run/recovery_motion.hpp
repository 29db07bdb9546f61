#pragma once
// The arm's part of the error handling of thesis 4.1: stop pushing, open the hand the way it
// closed when the plan says it should be empty, and retract — 15 cm up (to 30 cm at least) and
// turned back as the action began, since its turns are relative and a column run again must
// start from the same orientation (a bottle half tipped when the pour went wrong is set upright).

#include <optional>
#include <vector>

#include "lam/core/drivers.hpp"
#include "lam/core/motion/cartesian_dmp.hpp"

namespace lam::run {

class RecoveryMotion {
 public:
  /// `closing`: how the hand's joints close from the preshape in use (they open the other way).
  void start(ArmDriver& arm, HandDriver& hand, bool open_hand, const std::vector<double>& closing,
             const Eigen::Quaterniond& start_orientation);
  /// One control tick; true once the retract has had its time (2 s).
  bool tick(ArmDriver& arm, double dt);

 private:
  std::optional<motion::CartesianDmp> retract_;
  double time_ = 0.0;
};

}  // namespace lam::run
