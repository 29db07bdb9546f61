#include "lam/learning/hand_primitives.hpp"

#include <algorithm>
#include <cmath>

#include "lam/learning/segmentation.hpp"

namespace lam::learning {

namespace {

/// A hand motion that starts this soon after a grasp or release ended is that grasp's fingers
/// still settling (closing on until every finger stalls), not a primitive of its own.
constexpr double kSettle = 0.3;  // s
/// A motion found by the speed threshold extends while the fingers are still this fraction as fast.
constexpr double kCreep = 0.2;

std::string nearest_grasp_type(const Eigen::VectorXd& q, const std::vector<GraspPosture>& postures) {
  std::string best;
  double closest = kPostureTolerance;
  for (const GraspPosture& p : postures) {
    if (p.q.size() != q.size() || q.size() == 0) continue;
    const double rms = std::sqrt((p.q - q).squaredNorm() / static_cast<double>(q.size()));
    if (rms < closest) {
      closest = rms;
      best = p.name;
    }
  }
  return best;
}

}  // namespace

std::vector<LearnedPrimitive> find_hand_primitives(const Recording& r, const LearningParams& params,
                                                   const std::vector<GraspPosture>& postures, SegmentationTrace* seen) {
  const std::size_t n = r.size();
  const Eigen::Index joints = r.hand_q.front().size();
  // Joints compare in one scale, the largest range any joint goes through (rad, or m for a
  // gripper's sliding fingers), so that a still joint's noise is not blown up.
  Eigen::VectorXd lo = r.hand_q.front(), hi = r.hand_q.front();
  for (const Eigen::VectorXd& q : r.hand_q) {
    lo = lo.cwiseMin(q);
    hi = hi.cwiseMax(q);
  }
  const double scale = joints > 0 ? (hi - lo).maxCoeff() : 0.0;
  if (scale <= 1e-6) return {};
  std::vector<Eigen::VectorXd> q(n);
  for (std::size_t i = 0; i < n; ++i) q[i] = r.hand_q[i] / scale;
  const std::vector<Eigen::VectorXd> filtered = low_pass(r.t, q, params.filter_window);
  const std::vector<Eigen::VectorXd> velocity = differentiate(r.t, filtered);
  std::vector<bool> moving(n), creeping(n);
  for (std::size_t i = 0; i < n; ++i) {
    moving[i] = velocity[i].norm() > params.hand_rate;
    creeping[i] = velocity[i].norm() > kCreep * params.hand_rate;
  }
  auto large = [&](const Segment& s) { return (filtered[s.end] - filtered[s.begin]).norm() >= params.small_hand; };

  // Touch: the grasp sensor where it ever fires in the recording, else the pads' force.
  const bool flag = std::any_of(r.grasped.begin(), r.grasped.end(), [](bool g) { return g; });
  std::vector<bool> touch(n);
  for (std::size_t i = 0; i < n; ++i) touch[i] = flag ? r.grasped[i] : r.tactile[i] > params.tactile_touch;

  std::vector<LearnedPrimitive> out;
  SegmentationTrace trace = segment(r.t, velocity, moving, creeping, params.hand_k, params.hand_rate, large);
  for (const Segment& part : trace.parts) {
    LearnedPrimitive p;
    p.t_start = r.t[part.begin];
    p.t_end = r.t[part.end];
    std::size_t first = part.begin;
    while (first < part.end && !moving[first]) ++first;
    p.t_onset = r.t[first];
    std::size_t window = part.end;
    while (window + 1 < n && r.t[window + 1] <= p.t_end + params.tactile_window) ++window;
    // Whether the hand held something as the motion began: a little before the motion found, too
    // (the sensor lets go as the fingers start to open, before they are fast enough to count).
    std::size_t start = part.begin;
    while (start > 0 && r.t[start - 1] >= p.t_start - params.tactile_lead) --start;
    const bool before = touch[start];
    bool on = false, off = false;
    for (std::size_t i = start + 1; i <= window; ++i) {
      on = on || (!touch[i - 1] && touch[i]);
      off = off || (touch[i - 1] && !touch[i]);
    }
    // Fingers that move while they hold on all along give under the load they carry (a cup
    // swinging as the arm moves): a holding hand makes no preshape.
    if (before && !on && !off) continue;
    p.type = !before && on ? PrimitiveType::hand_grasp
             : before && off ? PrimitiveType::hand_release
                             : PrimitiveType::hand_preshape;
    if (!out.empty() && p.type == PrimitiveType::hand_preshape && out.back().type != PrimitiveType::hand_preshape &&
        p.t_start - out.back().t_end <= kSettle) {
      out.back().t_end = p.t_end;
      continue;
    }
    if (p.type == PrimitiveType::hand_preshape) p.shape = nearest_grasp_type(r.hand_q[part.end], postures);
    out.push_back(p);
  }
  if (seen) *seen = std::move(trace);
  return out;
}

}  // namespace lam::learning
