#pragma once
// A backend is a world the robot acts in (DESIGN §5): it owns the arm and hand drivers and the
// perception, advances time, and applies the fault operations of a task. The ODE simulation is
// one; the kinematic backend for fast tests another; a real robot cell would be a third.

#include <optional>
#include <string>
#include <vector>

#include "lam/core/drivers.hpp"
#include "lam/core/object_class.hpp"
#include "lam/core/perception.hpp"
#include "lam/core/robot.hpp"
#include "lam/core/scene.hpp"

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

  virtual ArmDriver& arm() = 0;
  virtual HandDriver& hand() = 0;
  virtual Perception& perception() = 0;

  /// The objects that exist now (a removed object does not; cut pieces appear).
  virtual std::vector<std::string> objects() const = 0;
  /// What an object rests on, if anything (for inferring support roles).
  virtual std::optional<std::string> support_of(const std::string& object) const = 0;
  /// move(OBJECT, by = V), move(OBJECT, to = V), remove(OBJECT), snatch() (DESIGN §7.1).
  virtual void apply_fault(const Call& operation) = 0;
};

}  // namespace lam
