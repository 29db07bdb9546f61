#pragma once
// Recordings made up in code for the learner's tests: the hand goes through phases, each a
// minimum-jerk motion to a pose with the fingers moving to a posture, at 100 Hz.

#include <map>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "lam/learning/recording.hpp"

namespace lam::learning::testing {

struct Phase {
  double duration = 1.0;
  Eigen::Vector3d to = Eigen::Vector3d::Zero();
  double turn = 0.0;                 ///< about this axis, rad, over the phase
  Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();
  Eigen::VectorXd q;                 ///< the fingers at the end (empty: as they are)
  double tactile = 0.0;              ///< from `touch_at` of the phase on (half way)
  bool grasped = false;              ///< likewise
  double touch_at = 0.5;
  std::map<std::string, Rel> relations;  ///< "a|b" → value, from the phase's middle on
  std::vector<std::string> carried;      ///< objects that move with the hand
  Eigen::Vector3d force = Eigen::Vector3d::Zero();  ///< felt at the wrist through the phase (and after)
};

class SyntheticRecording {
 public:
  SyntheticRecording(Eigen::Vector3d start, int joints) : at_(std::move(start)), q_(Eigen::VectorXd::Zero(joints)) {}

  void object(const std::string& name, const Eigen::Vector3d& where) { objects_[name] = where; }
  /// The object's top as recorded (`top_NAME`): this far over its centre.
  void top(const std::string& name, double above_centre) { tops_[name] = above_centre; }
  void relation(const std::string& a, const std::string& b, Rel value) { relations_[a + "|" + b] = value; }

  SyntheticRecording& then(const Phase& phase) {
    const Eigen::Vector3d from = at_;
    const Eigen::Quaterniond turned_from = turn_;
    const Eigen::VectorXd q_from = q_;
    const Eigen::VectorXd q_to = phase.q.size() ? phase.q : q_;
    const int steps = static_cast<int>(phase.duration * 100);
    force_ = phase.force;
    for (int i = 1; i <= steps; ++i) {
      const double tau = static_cast<double>(i) / steps;
      const double s = tau * tau * tau * (10 - 15 * tau + 6 * tau * tau);  // minimum jerk
      const Eigen::Vector3d before = at_;
      at_ = from + (phase.to - from) * s;
      turn_ = Eigen::Quaterniond(Eigen::AngleAxisd(phase.turn * s, phase.axis)) * turned_from;
      q_ = q_from + (q_to - q_from) * s;
      for (const std::string& name : phase.carried) objects_[name] += at_ - before;
      if (tau >= phase.touch_at) {
        tactile_ = phase.tactile;
        grasped_ = phase.grasped;
      }
      if (tau >= 0.5) {
        for (const auto& [pair, value] : phase.relations) relations_[pair] = value;
      }
      sample();
    }
    return *this;
  }
  SyntheticRecording& wait(double duration) {
    for (int i = 0; i < static_cast<int>(duration * 100); ++i) sample();
    return *this;
  }
  /// x(t) = x(0) + a sin(ωt) for `duration` seconds.
  /// x(t) = x(0) + a sin(ωt) + b cos(ωt) − b (thesis eq. 2.10): back and forth with b = 0, round
  /// (a stir) with a and b across each other.
  SyntheticRecording& oscillate(const Eigen::Vector3d& a, double omega, double duration,
                                const Eigen::Vector3d& b = Eigen::Vector3d::Zero()) {
    const Eigen::Vector3d origin = at_;
    for (int i = 1; i <= static_cast<int>(duration * 100); ++i) {
      at_ = origin + a * std::sin(omega * i * 0.01) + b * (std::cos(omega * i * 0.01) - 1);
      sample();
    }
    return *this;
  }

  Recording build() {
    Recording out = recording_;
    out.path = "synthetic.csv";
    for (auto& [name, track] : tracks_) out.objects.push_back(track);
    for (auto& [pair, track] : rel_tracks_) out.relations.push_back(track);
    return out;
  }

 private:
  void sample() {
    recording_.t.push_back(recording_.t.empty() ? 0.0 : recording_.t.back() + 0.01);
    recording_.ee.push_back({at_, turn_});
    recording_.hand_q.push_back(q_);
    recording_.tactile.push_back(tactile_);
    recording_.grasped.push_back(grasped_);
    recording_.force.push_back(force_);
    for (const auto& [name, where] : objects_) {
      ObjectTrack& track = tracks_[name];
      track.name = name;
      track.pose.resize(recording_.t.size() - 1);
      track.pose.push_back(Eigen::Vector4d(where.x(), where.y(), where.z(), 0.0));
      if (const auto top = tops_.find(name); top != tops_.end()) {
        track.top.resize(recording_.t.size() - 1);
        track.top.push_back(where.z() + top->second);
      }
    }
    for (const auto& [pair, value] : relations_) {
      RelationTrack& track = rel_tracks_[pair];
      const std::size_t bar = pair.find('|');
      track.a = pair.substr(0, bar);
      track.b = pair.substr(bar + 1);
      track.values.resize(recording_.t.size() - 1, Rel::A);
      track.values.push_back(value);
    }
  }

  Eigen::Vector3d at_;
  Eigen::Quaterniond turn_ = Eigen::Quaterniond::Identity();
  Eigen::VectorXd q_;
  double tactile_ = 0.0;
  bool grasped_ = false;
  Eigen::Vector3d force_ = Eigen::Vector3d::Zero();
  std::map<std::string, Eigen::Vector3d> objects_;
  std::map<std::string, double> tops_;
  std::map<std::string, Rel> relations_;
  std::map<std::string, ObjectTrack> tracks_;
  std::map<std::string, RelationTrack> rel_tracks_;
  Recording recording_;
};

}  // namespace lam::learning::testing
