#include "standard_sensors.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <vector>

namespace lam::sensors {

namespace {

/// The hand holds something (thesis 2.1.2.2). With tactile pads: every finger's mean pad force
/// over the threshold. Once on, it stays on while two fingers still press with kRelease of the
/// threshold: a fingertip that bounces as the grip settles, or the one that lifts off as a held
/// bottle is tipped and its weight comes onto the other two, does not let go of it; one finger
/// alone holds nothing. Fingers their drives push open take nothing up, whatever they press on
/// (an opening hand low over the table presses its fingertips on it as it lets go). A hand without
/// pads (a parallel gripper) feels by its drives: it holds something when a finger drive pushes
/// with more than the threshold yet has stopped short of the end it pushes towards, as a
/// gripper's width stalls on an object. (The same readings give the
/// same answer, so reading twice in a tick is harmless.)
class Grasped : public Sensor {
 public:
  static constexpr double kRelease = 0.1;
  void configure(const RobotDecl& robot) override {
    threshold_ = robot.number("grasp_threshold");
    // Which way each joint closes: the way most of the robot's grasp types close it.
    closing_.clear();
    for (const std::string& shape : robot.preshapes()) {
      const std::vector<double> c = robot.preshape_closing(shape);
      if (closing_.size() < c.size()) closing_.resize(c.size(), 0.0);
      for (std::size_t j = 0; j < c.size(); ++j) closing_[j] += c[j];
    }
  }
  bool read(const ArmDriver&, const HandDriver& hand) const override {
    const std::vector<double> pads = hand.tactile();
    if (pads.empty()) {
      on_ = drive_stalled(hand, on_ ? kRelease * threshold_ : threshold_);
      return on_;
    }
    const std::vector<double> means = finger_means(pads, hand.pad_fingers());
    const auto over = [&](double threshold) {
      return static_cast<std::size_t>(std::count_if(means.begin(), means.end(), [&](double m) { return m > threshold; }));
    };
    on_ = on_ ? over(kRelease * threshold_) >= 2 : !means.empty() && over(threshold_) == means.size() && !opening(hand);
    return on_;
  }

 private:
  static std::vector<double> finger_means(const std::vector<double>& pads, const std::vector<int>& fingers) {
    std::map<int, std::pair<double, int>> sum;
    for (std::size_t i = 0; i < pads.size() && i < fingers.size(); ++i) {
      sum[fingers[i]].first += pads[i];
      sum[fingers[i]].second += 1;
    }
    std::vector<double> means;
    for (const auto& [finger, s] : sum) means.push_back(s.first / s.second);
    return means;
  }
  /// The drives together push the fingers the way they open.
  bool opening(const HandDriver& hand) const {
    const std::vector<double> effort = hand.efforts();
    double closing = 0.0;
    for (std::size_t j = 0; j < effort.size(); ++j) closing += effort[j] * (j < closing_.size() ? closing_[j] : 1.0);
    return closing < 0.0;
  }
  /// A drive pushing the way it closes, harder than `threshold`, and away from both ends of its
  /// travel by more than 2 mm (a sliding finger) or 0.05 rad (a turning one). (A drive that holds
  /// a preshape against a push from outside pushes the other way, and one at an end of its travel
  /// feels its own stop: neither holds anything.)
  bool drive_stalled(const HandDriver& hand, double threshold) const {
    const std::vector<HandJoint> joints = hand.joints();
    const std::vector<double> q = hand.positions(), effort = hand.efforts();
    for (std::size_t j = 0; j < joints.size() && j < q.size() && j < effort.size(); ++j) {
      const double closes = j < closing_.size() ? closing_[j] : 1.0;
      if (std::abs(effort[j]) <= threshold || effort[j] * closes <= 0.0) continue;
      const double margin = joints[j].kind == HandJoint::Kind::prismatic ? 0.002 : 0.05;
      if (q[j] - joints[j].lower > margin && joints[j].upper - q[j] > margin) return true;
    }
    return false;
  }
  double threshold_ = 0.5;
  std::vector<double> closing_;  ///< per joint: positive when it closes towards its upper end
  mutable bool on_ = false;
};

/// The external force on the end effector along z over the threshold: the arm touches something.
/// Once on, it stays on while the force is over kRelease of the threshold: a fingertip pressing a
/// fruit feels the force dip for a millisecond as the contact bounces, and that dip is not the
/// hand leaving it (a force sensor's signal is filtered the same way on a real arm).
class ContactZ : public Sensor {
 public:
  static constexpr double kRelease = 0.3;
  void configure(const RobotDecl& robot) override { threshold_ = robot.number("contact_threshold"); }
  bool read(const ArmDriver& arm, const HandDriver&) const override {
    on_ = std::abs(arm.external_force().z()) > (on_ ? kRelease * threshold_ : threshold_);
    return on_;
  }

 private:
  double threshold_ = 3.0;
  mutable bool on_ = false;
};

}  // namespace

std::unique_ptr<Sensor> make(const std::string& name) {
  if (name == "grasped") return std::make_unique<Grasped>();
  if (name == "contact_z") return std::make_unique<ContactZ>();
  return nullptr;
}

void register_all(PluginRegistrar& registrar) {
  registrar.add(ComponentKind::sensor, "grasped", "mean tactile force of every finger over grasp_threshold while the drives do not push the fingers open, "
                "off when fewer than two fingers press; "
                "without tactile pads, a finger drive pushing over grasp_threshold and stalled short of its end",
                [] { return make("grasped"); });
  registrar.add(ComponentKind::sensor, "contact_z", "external force along z over contact_threshold, off once under 0.3 of it",
                [] { return make("contact_z"); });
}

}  // namespace lam::sensors
