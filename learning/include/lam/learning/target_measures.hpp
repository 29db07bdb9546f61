#pragma once
// Which object an arm motion went for (thesis 3.2.3.2, eqs. 3.3–3.9): a motion from S to E is
// compared with each object P_j by the direction measure 1 − |cos(L, P_j − S)| (towards or away
// from it) and the distance measure ‖P_j − E‖, combined as α·dist + (1 − α)·dir; the object with
// the lowest combined measure is the target.

#include <optional>
#include <vector>

#include <Eigen/Core>

namespace lam::learning {

struct TargetMeasures {
  std::vector<double> direction;  ///< eq. 3.6, per object
  std::vector<double> distance;   ///< eq. 3.8, per object (m)
  std::vector<double> combined;   ///< eq. 3.9, per object
  int best = -1;                  ///< the index of the lowest combined measure; -1 without objects
};

/// α of eq. 3.9: the thesis leaves it open; 0.5 weighs a metre of distance like a right angle.
inline constexpr double kDefaultAlpha = 0.5;

/// The measures of the motion S → E against each object. Where a motion starts at an object (S
/// within `at_object` of it), P_j − S has no direction: the direction used is the one from the
/// object to E, a motion straight away from where it starts. `along`, one entry an object (may
/// be empty), gives the direction to use instead of P_j − S where it says one: for what the hand
/// moves itself, the way that object went (a pushed apple follows the hand whichever way its
/// centre lies from the hand), for a place the motion leaves, from that place to E.
/// A motion shorter than `directionless` goes no way to speak of (a turn of the hand in place,
/// the hand settling): its direction measure is 0 for every object, and the distance decides.
TargetMeasures target_measures(const Eigen::Vector3d& start, const Eigen::Vector3d& end,
                               const std::vector<Eigen::Vector3d>& objects, double alpha = kDefaultAlpha,
                               double at_object = 0.02, const std::vector<std::optional<Eigen::Vector3d>>& along = {},
                               double directionless = 0.0);

}  // namespace lam::learning
