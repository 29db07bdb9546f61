#pragma once
// How a hand closes and opens, for any hand: each joint moves at a relative speed that its grasp
// type's preshape declares (`close = (…)`, docs/robots.md), and the joint that moves fastest
// leads: how far it has gone says how far the hand has closed or opened.

#include <cstddef>
#include <vector>

#include "lam/core/drivers.hpp"

namespace lam {

/// The index of the joint that leads a closing (the first of those with the largest relative
/// speed), or -1 when no joint moves.
int leading_joint(const std::vector<double>& closing);

/// How far a released hand's leading joint opens before it has let go of what it held (0.3 rad
/// for a finger that turns, 1 cm for one that slides).
double release_travel(HandJoint::Kind kind);

/// Whether a joint moving at `speed` has reached the end of its range.
bool at_limit(const HandJoint& joint, double position, double speed);

}  // namespace lam
