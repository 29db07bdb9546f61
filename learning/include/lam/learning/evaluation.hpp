#pragma once
// How well the primitives of a recording were found (thesis 3.4.1, Figure 3.24): against the
// ground truth of the primitives that were really performed, accuracy is the share of the true
// primitives found (1 − false negatives) and precision the share of the found ones that are true
// (1 − false positives). A found primitive is true when one of the truth's of the same kind
// (type, and target for arm_move) in the same SEC column is not yet matched.

#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "lam/core/trace.hpp"
#include "lam/learning/demonstration.hpp"
#include "lam/learning/learned_primitive.hpp"

namespace lam::learning {

struct TruePrimitive {
  std::string kind;  ///< as LearnedPrimitive::kind(): "arm_move(main)", "hand_grasp"
  int column = 0;
  double t_start = 0.0, t_end = 0.0;
};

struct Evaluation {
  int truth = 0, found = 0, correct = 0;
  double accuracy() const { return truth ? static_cast<double>(correct) / truth : 1.0; }
  double precision() const { return found ? static_cast<double>(correct) / found : 1.0; }
};

/// With `roles`, a motion's target is the object its role names: two roles of one object (pick
/// and place's primary and secondary, both the table) are one target.
Evaluation evaluate(const std::vector<TruePrimitive>& truth, const std::vector<LearnedPrimitive>& found,
                    const RoleBinding* roles = nullptr);

/// Reads truth.json: {"primitives": [{"type": "arm_move", "target": "main", "column": 1,
/// "t_start": 0.0, "t_end": 1.2}, …]} (`lamrun demonstrate` writes it). Throws
/// std::runtime_error naming the file and the entry that is wrong.
std::vector<TruePrimitive> read_truth(const std::filesystem::path& path);

/// The primitives a run really executed, from its trace.csv's engine columns (action, column,
/// primitive) — the ground truth when a run's own trace is learned from. An arm_move(goal) is
/// arm_move(secondary): the goal is a place on the secondary object; an arm_move that only turned
/// the hand (under 5 cm, over 15°: thesis 3.2.3.2) is an arm_rotate.
std::vector<TruePrimitive> truth_from_trace(const std::filesystem::path& trace);
/// The same from a run's samples in memory.
std::vector<TruePrimitive> truth_of(const Trace& trace);

/// Writes truth.json in read_truth's layout; `about` (who demonstrated, the seed) are added as
/// top-level strings. Throws std::runtime_error when the file cannot be written.
void write_truth(const std::filesystem::path& path, const std::vector<TruePrimitive>& truth,
                 const std::map<std::string, std::string>& about = {});

}  // namespace lam::learning
