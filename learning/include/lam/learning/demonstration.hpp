#pragma once
// One recording analysed (thesis 3.2): its objects' roles from the relation changes alone
// (3.2.2), its SEC (2.1.1.2) with the time each column starts, and the arm and hand primitives
// found in its trajectories (3.2.3), each assigned to the SEC column it starts in.

#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "lam/core/action.hpp"
#include "lam/core/role.hpp"
#include "lam/core/sec.hpp"
#include "lam/learning/hand_primitives.hpp"
#include "lam/learning/learned_primitive.hpp"
#include "lam/learning/learning_params.hpp"
#include "lam/learning/recording.hpp"

namespace lam::learning {

/// The object names of the roles found, and how each is written in an action's `roles` line.
struct RoleBinding {
  std::map<Role, std::string> objects;  ///< every role found, supports included
  /// The roles that name distinct objects, in role order; the others are aliases of these.
  std::vector<Role> principal;
  /// The principal role that names the same object as `role` (itself when it is principal).
  Role principal_of(Role role) const;
};

struct Demonstration {
  std::filesystem::path path;
  RoleBinding roles;
  std::vector<std::string> role_notes;   ///< why each role was chosen (thesis 3.2.2)
  SecMatrix sec;                         ///< rows by principal role pairs
  std::vector<double> column_start;      ///< when each SEC column begins (s)
  std::vector<RowRules> rules;           ///< the detection rules its changes show (detection_rules.hpp)
  std::vector<LearnedPrimitive> primitives;  ///< arm and hand, by start time, columns assigned
  double duration = 0.0;                 ///< s, of the recording
  SegmentationTrace arm_segmentation, hand_segmentation;  ///< what the segmentations saw (plots)
};

/// Analyses one recording. Throws RecordingError (naming the file) when no relation changes,
/// or no manipulator and main object can be told from the relations.
/// `postures` name the preshapes found (find_hand_primitives).
Demonstration analyse(const Recording& recording, const LearningParams& params = {},
                      const std::vector<GraspPosture>& postures = {});

/// Removes relation flickers shorter than `min_duration` seconds: such a run takes the value of
/// the run before it (a run at the start, of the run after it).
std::vector<Rel> debounce(const std::vector<double>& t, const std::vector<Rel>& values, double min_duration);

}  // namespace lam::learning
