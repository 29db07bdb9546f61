// The arm and hand drivers of the simulated robot: what the engine and the primitives command.

#include "world.hpp"

#include <algorithm>
#include <cmath>

namespace lam::sim {

namespace {

class OdeArm final : public ArmDriver {
 public:
  explicit OdeArm(World& w) : w_(w) {}
  motion::Pose pose() const override { return w_.tcp; }
  Eigen::Vector3d velocity() const override { return w_.tcp_velocity; }
  void command_pose(const motion::Pose& desired) override {
    // A motion stopped where the hand is, or one that starts there, moves the reference by the
    // tracking error at once: what the force loop's integral had built against the old
    // reference's spring no longer applies, and kept it would pull the hand off what it presses.
    if ((desired.position - w_.desired.position).norm() > kReferenceJump) w_.force_control->reset();
    w_.desired = desired;
  }
  void command_force(const Eigen::Vector3d& force) override { w_.force_cmd = force; }
  Eigen::Vector3d external_force() const override { return w_.wrist; }

 private:
  World& w_;
};

class OdeHand final : public HandDriver {
 public:
  explicit OdeHand(World& w) : w_(w) {}
  std::vector<double> positions() const override { return w_.hand_positions(); }
  void command_positions(const std::vector<double>& q, double speed) override {
    w_.hand_target = q;
    w_.hand_target.resize(w_.hand_links.size(), 0.0);
    w_.hand_speed = speed;
    w_.hand_mode = World::HandMode::position;
  }
  void command_velocities(const std::vector<double>& qdot, Motion motion) override {
    w_.hand_speed_cmd = qdot;
    w_.hand_speed_cmd.resize(w_.hand_links.size(), 0.0);
    w_.hand_mode = World::HandMode::velocity;
    w_.closing = motion == Motion::closing;
    w_.hand_target = w_.hand_positions();
  }
  void stop_fingers() override {
    if (w_.hand_mode == World::HandMode::velocity && w_.closing) {
      // A hand that closed on something keeps its grip (as the SDH-2 keeps its motor current):
      // each joint keeps pushing the way it was closing (a pinch opens its distal joints).
      w_.hold_squeeze.assign(w_.hand_links.size(), 0.0);
      for (std::size_t k = 0; k < w_.hold_squeeze.size(); ++k) {
        const int kind = w_.hand_joints[k].kind == HandJoint::Kind::revolute ? 0 : 1;
        if (w_.hand_speed_cmd[k] != 0.0) w_.hold_squeeze[k] = std::copysign(kHoldSqueeze[kind], w_.hand_speed_cmd[k]);
      }
      w_.hand_mode = World::HandMode::hold;
    }
    if (w_.hand_mode == World::HandMode::hold) {
      w_.hand_target = w_.hand_positions();
      return;
    }
    w_.hand_speed_cmd.assign(w_.hand_links.size(), 0.0);
    w_.hand_mode = World::HandMode::velocity;
    w_.closing = false;
    w_.hand_target = w_.hand_positions();
  }
  std::vector<HandJoint> joints() const override { return w_.hand_joints; }
  std::vector<double> efforts() const override {
    std::vector<double> out;
    for (std::size_t k = 0; k < w_.hand_links.size(); ++k)
      out.push_back(joint_effort(w_.hinge[w_.hand_links[k]], w_.hand_feedback[k]) + (k < w_.hold_force.size() ? w_.hold_force[k] : 0.0));
    return out;
  }
  std::vector<double> tactile() const override { return w_.tactile ? w_.pad_force : std::vector<double>{}; }
  std::vector<int> pad_fingers() const override { return w_.tactile ? w_.pad_fingers : std::vector<int>{}; }
  std::optional<FingerReach> finger_reach() const override {
    // The fingers' collision shapes as they are now, their corners measured from the grasp axis.
    const Eigen::Vector3d centre = w_.tcp.position, axis = w_.tcp.orientation * Eigen::Vector3d::UnitZ();
    const dBodyID palm = w_.palm_group >= 0 ? w_.groups[w_.palm_group].body : nullptr;
    FingerReach reach{0.0, Eigen::Vector3d(0.0, 0.0, -1e9), 1e9, 0.0};
    bool any = false;
    for (dGeomID g : w_.robot_geoms) {
      const auto* info = static_cast<const World::GeomInfo*>(dGeomGetData(g));
      if (!info || !info->hand) continue;
      const bool on_palm = dGeomGetBody(g) == palm;
      const Eigen::Vector3d at = vec(dGeomGetPosition(g));
      const Eigen::Matrix3d turn = rotation(dGeomGetRotation(g));
      Eigen::Vector3d half = Eigen::Vector3d::Zero();
      double round = 0.0;  // spheres and cylinders: their radius beyond the corners
      switch (dGeomGetClass(g)) {
        case dBoxClass: {
          dVector3 l;
          dGeomBoxGetLengths(g, l);
          half = vec(l) / 2;
          break;
        }
        case dCylinderClass: {
          dReal r = 0, len = 0;
          dGeomCylinderGetParams(g, &r, &len);
          half = {0, 0, len / 2};
          round = r;
          break;
        }
        case dSphereClass: round = dGeomSphereGetRadius(g); break;
        default: continue;
      }
      for (int c = 0; c < 8; ++c) {
        const Eigen::Vector3d corner(c & 1 ? half.x() : -half.x(), c & 2 ? half.y() : -half.y(), c & 4 ? half.z() : -half.z());
        const Eigen::Vector3d d = at + turn * corner - centre;
        const double out = (d - d.dot(axis) * axis).norm() + round;
        if (on_palm) {
          reach.palm = std::min(reach.palm, -(d.dot(axis) + round));
          reach.palm_out = std::max(reach.palm_out, out);
          continue;
        }
        reach.out = std::max(reach.out, out);
        if (d.dot(axis) + round > reach.down()) reach.lead = w_.tcp.orientation.inverse() * (d + round * axis);
      }
      any = any || !on_palm;
    }
    return any ? std::optional<FingerReach>(reach) : std::nullopt;
  }

 private:
  World& w_;
};

}  // namespace

std::unique_ptr<ArmDriver> make_arm(World& w) { return std::make_unique<OdeArm>(w); }
std::unique_ptr<HandDriver> make_hand(World& w) { return std::make_unique<OdeHand>(w); }

}  // namespace lam::sim
