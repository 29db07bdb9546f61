#include "lam/learning/arm_primitives.hpp"

#include <algorithm>
#include <cmath>
#include <optional>

#include <Eigen/Geometry>

#include "lam/learning/segmentation.hpp"
#include "lam/learning/target_measures.hpp"

namespace lam::learning {

namespace {

/// The cut that goes back and forth: half strokes this many or more, each this short, a gap
/// this short between them, each turned at least this much (cos) from the one before.
constexpr std::size_t kPeriodicStrokes = 4;
constexpr double kStrokeDuration = 1.5;   // s
constexpr double kStrokeGap = 0.3;        // s
constexpr double kReversal = -0.5;        // cos between successive strokes
/// A motion found by the speed threshold extends while the hand is still this fraction as fast.
constexpr double kCreep = 0.2;

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n == 0 ? 0.0 : n % 2 ? v[n / 2] : (v[n / 2 - 1] + v[n / 2]) / 2;
}

struct Stroke {
  Segment segment;
  Eigen::Vector3d from, to;
  double rotation = 0.0;
  Eigen::Vector3d displacement() const { return to - from; }
};

Eigen::Vector3d vec3(const Eigen::VectorXd& v) { return {v[0], v[1], v[2]}; }

std::optional<Eigen::Vector3d> position_at(const ObjectTrack& o, std::size_t i) {
  if (!o.pose[i]) return std::nullopt;
  return o.pose[i]->head<3>();
}

std::optional<Eigen::Vector3d> first_seen(const ObjectTrack& o) {
  for (const auto& p : o.pose)
    if (p) return p->head<3>();
  return std::nullopt;
}

/// The target whose object the hand carries through the stroke: it touches the hand at the start
/// and half way (at the end the hand may already be letting go) and moves along with it.
const TargetObject* carried(const Recording& r, const std::vector<TargetObject>& targets, const Stroke& s) {
  const std::size_t middle = (s.segment.begin + s.segment.end) / 2;
  for (const TargetObject& target : targets) {
    const RelationTrack* rel = r.relation("hand", target.track->name);
    if (!rel || rel->values[s.segment.begin] != Rel::T || rel->values[middle] != Rel::T) continue;
    const auto a = position_at(*target.track, s.segment.begin), b = position_at(*target.track, s.segment.end);
    if (a && b && (*b - *a).norm() >= 0.5 * s.displacement().norm()) return &target;
  }
  return nullptr;
}

LearnedPrimitive arm_move(const Recording& r, const std::vector<TargetObject>& targets, const Stroke& s,
                          const LearningParams& params) {
  LearnedPrimitive p;
  p.type = PrimitiveType::arm_move;
  p.t_start = r.t[s.segment.begin];
  p.t_end = r.t[s.segment.end];
  // What the hand carries (held, or pushed along) is a target only where it was at the start.
  const TargetObject* held = carried(r, targets, s);
  const Eigen::Vector3d start = s.from, end = s.to;
  std::vector<Eigen::Vector3d> places;
  std::vector<const TargetObject*> which;
  for (const TargetObject& target : targets) {
    // What the hand carries is a target only where it was at the start: the hand takes it back
    // (or lifts it from there).
    const std::optional<Eigen::Vector3d> at =
        &target == held ? first_seen(*target.track) : position_at(*target.track, s.segment.begin);
    if (!at) continue;
    places.push_back(*at);
    which.push_back(&target);
  }
  const TargetMeasures m = target_measures(start, end, places);
  for (const TargetObject* t : which) p.candidates.push_back(t->role);
  p.measures = m;
  if (m.best < 0 || m.combined[static_cast<std::size_t>(m.best)] > params.free_measure) {
    p.target = "free";
    return p;
  }
  const auto best = static_cast<std::size_t>(m.best);
  p.target = which[best]->role;
  p.initial = which[best] == held;
  p.offset = end - places[best];  // the manipulator's pose to the target (thesis 3.2.3.2)
  return p;
}

LearnedPrimitive arm_rotate(const Recording& r, const Stroke& s) {
  LearnedPrimitive p;
  p.type = PrimitiveType::arm_rotate;
  p.t_start = r.t[s.segment.begin];
  p.t_end = r.t[s.segment.end];
  const Eigen::AngleAxisd turn(r.ee[s.segment.end].orientation * r.ee[s.segment.begin].orientation.inverse());
  p.axis = turn.axis();
  p.angle = turn.angle();
  return p;
}

LearnedPrimitive periodic(const Recording& r, const std::vector<Stroke>& strokes) {
  LearnedPrimitive p;
  p.type = PrimitiveType::arm_move_periodic;
  p.t_start = r.t[strokes.front().segment.begin];
  p.t_end = r.t[strokes.back().segment.end];
  std::vector<double> lengths, half_periods;
  for (std::size_t i = 0; i < strokes.size(); ++i) {
    lengths.push_back(strokes[i].displacement().norm());
    if (i > 0) {
      auto mid = [&](const Stroke& s) { return (r.t[s.segment.begin] + r.t[s.segment.end]) / 2; };
      half_periods.push_back(mid(strokes[i]) - mid(strokes[i - 1]));
    }
  }
  // x(t) = x(0) + a sin(ωt) (eq. 2.10): a half stroke goes 2|a| in half a period; the first one
  // leaves along a.
  p.amplitude = strokes.front().displacement().normalized() * median(lengths) / 2;
  p.omega = M_PI / median(half_periods);
  return p;
}

/// A press the hand keeps up through a stroke (thesis eqs. 2.13–2.14): touching an object, the
/// wrist feels an upward force over `threshold` for most of the stroke. The force it
/// exerted is the opposite of the median it felt.
std::optional<LearnedPrimitive> pressing(const Recording& r, const std::vector<TargetObject>& targets, const Stroke& s,
                                         double threshold) {
  const std::size_t middle = (s.segment.begin + s.segment.end) / 2;
  const bool touching = std::any_of(targets.begin(), targets.end(), [&](const TargetObject& t) {
    const RelationTrack* rel = r.relation("hand", t.track->name);
    return rel && rel->values[middle] == Rel::T;
  });
  if (!touching) return std::nullopt;
  std::vector<double> fx, fy, fz;
  for (std::size_t i = s.segment.begin; i <= s.segment.end; ++i) {
    fx.push_back(r.force[i].x());
    fy.push_back(r.force[i].y());
    fz.push_back(r.force[i].z());
  }
  const Eigen::Vector3d felt(median(fx), median(fy), median(fz));
  if (felt.z() < threshold) return std::nullopt;  // pressing down: the table pushes back up
  LearnedPrimitive p;
  p.type = PrimitiveType::arm_exert;
  p.force = Eigen::Vector3d(0, 0, -felt.z());
  p.t_start = r.t[s.segment.begin];
  p.t_end = r.t[s.segment.end];
  return p;
}

bool reverses(const Recording& r, const Stroke& a, const Stroke& b) {
  const double cos = a.displacement().normalized().dot(b.displacement().normalized());
  return cos < kReversal && r.t[b.segment.begin] - r.t[a.segment.end] <= kStrokeGap &&
         r.t[a.segment.end] - r.t[a.segment.begin] <= kStrokeDuration &&
         r.t[b.segment.end] - r.t[b.segment.begin] <= kStrokeDuration;
}

}  // namespace

std::vector<LearnedPrimitive> find_arm_primitives(const Recording& r, const std::vector<TargetObject>& targets,
                                                  const LearningParams& params, SegmentationTrace* seen) {
  const std::size_t n = r.size();
  std::vector<Eigen::VectorXd> positions(n), rate(n);
  for (std::size_t i = 0; i < n; ++i) positions[i] = r.ee[i].position;
  const std::vector<Eigen::VectorXd> filtered = low_pass(r.t, positions, params.filter_window);
  const std::vector<Eigen::VectorXd> velocity = differentiate(r.t, filtered);
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t a = i == 0 ? 0 : i - 1, b = i + 1 == n ? i : i + 1;
    rate[i] = Eigen::VectorXd::Constant(1, r.ee[a].orientation.angularDistance(r.ee[b].orientation) / (r.t[b] - r.t[a]));
  }
  rate = low_pass(r.t, rate, params.filter_window);
  std::vector<bool> moving(n), creeping(n);
  for (std::size_t i = 0; i < n; ++i) {
    moving[i] = velocity[i].norm() > params.arm_speed || rate[i][0] > params.arm_turn_rate;
    creeping[i] = velocity[i].norm() > kCreep * params.arm_speed || rate[i][0] > kCreep * params.arm_turn_rate;
  }

  auto stroke = [&](Segment s) {
    return Stroke{s, vec3(filtered[s.begin]), vec3(filtered[s.end]),
                  r.ee[s.begin].orientation.angularDistance(r.ee[s.end].orientation)};
  };
  // Small is by the way gone, not from where to where: back and forth in one go is large.
  auto large = [&](const Segment& s) {
    double path = 0.0, turned = 0.0;
    for (std::size_t i = s.begin; i < s.end; ++i) {
      path += (filtered[i + 1] - filtered[i]).norm();
      turned += r.ee[i].orientation.angularDistance(r.ee[i + 1].orientation);
    }
    return path >= params.small_translation || turned >= params.small_rotation;
  };
  SegmentationTrace trace = segment(r.t, velocity, moving, creeping, params.arm_k, params.arm_speed, large);
  std::vector<Stroke> strokes;
  for (const Segment& part : trace.parts) strokes.push_back(stroke(part));
  if (seen) *seen = std::move(trace);

  std::vector<LearnedPrimitive> out;
  auto onset = [&](const Segment& s) {
    std::size_t i = s.begin;
    while (i < s.end && !moving[i]) ++i;
    return r.t[i];
  };
  for (std::size_t i = 0; i < strokes.size();) {
    std::size_t j = i;
    while (j + 1 < strokes.size() && reverses(r, strokes[j], strokes[j + 1])) ++j;
    if (j - i + 1 >= kPeriodicStrokes) {
      out.push_back(periodic(r, {strokes.begin() + static_cast<std::ptrdiff_t>(i),
                                 strokes.begin() + static_cast<std::ptrdiff_t>(j) + 1}));
      out.back().t_onset = onset(strokes[i].segment);
      i = j + 1;
      continue;
    }
    const Stroke& s = strokes[i];
    if (s.displacement().norm() < params.rotate_translation && s.rotation > params.rotate_angle)
      out.push_back(arm_rotate(r, s));
    else {
      if (auto press = pressing(r, targets, s, params.press_force)) {
        press->t_onset = onset(s.segment);
        out.push_back(*press);
      }
      out.push_back(arm_move(r, targets, s, params));
    }
    out.back().t_onset = onset(s.segment);
    out.back().displacement = s.displacement();
    ++i;
  }
  return out;
}

}  // namespace lam::learning
