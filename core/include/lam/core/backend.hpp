#pragma once
// A backend is a world the robot acts in (docs/plugins.md): it owns the hardware (the arm and hand
// drivers) and the perception, and advances time; a simulated one also offers simulation-only
// control (faults, the true state). The ODE simulation is one; the kinematic backend for fast
// tests another; a real robot cell would be a third, with no simulation(). The engine and the
// primitives use only the hardware and the perception.

#include <optional>
#include <string>
#include <vector>

#include "lam/core/drivers.hpp"
#include "lam/core/object_class.hpp"
#include "lam/core/perception.hpp"
#include "lam/core/robot.hpp"
#include "lam/core/scene.hpp"
#include "lam/core/simulation_control.hpp"

namespace lam {

/// What a backend builds its world from.
struct WorldSpec {
  const Scene* scene = nullptr;
  const ClassLibrary* classes = nullptr;
  const RobotDecl* robot = nullptr;
  unsigned seed = 1;
};

class BOOST_SYMBOL_VISIBLE Backend : public Component {
 public:
  /// Builds the world; throws std::invalid_argument with a sentence when the scene cannot be
  /// built (an unknown shape, an object out of reach of the table, …).
  virtual void load(const WorldSpec& spec) = 0;
  /// Advances the world by dt seconds.
  virtual void step(double dt) = 0;
  virtual double time() const = 0;

  // Hardware and perception: all the engine and the primitives see.
  virtual ArmDriver& arm() = 0;
  virtual HandDriver& hand() = 0;
  virtual Perception& perception() = 0;

  /// The simulation-only control of a simulated world (faults, the true state); nullptr for a
  /// real cell, where a task's faults cannot be applied.
  virtual SimulationControl* simulation() { return nullptr; }
};

}  // namespace lam
