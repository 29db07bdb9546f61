#include "lam/learning/arm_primitives.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>

#include <Eigen/Geometry>
#include <Eigen/QR>

#include "lam/learning/segmentation.hpp"
#include "lam/learning/target_measures.hpp"

namespace lam::learning {

namespace {

/// The saw that goes back and forth: half strokes this many or more — or two pressed into what
/// the hand touches (a knife pushed through a cucumber meets the board after two or three) —,
/// each this short, a gap this short between them, each turned at least this much (cos) from the
/// one before and about as long. A reach and the correction of its overshoot are no pair: the
/// correction is far shorter; a hand that wanders off and back (in the air) presses on nothing.
constexpr std::size_t kPeriodicStrokes = 3;
constexpr std::size_t kPressedStrokes = 2;
constexpr double kStrokeDuration = 2.5;   // s: a saw at 1.8 rad/s takes 1.75 s a stroke
constexpr double kStrokeGap = 0.3;        // s
constexpr double kReversal = -0.5;        // cos between successive strokes
constexpr double kSimilarStrokes = 2.0;   // the longer of two at most this many times the shorter
/// The hand going round (a stir): successive strokes turned from each other the same way in one
/// plane, each by at least kTurn, their axes within kSamePlane (cos) of the first's, together
/// one and a half turns or more. A stroke of it is an arc, cut where it turned from its own
/// average direction: longer than a saw's.
constexpr double kTurn = 15.0 * M_PI / 180.0;
constexpr double kRoundStrokeDuration = 3.0;  // s
constexpr double kSamePlane = 0.7;
constexpr double kCircling = 3.0 * M_PI;
/// A held object no further than this from where it first was has not left its place yet (m).
constexpr double kStillThere = 0.02;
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

/// Where what the hand carries comes to touch `other`, which it did not touch at `from`, while the
/// hand still touches it: its position then.
std::optional<Eigen::Vector3d> where_it_meets(const Recording& r, const TargetObject& held, const TargetObject& other,
                                              std::size_t from) {
  const RelationTrack* hand = r.relation("hand", held.track->name);
  const RelationTrack* rel = r.relation(held.track->name, other.track->name);
  if (!hand || !rel || rel->values[from] == Rel::T) return std::nullopt;
  for (std::size_t i = from; i < r.size() && hand->values[i] == Rel::T; ++i)
    if (rel->values[i] == Rel::T) return position_at(*held.track, i);
  return std::nullopt;
}

/// The target a grasped object is lifted off (or out of) in the stroke: it went more up than
/// along, and touched that target at the start and no longer at the end; of several, the one whose
/// top is nearest its centre's height (what it stood on, a knife's cucumber).
const TargetObject* lifted_off(const Recording& r, const std::vector<TargetObject>& targets, const TargetObject& held,
                               const Stroke& s) {
  const std::optional<Eigen::Vector3d> a = position_at(*held.track, s.segment.begin);
  const std::optional<Eigen::Vector3d> b = position_at(*held.track, s.segment.end);
  if (!a || !b) return nullptr;
  const Eigen::Vector3d moved = *b - *a;
  if (moved.z() < 0.5 * moved.norm()) return nullptr;
  const TargetObject* out = nullptr;
  double nearest = std::numeric_limits<double>::infinity();
  for (const TargetObject& target : targets) {
    if (&target == &held || target.track->top.empty()) continue;
    const RelationTrack* rel = r.relation(held.track->name, target.track->name);
    const std::optional<double> top = target.track->top[s.segment.begin];
    if (!rel || rel->values[s.segment.begin] != Rel::T || rel->values[s.segment.end] == Rel::T || !top) continue;
    if (std::abs(*top - a->z()) < nearest) {
      nearest = std::abs(*top - a->z());
      out = &target;
    }
  }
  return out;
}

/// A place an arm_move is measured against: a target's, the way a motion towards it goes where
/// that is not from S to the place, the frame its offset is written from, and `from = over(…)`'s
/// object.
struct Candidate {
  const TargetObject* target;
  Eigen::Vector3d place;
  std::optional<Eigen::Vector3d> along;
  Eigen::Vector3d frame;
  const TargetObject* over = nullptr;
};

/// The places of what the hand carries: where it was at the action's start (the hand takes it
/// back, or moves it on from there), and what it is lifted off.
void where_it_was(const Recording& r, const std::vector<TargetObject>& targets, const TargetObject& held, bool grasped,
                  const Stroke& s, std::vector<Candidate>& out) {
  const std::optional<Eigen::Vector3d> at = first_seen(*held.track);
  if (!at) return;
  Candidate c{&held, *at, std::nullopt, *at};
  const std::optional<Eigen::Vector3d> now = position_at(*held.track, s.segment.begin);
  const bool still_there = now && (*now - *at).norm() < kStillThere;
  // Moved on from where it lay: the hand took it the way it went, however far its centre is from
  // the grasp.
  const std::optional<Eigen::Vector3d> then = position_at(*held.track, s.segment.end);
  if (still_there && then) c.along = *then - *now;
  // Lifted off (or out of) another target, the lift is that one's (thesis Table 3.8:
  // `arm_move(primary)`), measured at the height of its top under where the lifted one is; taken
  // up from where it lay, that names the lift, not the place it leaves. Its offset is from that
  // place (`from = over(…)`) only then: an action aims by the picture taken at its start, where a
  // thing moved since (a knife in its cut) is not, so from the target's centre else.
  const TargetObject* off = grasped && now ? lifted_off(r, targets, held, s) : nullptr;
  if (off) {
    const Eigen::Vector3d over(now->x(), now->y(), *off->track->top[s.segment.begin]);
    const Eigen::Vector3d end = s.to;
    const std::optional<Eigen::Vector3d> centre = position_at(*off->track, s.segment.begin);
    if (still_there) out.push_back({off, over, over - end, over, &held});
    else if (centre) out.push_back({off, over, over - end, *centre});
  }
  if (!(off && still_there)) out.push_back(c);
}

/// What the plot of Figure 3.15 shows of measures taken at several places a role: one measure a
/// role, that of its best place, into p.candidates and p.measures.
void one_per_role(const std::vector<std::string>& roles, const TargetMeasures& m, LearnedPrimitive& p) {
  for (std::size_t j = 0; j < roles.size(); ++j) {
    const auto k = static_cast<std::size_t>(std::find(p.candidates.begin(), p.candidates.end(), roles[j]) - p.candidates.begin());
    if (k == p.candidates.size()) {
      p.candidates.push_back(roles[j]);
      p.measures.direction.push_back(m.direction[j]);
      p.measures.distance.push_back(m.distance[j]);
      p.measures.combined.push_back(m.combined[j]);
    } else if (m.combined[j] < p.measures.combined[k]) {
      p.measures.direction[k] = m.direction[j];
      p.measures.distance[k] = m.distance[j];
      p.measures.combined[k] = m.combined[j];
    }
    if (static_cast<int>(j) == m.best) p.measures.best = static_cast<int>(k);
  }
}

LearnedPrimitive arm_move(const Recording& r, const std::vector<TargetObject>& targets, const Stroke& s,
                          const LearningParams& params) {
  LearnedPrimitive p;
  p.type = PrimitiveType::arm_move;
  p.t_start = r.t[s.segment.begin];
  p.t_end = r.t[s.segment.end];
  // What the hand carries (held, or pushed along) is a target only where it was at the start.
  const TargetObject* held = carried(r, targets, s);
  const std::size_t middle = (s.segment.begin + s.segment.end) / 2;
  const bool grasped = held && r.grasped[s.segment.begin] && r.grasped[middle];
  const Eigen::Vector3d start = s.from, end = s.to;
  std::vector<Candidate> candidates;
  for (const TargetObject& target : targets) {
    if (&target == held) {
      where_it_was(r, targets, target, grasped, s, candidates);
    } else if (const std::optional<Eigen::Vector3d> now = position_at(*target.track, s.segment.begin)) {
      candidates.push_back({&target, *now, std::nullopt, *now});
    }
  }
  // Carrying something, the hand brings it to another target: each target it comes to touch,
  // while the hand still has it, is measured at that place too (the goal on the table, far from
  // the table's centre; the box an apple is pushed against), the way there from where the carried
  // one is now, which the hand may hold anywhere.
  const std::optional<Eigen::Vector3d> held_now = held ? position_at(*held->track, s.segment.begin) : std::nullopt;
  if (held_now) {
    for (const TargetObject& target : targets) {
      const std::optional<Eigen::Vector3d> centre = position_at(*target.track, s.segment.begin);
      if (&target == held || !centre) continue;
      if (const std::optional<Eigen::Vector3d> there = where_it_meets(r, *held, target, s.segment.begin))
        candidates.push_back({&target, *there, *there - *held_now, *centre});
    }
  }
  std::vector<Eigen::Vector3d> places;
  std::vector<std::optional<Eigen::Vector3d>> along;
  std::vector<std::string> roles;
  for (const Candidate& c : candidates) {
    places.push_back(c.place);
    along.push_back(c.along);
    roles.push_back(c.target->role);
  }
  const TargetMeasures m = target_measures(start, end, places, kDefaultAlpha, 0.02, along, params.directionless);
  one_per_role(roles, m, p);
  if (m.best < 0 || m.combined[static_cast<std::size_t>(m.best)] > params.free_measure) {
    p.target = "free";
    return p;
  }
  const Candidate& best = candidates[static_cast<std::size_t>(m.best)];
  p.target = best.target->role;
  p.initial = best.target == held;
  if (best.over) p.over = best.over->role;
  p.offset = end - best.frame;  // the manipulator's pose to the target (thesis 3.2.3.2)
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

/// The least-squares a and b of x(τ) − x(0) = a sin(ωτ) + b (cos(ωτ) − 1) (eq. 2.10 from where
/// the motion starts) over samples [begin, end] at a given ω, and the squared error left.
struct PeriodicFit {
  Eigen::Vector3d a = Eigen::Vector3d::Zero(), b = Eigen::Vector3d::Zero();
  double error = 0.0;
};

PeriodicFit fit_periodic(const Recording& r, std::size_t begin, std::size_t end, double omega) {
  const auto n = static_cast<Eigen::Index>(end - begin + 1);
  Eigen::MatrixX2d basis(n, 2);
  Eigen::MatrixX3d moved(n, 3);
  for (Eigen::Index k = 0; k < n; ++k) {
    const std::size_t i = begin + static_cast<std::size_t>(k);
    const double tau = r.t[i] - r.t[begin];
    basis(k, 0) = std::sin(omega * tau);
    basis(k, 1) = std::cos(omega * tau) - 1.0;
    moved.row(k) = (r.ee[i].position - r.ee[begin].position).transpose();
  }
  const Eigen::Matrix<double, 2, 3> ab = basis.colPivHouseholderQr().solve(moved);
  PeriodicFit out;
  out.a = ab.row(0).transpose();
  out.b = ab.row(1).transpose();
  out.error = (basis * ab - moved).squaredNorm();
  return out;
}

/// The periodic motion over the strokes, from a first guess of ω (the strokes' rhythm): the
/// frequency that fits the hand's path best within a factor of two of the guess, and its a and b.
LearnedPrimitive periodic(const Recording& r, const std::vector<Stroke>& strokes, double omega_guess) {
  LearnedPrimitive p;
  p.type = PrimitiveType::arm_move_periodic;
  const std::size_t begin = strokes.front().segment.begin, end = strokes.back().segment.end;
  p.t_start = r.t[begin];
  p.t_end = r.t[end];
  constexpr int kSteps = 121;
  PeriodicFit best;
  best.error = std::numeric_limits<double>::infinity();
  for (int k = 0; k < kSteps; ++k) {
    const double omega = omega_guess * std::pow(4.0, static_cast<double>(k) / (kSteps - 1) - 0.5);
    const PeriodicFit f = fit_periodic(r, begin, end, omega);
    if (f.error < best.error) {
      best = f;
      p.omega = omega;
    }
  }
  p.amplitude = best.a;
  p.cosine = best.b;
  return p;
}

/// The rhythm of strokes that go back and forth: a half stroke takes half a period.
double back_and_forth_omega(const Recording& r, const std::vector<Stroke>& strokes) {
  std::vector<double> half_periods;
  auto mid = [&](const Stroke& s) { return (r.t[s.segment.begin] + r.t[s.segment.end]) / 2; };
  for (std::size_t i = 1; i < strokes.size(); ++i) half_periods.push_back(mid(strokes[i]) - mid(strokes[i - 1]));
  return M_PI / median(half_periods);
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


/// b goes on from a at once, and neither takes longer than `longest` (s).
bool follows(const Recording& r, const Stroke& a, const Stroke& b, double longest) {
  return r.t[b.segment.begin] - r.t[a.segment.end] <= kStrokeGap && r.t[a.segment.end] - r.t[a.segment.begin] <= longest &&
         r.t[b.segment.end] - r.t[b.segment.begin] <= longest;
}

/// The last of the strokes from `first` on that go round the same way, and how far they turned
/// (rad); `first` itself when the next one does not.
std::size_t circling_end(const Recording& r, const std::vector<Stroke>& strokes, std::size_t first, double& turned) {
  turned = 0.0;
  Eigen::Vector3d plane = Eigen::Vector3d::Zero();
  std::size_t j = first;
  for (; j + 1 < strokes.size() && follows(r, strokes[j], strokes[j + 1], kRoundStrokeDuration); ++j) {
    const Eigen::Vector3d u = strokes[j].displacement(), v = strokes[j + 1].displacement();
    if (u.norm() == 0.0 || v.norm() == 0.0) break;
    const Eigen::Vector3d axis = u.normalized().cross(v.normalized());
    const double angle = std::atan2(axis.norm(), u.normalized().dot(v.normalized()));
    if (angle < kTurn || angle > M_PI - kTurn) break;
    if (j == first) plane = axis.normalized();
    else if (axis.normalized().dot(plane) < kSamePlane) break;
    turned += angle;
  }
  return j;
}

/// b goes back the way a came, about as far (a saw's strokes; not a long reach and the short
/// correction of its overshoot, nor a turn of the wrist that hardly moves the hand).
bool reverses(const Recording& r, const Stroke& a, const Stroke& b, double shortest) {
  const double la = a.displacement().norm(), lb = b.displacement().norm();
  if (la < shortest || lb < shortest || std::max(la, lb) > kSimilarStrokes * std::min(la, lb)) return false;
  const double cos = a.displacement().dot(b.displacement()) / (la * lb);
  return cos < kReversal && follows(r, a, b, kStrokeDuration);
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
  auto run = [&](std::size_t i, std::size_t j) {
    return std::vector<Stroke>(strokes.begin() + static_cast<std::ptrdiff_t>(i),
                               strokes.begin() + static_cast<std::ptrdiff_t>(j) + 1);
  };
  for (std::size_t i = 0; i < strokes.size();) {
    std::size_t j = i;
    while (j + 1 < strokes.size() && reverses(r, strokes[j], strokes[j + 1], params.small_translation)) ++j;
    double turned = 0.0;
    const std::size_t round = circling_end(r, strokes, i, turned);
    // Sawing pressed down is an arm_exert, then the strokes (thesis Figure 2.19's cut).
    auto whole = [&](std::size_t last) {
      return Stroke{{strokes[i].segment.begin, strokes[last].segment.end}, strokes[i].from, strokes[last].to, 0.0};
    };
    // Pressed both ways, as a saw is; a push and the hand's withdrawal from it is not.
    bool each_pressed = j > i;
    for (std::size_t k = i; k <= j && each_pressed; ++k)
      each_pressed = pressing(r, targets, strokes[k], params.press_force).has_value();
    const std::size_t strokes_back_and_forth = j - i + 1;
    const bool back_and_forth = strokes_back_and_forth >= kPeriodicStrokes ||
                                (strokes_back_and_forth >= kPressedStrokes && each_pressed);
    if (back_and_forth || turned >= kCircling) {
      if (!back_and_forth) j = round;
      std::optional<LearnedPrimitive> press = pressing(r, targets, whole(j), params.press_force);
      const double guess = back_and_forth ? back_and_forth_omega(r, run(i, j))
                                          : turned / (r.t[strokes[j].segment.end] - r.t[strokes[i].segment.begin]);
      if (press) {
        press->t_onset = onset(strokes[i].segment);
        out.push_back(*press);
      }
      out.push_back(periodic(r, run(i, j), guess));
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
