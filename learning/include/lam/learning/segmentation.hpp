#pragma once
// Segmentation of recorded trajectories (thesis 3.2.3.1): low-pass filter, differentiate, cut
// where the trajectory moves (a velocity threshold), drop the small motions, then cut each motion
// again where its direction turns away from the segment's average (eqs. 3.1–3.2).

#include <cstddef>
#include <functional>
#include <vector>

#include <Eigen/Core>

namespace lam::learning {

/// Samples [begin, end] of a trajectory, both included.
struct Segment {
  std::size_t begin = 0;
  std::size_t end = 0;
  bool operator==(const Segment&) const = default;
};

/// What a segmentation saw, for its plot (Figures 3.10–3.14): the filtered speed per sample, the
/// threshold it was compared with, the motions it found (small ones dropped) and their parts.
struct SegmentationTrace {
  std::vector<double> t;
  std::vector<double> speed;
  double threshold = 0.0;
  std::vector<Segment> motions, parts;
};

/// A zero-phase moving average over `window` seconds (centred on each sample with as many samples
/// either side; narrower at the ends): it removes sensor noise and a demonstrator's tremor
/// (8–12 Hz, a period of about 0.1 s) before the trajectory is differentiated.
std::vector<Eigen::VectorXd> low_pass(const std::vector<double>& t, const std::vector<Eigen::VectorXd>& x,
                                      double window);

/// The derivative of x by central differences (one-sided at the ends).
std::vector<Eigen::VectorXd> differentiate(const std::vector<double>& t, const std::vector<Eigen::VectorXd>& x);

/// The runs of samples where `moving` holds, as segments.
std::vector<Segment> moving_segments(const std::vector<bool>& moving);

/// Each segment widened over the samples around it where `creeping` holds (a lower threshold
/// than the one that found it), up to its neighbours: a motion's slow start and end belong to it,
/// so that its translation and rotation are measured whole.
std::vector<Segment> widen(const std::vector<Segment>& segments, const std::vector<bool>& creeping);

/// Eqs. 3.1–3.2: within `segment`, a new sub-segment starts where cos θ(t) between the velocity
/// v(t) and the current sub-segment's average velocity falls below k. Samples slower than
/// `min_speed` have no direction; they stay in the current sub-segment and do not change its
/// average.
std::vector<Segment> split_by_direction(const std::vector<Eigen::VectorXd>& velocity, Segment segment, double k,
                                        double min_speed);

/// The thesis's two steps in one: the motions where `moving` holds, widened while `creeping`,
/// those not `large` dropped; each cut where its direction turns (eq. 3.2 with k, samples slower
/// than `min_speed` undirected), the parts not `large` dropped. The trace holds the speed, the
/// motions and the parts; `min_speed` is its threshold.
SegmentationTrace segment(const std::vector<double>& t, const std::vector<Eigen::VectorXd>& velocity,
                          const std::vector<bool>& moving, const std::vector<bool>& creeping, double k,
                          double min_speed, const std::function<bool(const Segment&)>& large);

/// The segments for which `keep` holds (the small, noisy motions removed).
std::vector<Segment> keep_if(const std::vector<Segment>& segments, const std::function<bool(const Segment&)>& keep);

}  // namespace lam::learning
