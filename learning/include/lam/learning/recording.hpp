#pragma once
// A recorded demonstration (docs/learning.md): a CSV in trace.csv's layout, of which the learner
// reads only what a sensor gives — time, the end effector's pose, the hand's joints, tactile
// pads, the grasp flag, the wrist force, the objects' perceived poses and their touching
// relations, and (where recorded) the heights of their tops. The engine's own columns (action, column, primitive, goal_*) are ignored, so a run's
// trace.csv and a human demonstration are read alike (thesis 3.1).

#include <filesystem>
#include <istream>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "lam/core/motion/cartesian_dmp.hpp"
#include "lam/core/rel.hpp"

namespace lam::learning {

/// A recording that cannot be learned from; what() is "PATH: what is wrong".
class RecordingError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct ObjectTrack {
  std::string name;
  /// Per sample: the perceived centre and heading, or nothing while the object is not seen.
  std::vector<std::optional<Eigen::Vector4d>> pose;  ///< x, y, z, yaw
  /// Per sample: the height of its top face (`top_NAME`); empty when the recording has no such
  /// column (a bag's objects have one, from their sizes).
  std::vector<std::optional<double>> top;
};

struct RelationTrack {
  std::string a, b;              ///< "hand" names the robot's hand
  std::vector<Rel> values;       ///< per sample; A where the cell is empty
};

struct Recording {
  std::filesystem::path path;
  std::vector<double> t;
  std::vector<motion::Pose> ee;
  std::vector<Eigen::VectorXd> hand_q;   ///< per sample, every hand joint (rad or m)
  std::vector<double> tactile;           ///< per sample, the sum over the pads (N); 0 without pads
  std::vector<bool> grasped;
  std::vector<Eigen::Vector3d> force;
  std::vector<bool> contact_z;           ///< the wrist force's contact flag; false where not recorded
  std::vector<ObjectTrack> objects;
  std::vector<RelationTrack> relations;

  std::size_t size() const { return t.size(); }
  const ObjectTrack* object(const std::string& name) const;
  /// The relation of two objects (either order), or nullptr.
  const RelationTrack* relation(const std::string& a, const std::string& b) const;
};

/// Reads a recording: a CSV file, or a run directory holding trace.csv. Throws RecordingError
/// when a column the learner needs is missing, a cell is not a number, the file has fewer than
/// two samples, time goes back, or no relation is recorded. Of two samples with the same time
/// the first is kept.
Recording read_recording(const std::filesystem::path& path);
/// The same from a stream; `name` is what messages call it.
Recording read_recording(std::istream& in, const std::string& name);

/// The cells of one line of trace.csv's layout (no quoting: no cell holds a comma).
std::vector<std::string_view> split_csv(std::string_view line);

}  // namespace lam::learning
