#pragma once
// What only a simulated world offers beyond the hardware and perception a real robot cell has:
// the fault operations of a task (thesis chapter 4's disturbances) and the true state, for the
// fault scheduler, the replay, tests and benchmarks. The engine and the primitives never use it.

#include <optional>
#include <string>
#include <vector>

#include "lam/core/body_view.hpp"
#include "lam/core/plugin.hpp"
#include "lam/core/value.hpp"

namespace lam {

class BOOST_SYMBOL_VISIBLE SimulationControl {
 public:
  virtual ~SimulationControl() = default;
  /// move(OBJECT, by = V), move(OBJECT, to = V), remove(OBJECT), snatch() (docs/dsl.md, faults);
  /// throws std::invalid_argument with a sentence when the operation names no such object.
  virtual void apply_fault(const Call& operation) = 0;
  /// The objects that truly exist now (a removed object does not; cut pieces appear).
  virtual std::vector<std::string> objects() const = 0;
  /// Every body there is now (robot links, objects, drops, the table) and where: what the
  /// replay draws. A body's id stays the same for the run.
  virtual std::vector<ViewPose> view_poses() const = 0;
  /// The shapes of a body view_poses() reported.
  virtual ViewBody view_body(int id) const = 0;
  /// Once the simulated physics has broken down (a body flung faster than anything on a table
  /// moves: the solver blew up), a sentence saying when and which body; the run ends there, since
  /// nothing after it is physics. A world that cannot diverge never says so.
  virtual std::optional<std::string> divergence() const { return std::nullopt; }
};

}  // namespace lam
