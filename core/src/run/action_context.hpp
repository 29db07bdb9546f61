#pragma once
// What the primitives of one invocation see while they run (lam/core/primitive_runtime.hpp): the
// robot's arm and hand, the bound objects as last pictured (at the start, or after a recovery:
// as in the thesis, an object moved meanwhile is missed until the error handling takes a new
// picture) and as they are this tick, the goal place, the robot's grasp types and what the hand
// holds.

#include <map>
#include <optional>
#include <string>
#include <vector>

#include "lam/core/action.hpp"
#include "lam/core/backend.hpp"
#include "lam/core/primitive_runtime.hpp"
#include "lam/core/sensor.hpp"
#include "lam/core/task.hpp"

namespace lam::run {

struct Bindings {
  const ActionDef& action;
  std::map<Role, std::string> objects;  ///< role → object, supports inferred
  const Invocation& invocation;
  const Scene& scene;
  const ClassLibrary& classes;
  const RobotDecl& robot;
};

class ActionContext : public PrimitiveContext {
 public:
  ActionContext(Bindings bindings, Backend& backend, const Sensor& grasped);

  /// A new picture to aim by (the action's first is also its start picture).
  void aim_by(std::vector<PerceivedObject> picture, bool first);
  /// Follows the grasp sensor once a tick (at simulated time `now`). grasped() turns on once the
  /// sensor has said so for kGraspSettle, and off at once: a finger knocked by the object as the
  /// hand comes down feels a stall for a few milliseconds, and that is no grasp.
  void sense(double now);
  static constexpr double kGraspSettle = 0.02;  ///< s
  /// This tick's picture; the hand's orientation as it took hold follows the grasp.
  void see(std::vector<PerceivedObject> picture);
  const std::vector<PerceivedObject>& aimed() const { return snapshot_; }
  const std::vector<PerceivedObject>& latest() const { return latest_; }
  const Bindings& bindings() const { return b_; }

  // PrimitiveContext
  ArmDriver& arm() override { return backend_.arm(); }
  HandDriver& hand() override { return backend_.hand(); }
  const PerceivedObject* object(Role role, bool at_start) const override;
  const PerceivedObject* seen(Role role) const override;
  std::vector<double> preshape(const std::string& name) const override { return b_.robot.preshape(name); }
  std::optional<Eigen::Vector3d> goal() const override;
  std::string default_preshape() const override;
  Role handled() const override { return b_.action.handled(); }
  bool grasped() const override { return grasp_held_; }
  bool grasp_felt() const override { return grasped_.read(backend_.arm(), backend_.hand()); }
  const RobotDecl* robot() const override { return &b_.robot; }
  std::string preshape_in_use() const override { return preshape_in_use_; }
  void use_preshape(const std::string& name, double deeper) override {
    preshape_in_use_ = name;
    preshape_deeper_ = deeper;
    fingers_lead_.reset();
  }
  double preshape_deeper() const override { return preshape_deeper_; }
  void lead_with(std::optional<Eigen::Vector3d> point) override { fingers_lead_ = point; }
  std::optional<Eigen::Vector3d> fingers_lead() const override { return fingers_lead_; }
  std::optional<Held> held() const override;
  std::optional<DeclaredFrame> declared_frame(Role role) const override;

 private:
  Bindings b_;
  Backend& backend_;
  const Sensor& grasped_;
  bool grasp_held_ = false;
  std::optional<double> stalled_since_;  ///< when the sensor last began to say "grasped"
  std::vector<PerceivedObject> snapshot_, initial_, latest_;  ///< as aimed at, at the start, this tick
  std::string preshape_in_use_;
  double preshape_deeper_ = 0.0;
  std::optional<Eigen::Vector3d> fingers_lead_;  ///< a striking hand's leading point, in its axes
  std::optional<Eigen::Quaterniond> grip_orientation_;  ///< the hand's, as it took hold of what it holds
};

}  // namespace lam::run
