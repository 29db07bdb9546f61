#include "lam/learning/segmentation.hpp"

#include <algorithm>
#include <cmath>

namespace lam::learning {

std::vector<Eigen::VectorXd> low_pass(const std::vector<double>& t, const std::vector<Eigen::VectorXd>& x,
                                      double window) {
  const std::size_t n = x.size();
  std::vector<Eigen::VectorXd> out(n);
  if (n == 0) return out;
  // A window of whole samples, as many on either side (near the ends, fewer on both): one that
  // counted samples by time would take one more on one side now and then, and shift the average
  // by half a sample — at 15 cm/s and 100 Hz, a quarter of the speed after differentiating.
  std::vector<double> steps;
  for (std::size_t i = 1; i < n; ++i) steps.push_back(t[i] - t[i - 1]);
  std::nth_element(steps.begin(), steps.begin() + static_cast<std::ptrdiff_t>(steps.size() / 2), steps.end());
  const double dt = steps.empty() ? 1.0 : steps[steps.size() / 2];
  const auto half = static_cast<std::size_t>(std::lround(window / 2 / std::max(dt, 1e-9)));
  std::vector<Eigen::VectorXd> sum(n + 1, Eigen::VectorXd::Zero(x.front().size()));  // prefix sums
  for (std::size_t i = 0; i < n; ++i) sum[i + 1] = sum[i] + x[i];
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t k = std::min({half, i, n - 1 - i});
    out[i] = (sum[i + k + 1] - sum[i - k]) / static_cast<double>(2 * k + 1);
  }
  return out;
}

std::vector<Eigen::VectorXd> differentiate(const std::vector<double>& t, const std::vector<Eigen::VectorXd>& x) {
  std::vector<Eigen::VectorXd> v(x.size());
  if (x.size() < 2) {
    for (auto& e : v) e = Eigen::VectorXd::Zero(x.empty() ? 0 : x.front().size());
    return v;
  }
  for (std::size_t i = 0; i < x.size(); ++i) {
    const std::size_t a = i == 0 ? 0 : i - 1, b = i + 1 == x.size() ? i : i + 1;
    v[i] = (x[b] - x[a]) / (t[b] - t[a]);
  }
  return v;
}

std::vector<Segment> moving_segments(const std::vector<bool>& moving) {
  std::vector<Segment> out;
  for (std::size_t i = 0; i < moving.size(); ++i) {
    if (!moving[i]) continue;
    const std::size_t begin = i;
    while (i + 1 < moving.size() && moving[i + 1]) ++i;
    out.push_back({begin, i});
  }
  return out;
}

std::vector<Segment> widen(const std::vector<Segment>& segments, const std::vector<bool>& creeping) {
  std::vector<Segment> out = segments;
  for (std::size_t k = 0; k < out.size(); ++k) {
    const std::size_t floor = k == 0 ? 0 : out[k - 1].end + 1;
    const std::size_t ceiling = k + 1 == out.size() ? creeping.size() - 1 : out[k + 1].begin - 1;
    while (out[k].begin > floor && creeping[out[k].begin - 1]) --out[k].begin;
    while (out[k].end < ceiling && creeping[out[k].end + 1]) ++out[k].end;
  }
  return out;
}

std::vector<Segment> split_by_direction(const std::vector<Eigen::VectorXd>& velocity, Segment segment, double k,
                                        double min_speed) {
  std::vector<Segment> out;
  Segment current{segment.begin, segment.begin};
  Eigen::VectorXd sum = Eigen::VectorXd::Zero(velocity[segment.begin].size());  // of the directed samples
  for (std::size_t i = segment.begin; i <= segment.end; ++i) {
    const Eigen::VectorXd& v = velocity[i];
    const double speed = v.norm();
    if (speed >= min_speed && sum.norm() > 0.0) {
      const double cos_theta = v.dot(sum) / (speed * sum.norm());  // eq. 3.1 (the average's norm cancels)
      if (cos_theta < k) {                                          // eq. 3.2
        current.end = i - 1;
        out.push_back(current);
        current = {i, i};
        sum.setZero();
      }
    }
    if (speed >= min_speed) sum += v;
    current.end = i;
  }
  out.push_back(current);
  return out;
}

SegmentationTrace segment(const std::vector<double>& t, const std::vector<Eigen::VectorXd>& velocity,
                          const std::vector<bool>& moving, const std::vector<bool>& creeping, double k,
                          double min_speed, const std::function<bool(const Segment&)>& large) {
  SegmentationTrace trace;
  trace.t = t;
  trace.threshold = min_speed;
  for (const Eigen::VectorXd& v : velocity) trace.speed.push_back(v.norm());
  trace.motions = keep_if(widen(moving_segments(moving), creeping), large);
  for (const Segment& motion : trace.motions)
    for (const Segment& part : keep_if(split_by_direction(velocity, motion, k, min_speed), large))
      trace.parts.push_back(part);
  return trace;
}

std::vector<Segment> keep_if(const std::vector<Segment>& segments, const std::function<bool(const Segment&)>& keep) {
  std::vector<Segment> out;
  std::copy_if(segments.begin(), segments.end(), std::back_inserter(out), keep);
  return out;
}

}  // namespace lam::learning
