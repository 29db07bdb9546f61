#pragma once
// The arm's primitives in a recording (thesis 3.2.3.1–3.2.3.2): the end effector's trajectory
// segmented, each segment told to be arm_rotate (it turns in place), part of an
// arm_move_periodic (it goes back and forth), or arm_move towards the object the measures of
// eqs. 3.3–3.9 pick, with its offset from that object.

#include <string>
#include <vector>

#include "lam/learning/learned_primitive.hpp"
#include "lam/learning/learning_params.hpp"
#include "lam/learning/recording.hpp"
#include "lam/learning/segmentation.hpp"

namespace lam::learning {

/// An object an arm_move may go for: a role's object (the manipulator excluded).
struct TargetObject {
  std::string role;
  const ObjectTrack* track = nullptr;
};

/// `seen`, when given, gets what the segmentation saw (its plot).
std::vector<LearnedPrimitive> find_arm_primitives(const Recording& recording, const std::vector<TargetObject>& targets,
                                                  const LearningParams& params = {}, SegmentationTrace* seen = nullptr);

}  // namespace lam::learning
