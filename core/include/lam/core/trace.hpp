#pragma once
// The trace of a run (docs/output.md, trace.csv): one row per sampled tick, the columns in the
// contract's order; objects and relations that appear later (cut pieces) get their columns too.

#include <map>
#include <optional>
#include <ostream>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "lam/core/body_view.hpp"
#include "lam/core/motion/cartesian_dmp.hpp"
#include "lam/core/rel.hpp"

namespace lam {

struct TraceSample {
  double t = 0.0;
  int action = 0;  ///< 0: outside actions
  int column = 0;
  std::string primitive;
  std::string primitive_target;  ///< the running primitive's `target` (arm_move's role, free, goal)
  int primitive_number = 0;      ///< which primitive of the action it is (1-based, retries counted); 0: none
  motion::Pose ee;
  std::optional<Eigen::Vector3d> goal;
  std::vector<double> hand_q, tactile;
  bool grasped = false;
  Eigen::Vector3d force = Eigen::Vector3d::Zero();
  bool contact_z = false;
  struct Object {
    Eigen::Vector3d position;
    double yaw = 0.0;
    std::optional<double> top;  ///< the height of its top face, as perceived (`top_NAME`)
  };
  std::map<std::string, Object> objects;  ///< perceived
  std::map<std::pair<std::string, std::string>, Rel> relations;  ///< by object pair, "hand" for the hand
  /// Where every body truly is, in a simulated world (replay.html); empty on a real cell.
  std::vector<ViewPose> bodies;
};

/// The name of the robot's hand in relations, traces and reports.
inline constexpr const char* kHand = "hand";

/// How a sample keys the relation of two objects: ("hand", object) for the hand, else the sorted pair.
std::pair<std::string, std::string> relation_key(const std::string& a, const std::string& b);

class Trace {
 public:
  void add(TraceSample sample) { samples_.push_back(std::move(sample)); }
  const std::vector<TraceSample>& samples() const { return samples_; }
  /// The shapes of the bodies the samples place, by id: each recorded once, when first seen.
  void describe(int id, ViewBody body) { bodies_.emplace(id, std::move(body)); }
  bool described(int id) const { return bodies_.count(id) > 0; }
  const std::map<int, ViewBody>& bodies() const { return bodies_; }
  /// Which columns write_csv writes: all of trace.csv, or the sensors' alone — a recording
  /// (docs/learning.md), without the engine's action, column, primitive and goal columns.
  enum class Columns { all, sensors };
  /// Writes trace.csv: header row, then one row per sample; '.' decimals.
  void write_csv(std::ostream& out, Columns columns = Columns::all) const;

 private:
  std::vector<TraceSample> samples_;
  std::map<int, ViewBody> bodies_;
};

}  // namespace lam
