#include "lam/demonstrator/human_reach.hpp"

#include <algorithm>
#include <cmath>

namespace lam::demonstrator {

double minimum_jerk(double s) {
  s = std::clamp(s, 0.0, 1.0);
  return s * s * s * (10.0 + s * (-15.0 + 6.0 * s));
}

HumanReach::HumanReach(const motion::Pose& from, const motion::Pose& to, std::vector<Submovement> submovements,
                       double turn_start, double turn_duration)
    : from_(from), to_(to), submovements_(std::move(submovements)), turn_start_(turn_start),
      turn_duration_(std::max(turn_duration, 1e-3)) {}

namespace {

/// A unit vector at right angles to `d`, in a random direction about it.
Eigen::Vector3d aside_of(const Eigen::Vector3d& d, std::mt19937& rng) {
  const Eigen::Vector3d axis = d.norm() > 1e-9 ? d.normalized() : Eigen::Vector3d::UnitZ();
  const Eigen::Vector3d any = std::abs(axis.z()) < 0.9 ? Eigen::Vector3d::UnitZ() : Eigen::Vector3d::UnitX();
  const Eigen::Vector3d u = axis.cross(any).normalized(), v = axis.cross(u);
  const double a = std::uniform_real_distribution<double>(0.0, 2.0 * M_PI)(rng);
  return std::cos(a) * u + std::sin(a) * v;
}

}  // namespace

HumanReach HumanReach::plan(const motion::Pose& from, const motion::Pose& to, const OperatorModel& m,
                            std::mt19937& rng) {
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const auto time_for = [&](double distance) { return m.reach_time_base + distance / m.reach_speed; };
  const Eigen::Vector3d delta = to.position - from.position;
  const double distance = delta.norm();
  double t = m.reaction_max * unit(rng);
  const double begin = t;

  // Where the reach first ends: over or short of the goal along the way.
  const Eigen::Vector3d along = distance > 1e-6 ? Eigen::Vector3d(delta / distance) : Eigen::Vector3d::Zero();
  const Eigen::Vector3d miss = along * std::min(m.miss * distance, m.miss_max) * (2.0 * unit(rng) - 1.0);
  const Eigen::Vector3d first_end = to.position + miss;

  std::vector<Submovement> subs;
  Eigen::Vector3d at = from.position;
  if (distance > 0.03 && unit(rng) < m.via_probability) {
    const double aside = std::min(m.via_aside * distance, m.via_max) * (0.3 + 0.7 * unit(rng));
    const Eigen::Vector3d via = from.position + 0.5 * delta + aside * aside_of(delta, rng);
    subs.push_back({t, time_for((via - at).norm()), via - at});
    at = via;
    const bool hesitates = unit(rng) < m.hesitation_probability;
    t += hesitates ? subs.back().duration + 0.1 + (m.hesitation_max - 0.1) * unit(rng) : 0.6 * subs.back().duration;
  }
  subs.push_back({t, time_for((first_end - at).norm()), first_end - at});
  const double main_end = t + subs.back().duration;
  // The correction starts as the main submovement slows down (it is seen to miss).
  if (miss.norm() > 1e-4) subs.push_back({t + 0.85 * subs.back().duration, time_for(miss.norm()) * 0.6, -miss});

  const double angle = Eigen::AngleAxisd(to.orientation * from.orientation.inverse()).angle();
  const double turn = std::max(main_end - begin, m.reach_time_base + angle / m.turn_speed);
  return HumanReach(from, to, std::move(subs), begin, turn);
}

motion::Pose HumanReach::at(double t) const {
  motion::Pose p;
  p.position = from_.position;
  for (const Submovement& s : submovements_) p.position += s.displacement * minimum_jerk((t - s.start) / s.duration);
  p.orientation = from_.orientation.slerp(minimum_jerk((t - turn_start_) / turn_duration_), to_.orientation);
  return p;
}

double HumanReach::end() const {
  double end = turn_start_ + turn_duration_;
  for (const Submovement& s : submovements_) end = std::max(end, s.start + s.duration);
  return end;
}

}  // namespace lam::demonstrator
