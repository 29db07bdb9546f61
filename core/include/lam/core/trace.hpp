#pragma once
// The trace of a run (docs/output.md, trace.csv): one row per sampled tick, the columns in the
// contract's order; objects and relations that appear later (cut pieces) get their columns too.

#include <map>
#include <optional>
#include <ostream>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "lam/core/motion/cartesian_dmp.hpp"
#include "lam/core/rel.hpp"

namespace lam {

struct TraceSample {
  double t = 0.0;
  int action = 0;  ///< 0: outside actions
  int column = 0;
  std::string primitive;
  motion::Pose ee;
  std::optional<Eigen::Vector3d> goal;
  std::vector<double> hand_q, tactile;
  bool grasped = false;
  Eigen::Vector3d force = Eigen::Vector3d::Zero();
  bool contact_z = false;
  struct Object {
    Eigen::Vector3d position;
    double yaw = 0.0;
  };
  std::map<std::string, Object> objects;  ///< perceived
  std::map<std::pair<std::string, std::string>, Rel> relations;  ///< by object pair, "hand" for the hand
};

class Trace {
 public:
  void add(TraceSample sample) { samples_.push_back(std::move(sample)); }
  const std::vector<TraceSample>& samples() const { return samples_; }
  /// Writes trace.csv: header row, then one row per sample; '.' decimals.
  void write_csv(std::ostream& out) const;

 private:
  std::vector<TraceSample> samples_;
};

}  // namespace lam
