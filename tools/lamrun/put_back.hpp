#pragma once
// Putting back what the hand still holds when a step of a plan failed (lamrun plan --run,
// docs/planning.md): the object goes down where the step took it from, and the hand lets go and
// returns to the robot's start, so that the next plan begins, as every action does, with the
// hand free. It is an action of lam's own, written here and not in the library: it starts with
// the hand holding main, which thesis 2.1.1's constraint 3 rules out for the library's actions,
// and it is no planning operator.

#include "lam/core/action.hpp"

namespace lam::tools {

/// put_back(main, secondary, goal = (x, y, z)): main, held, goes down onto the secondary with its
/// centre to the goal (3 columns: held and free, held and set down, let go).
ActionDef put_back_action();

}  // namespace lam::tools
