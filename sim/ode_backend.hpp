#pragma once
// The ODE simulation (`--backend ode`, the default; docs/simulation.md): the robot
// from its URDF models (bodies at their links' inertial frames, hinges built at q = 0), the arm
// torque-controlled by the Cartesian impedance law with gravity compensation, the hand's joints
// driven by force-limited velocity motors, six tactile pads and a wrist force sensor from contact
// forces, objects from their classes on a static table, contacts with dContactApprox1 (Coulomb
// friction), a fixed 1 ms step. Grasps hold by an attachment made only when pads of two fingers
// press the object from opposing sides, and broken when they stop pressing or the load exceeds
// what friction at the pads could hold. Vision reports poses with seeded Gaussian noise.

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "lam/core/backend.hpp"

namespace lam::sim {

struct World;

class OdeBackend : public Backend, public SimulationControl {
 public:
  OdeBackend();
  ~OdeBackend() override;

  void load(const WorldSpec& spec) override;
  void step(double dt) override;
  double time() const override;
  ArmDriver& arm() override;
  HandDriver& hand() override;
  Perception& perception() override;
  SimulationControl* simulation() override { return this; }

  // SimulationControl
  std::vector<std::string> objects() const override;
  void apply_fault(const Call& operation) override;
  std::vector<ViewPose> view_poses() const override;
  ViewBody view_body(int id) const override;
  std::optional<std::string> divergence() const override;

  /// What an object rests on (or is in), from the contacts: what the perception reports.
  std::optional<std::string> support_of(const std::string& object) const;

  // For tests and benchmarks: the true state.
  static constexpr double kStep = 0.001;  ///< s, the fixed physics step
  std::optional<motion::Pose> object_pose(const std::string& name) const;
  /// The object held by an attachment, or empty.
  std::string attached() const;
  /// Contacts in the last step.
  std::size_t contacts() const;

 private:
  std::unique_ptr<World> world_;  ///< sim/world.hpp
};

}  // namespace lam::sim
