#pragma once
// The hand's primitives in a recording (thesis 3.2.3.3): the joint trajectory segmented as the
// arm's is (k = 0.3), each segment a hand_grasp when the hand comes to touch something during
// it, a hand_release when it stops touching, else a hand_preshape. Touch is the tactile pads'
// force where the hand has pads, and the recorded grasp flag.

#include <string>
#include <vector>

#include <Eigen/Core>

#include "lam/learning/learned_primitive.hpp"
#include "lam/learning/learning_params.hpp"
#include "lam/learning/recording.hpp"
#include "lam/learning/segmentation.hpp"

namespace lam::learning {

/// A grasp type's posture on some robot (its declaration's `preshape = NAME(q = …)`).
struct GraspPosture {
  std::string name;
  Eigen::VectorXd q;  ///< rad (m for a sliding finger)
};

/// How near (root mean square over the joints) a posture must come to a grasp type's to be named
/// after it.
inline constexpr double kPostureTolerance = 0.35;

/// The primitives; a hand_preshape is named after the grasp type of `postures` (those with as
/// many joints as the recording's hand) its end posture is nearest, when one is that near.
std::vector<LearnedPrimitive> find_hand_primitives(const Recording& recording, const LearningParams& params = {},
                                                   const std::vector<GraspPosture>& postures = {},
                                                   SegmentationTrace* seen = nullptr);

}  // namespace lam::learning
