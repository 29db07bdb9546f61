#include "standard_sensors.hpp"

#include <cmath>
#include <map>

namespace lam::sensors {

namespace {

/// Every finger's mean pad force over the threshold: the hand holds something. Once on, it stays
/// on until a finger's force falls below kRelease of the threshold: a fingertip that bounces on
/// the object as the grip settles does not let go of it (the same forces give the same answer,
/// so reading twice in a tick is harmless).
class Grasped : public Sensor {
 public:
  static constexpr double kRelease = 0.1;
  void configure(const RobotDecl& robot) override { threshold_ = robot.number("grasp_threshold", 0.5); }
  bool read(const ArmDriver&, const HandDriver& hand) const override {
    on_ = every_finger_over(hand, on_ ? kRelease * threshold_ : threshold_);
    return on_;
  }

 private:
  bool every_finger_over(const HandDriver& hand, double threshold) const {
    const auto pads = hand.tactile();
    const auto fingers = hand.pad_fingers();
    std::map<int, std::pair<double, int>> sum;
    for (std::size_t i = 0; i < pads.size() && i < fingers.size(); ++i) {
      sum[fingers[i]].first += pads[i];
      sum[fingers[i]].second += 1;
    }
    if (sum.empty()) return false;
    for (const auto& [finger, s] : sum) {
      if (s.first / s.second <= threshold) return false;
    }
    return true;
  }
  double threshold_ = 0.5;
  mutable bool on_ = false;
};

/// The external force on the end effector along z over the threshold: the arm touches something.
class ContactZ : public Sensor {
 public:
  void configure(const RobotDecl& robot) override { threshold_ = robot.number("contact_threshold", 3.0); }
  bool read(const ArmDriver& arm, const HandDriver&) const override {
    return std::abs(arm.external_force().z()) > threshold_;
  }

 private:
  double threshold_ = 3.0;
};

}  // namespace

std::unique_ptr<Sensor> make(const std::string& name) {
  if (name == "grasped") return std::make_unique<Grasped>();
  if (name == "contact_z") return std::make_unique<ContactZ>();
  return nullptr;
}

void register_all(PluginRegistrar& registrar) {
  registrar.add(ComponentKind::sensor, "grasped", "mean tactile force of every finger over grasp_threshold",
                [] { return make("grasped"); });
  registrar.add(ComponentKind::sensor, "contact_z", "external force along z over contact_threshold",
                [] { return make("contact_z"); });
}

}  // namespace lam::sensors
