// The kinematic backend's hardware and perception: what the engine and the primitives command and
// see of the kinematic world (kinematic_backend.cpp moves it).

#include "kinematic_backend.hpp"

#include <cmath>
#include <random>

#include "lam/core/grip.hpp"

namespace lam::kinematic {

namespace {

constexpr double kPadForce = 1.5;     // N on each pad of a gripping hand
constexpr double kDriveForce = 20.0;  // N (or Nm) a gripping drive reports

}  // namespace

class KinematicBackend::Arm : public ArmDriver {
 public:
  explicit Arm(KinematicBackend& w) : w_(w) {}
  motion::Pose pose() const override { return w_.ee_; }
  Eigen::Vector3d velocity() const override { return w_.velocity_; }
  void command_pose(const motion::Pose& desired) override { w_.commanded_ = desired; }
  void command_force(const Eigen::Vector3d& force) override { w_.force_cmd_ = force; }
  Eigen::Vector3d external_force() const override { return w_.external_; }

 private:
  KinematicBackend& w_;
};

class KinematicBackend::Hand : public HandDriver {
 public:
  explicit Hand(KinematicBackend& w) : w_(w) {}
  std::vector<HandJoint> joints() const override { return w_.joints_; }
  std::vector<double> positions() const override { return w_.q_; }
  void command_positions(const std::vector<double>& q, double speed) override {
    w_.q_target_ = q;
    w_.q_target_.resize(w_.q_.size(), 0.0);
    w_.q_speed_ = speed;
    w_.velocity_mode_ = false;
  }
  void command_velocities(const std::vector<double>& qdot, Motion motion) override {
    w_.qdot_ = qdot;
    w_.qdot_.resize(w_.q_.size(), 0.0);
    w_.velocity_mode_ = true;
    w_.closing_ = motion == Motion::closing;
    if (w_.closing_) w_.lead_ = leading_joint(w_.qdot_);
  }
  void stop_fingers() override {
    w_.qdot_.assign(w_.q_.size(), 0.0);
    w_.velocity_mode_ = true;
  }
  std::vector<double> efforts() const override {
    std::vector<double> out(w_.q_.size(), 0.0);
    if (!w_.held_.empty() && w_.lead_ >= 0) out[w_.lead_] = std::copysign(kDriveForce, w_.grip_direction_);
    return out;
  }
  std::vector<double> tactile() const override {
    if (!w_.tactile_) return {};
    return std::vector<double>(2 * static_cast<std::size_t>(w_.fingers_), w_.held_.empty() ? 0.0 : kPadForce);
  }
  std::vector<int> pad_fingers() const override {
    std::vector<int> out;
    if (w_.tactile_)
      for (int f = 0; f < w_.fingers_; ++f) out.insert(out.end(), {f, f});  // two pads a finger
    return out;
  }

 private:
  KinematicBackend& w_;
};

class KinematicBackend::Vision : public Perception {
 public:
  explicit Vision(KinematicBackend& w) : w_(w) {}
  std::vector<PerceivedObject> perceive() override {
    std::vector<PerceivedObject> out;
    std::normal_distribution<double> pos(0.0, 1.0);
    for (const Body& b : w_.bodies_) {
      PerceivedObject o{b.name, b.position, std::nullopt, b.top(), b.bottom(), b.extent(), b.handle_position(), std::nullopt, 0.0};
      if (w_.position_noise_ > 0)
        o.position += w_.position_noise_ * Eigen::Vector3d(pos(w_.rng_), pos(w_.rng_), pos(w_.rng_));
      if (b.elongated) o.yaw = b.yaw + (w_.yaw_noise_ > 0 ? w_.yaw_noise_ * pos(w_.rng_) : 0.0);
      if (b.opens_up()) {
        o.floor = b.bottom() + b.wall;
        o.opening = std::min(b.box().x(), b.box().y()) - b.wall;
      }
      out.push_back(std::move(o));
    }
    return out;
  }
  std::optional<std::string> support_of(const std::string& object) const override { return w_.support_of(object); }
  double surface_distance(const std::string& a, const std::string& b) const override {
    const Body* x = w_.body(a);
    const Body* y = w_.body(b);
    return x && y ? kinematic::surface_distance(*x, *y) : 1e9;
  }

 private:
  KinematicBackend& w_;
};

KinematicBackend::KinematicBackend()
    : arm_(std::make_unique<Arm>(*this)), hand_(std::make_unique<Hand>(*this)), vision_(std::make_unique<Vision>(*this)) {}
KinematicBackend::~KinematicBackend() = default;

ArmDriver& KinematicBackend::arm() { return *arm_; }
HandDriver& KinematicBackend::hand() { return *hand_; }
Perception& KinematicBackend::perception() { return *vision_; }

}  // namespace lam::kinematic
