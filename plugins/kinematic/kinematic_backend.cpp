#include "kinematic_backend.hpp"

#include "lam/core/grip.hpp"
#include "lam/core/object_model.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <utility>

#include <fmt/format.h>

namespace lam::kinematic {

namespace {

constexpr double kGraspReach = 0.015;    // m: an object this close to the fingers is between them
constexpr double kFingerReach = 0.04;    // m: how far below the palm the fingers close
// Per joint kind, a finger that turns (rad) and one that slides (m):
constexpr double kSqueeze[2] = {0.15, 0.005};  // closing on an object before the grip holds
constexpr double kLetGo[2] = {0.10, 0.003};    // opening before the object is free: less than the squeeze
constexpr double kFlexionLimit = M_PI / 2;

int kind_index(const HandJoint& j) { return j.kind == HandJoint::Kind::revolute ? 0 : 1; }

/// The body's geometry from its shape (docs/dsl.md, shapes).
void shape_into(const ObjectShape& shape, Body& b) {
  b.half = shape.half_extents();
  b.elongated = shape.elongated();
  if (shape.handle) {
    b.handle_half = *shape.handle / 2;
    b.handle = shape.handle_centre();
  }
  b.open_top = shape.kind == ObjectShape::Kind::vessel;
  b.wall = shape.wall;
}

bool overlaps_xy(const Eigen::Vector3d& ca, const Eigen::Vector3d& ha, const Eigen::Vector3d& cb,
                 const Eigen::Vector3d& hb) {
  return std::abs(ca.x() - cb.x()) < ha.x() + hb.x() && std::abs(ca.y() - cb.y()) < ha.y() + hb.y();
}

/// Whether `inner`'s footprint lies inside `vessel`'s opening (within its walls).
bool overlaps_inside(const Body& inner, const Body& vessel) {
  const Eigen::Vector3d a = inner.box(), v = vessel.box() - Eigen::Vector3d::Constant(vessel.wall);
  return std::abs(inner.position.x() - vessel.position.x()) + a.x() <= v.x() + 1e-9 &&
         std::abs(inner.position.y() - vessel.position.y()) + a.y() <= v.y() + 1e-9;
}

double box_distance(const Eigen::Vector3d& ca, const Eigen::Vector3d& ha, const Eigen::Vector3d& cb,
                    const Eigen::Vector3d& hb) {
  const Eigen::Vector3d gap = ((ca - cb).cwiseAbs() - ha - hb).cwiseMax(0.0);
  const double d = gap.norm();
  return d < 1e-9 ? 0.0 : d;  // resting and touching bodies meet exactly, up to rounding
}

}  // namespace

namespace {
/// The half extents of the axis-aligned box around a box of these half extents turned by `yaw`.
Eigen::Vector3d yawed(const Eigen::Vector3d& half, double yaw) {
  const double c = std::abs(std::cos(yaw)), s = std::abs(std::sin(yaw));
  return {c * half.x() + s * half.y(), s * half.x() + c * half.y(), half.z()};
}
}  // namespace

Eigen::Vector3d Body::box() const { return yawed(half, yaw); }

Eigen::Vector3d Body::extent() const {
  const std::optional<Eigen::Vector3d> h = handle_position();
  if (!h) return box();
  return box().cwiseMax((*h - position).cwiseAbs() + yawed(handle_half, yaw));
}

double surface_distance(const Body& a, const Body& b) { return box_distance(a.position, a.box(), b.position, b.box()); }

std::optional<Eigen::Vector3d> Body::handle_position() const {
  if (!handle) return std::nullopt;
  return Eigen::Vector3d(position + Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()) * *handle);
}

// ---- the world

Body* KinematicBackend::find(const std::string& name) {
  for (Body& b : bodies_) {
    if (b.name == name) return &b;
  }
  return nullptr;
}
const Body* KinematicBackend::body(const std::string& name) const {
  return const_cast<KinematicBackend*>(this)->find(name);
}

double KinematicBackend::surface_below(const Eigen::Vector3d& centre, const Eigen::Vector3d& box,
                                       const std::string& ignore, std::string* on,
                                       const std::vector<Body*>& also_ignore, const Body* probe) const {
  const bool covering = probe && probe->opens_down();
  double surface = -1e9;
  for (const Body& b : bodies_) {
    if (b.name == ignore || b.name == held_) continue;
    if (std::find(also_ignore.begin(), also_ignore.end(), &b) != also_ignore.end()) continue;
    const Eigen::Vector3d bb = b.box();
    if (!overlaps_xy(centre, box, b.position, bb)) continue;
    double top = b.top();
    // Something that fits through a vessel's opening rests on its inner bottom; the palm of an
    // empty hand does not reach in (the fingers stop at the rim).
    if (b.opens_up() && box.z() > 0.0 && std::abs(centre.x() - b.position.x()) + box.x() <= bb.x() - b.wall &&
        std::abs(centre.y() - b.position.y()) + box.y() <= bb.y() - b.wall)
      top = b.bottom() + b.wall;
    // An upturned vessel goes down over what fits under its opening, until that meets its inside.
    if (covering && std::abs(centre.x() - b.position.x()) + bb.x() <= box.x() - probe->wall &&
        std::abs(centre.y() - b.position.y()) + bb.y() <= box.y() - probe->wall)
      top = b.top() - (2 * box.z() - probe->wall);
    if (b.bottom() >= centre.z() + box.z() - 1e-6) continue;  // above the probe, not below it
    if (top > surface) {
      surface = top;
      if (on) *on = b.name;
    }
  }
  return surface;
}

void KinematicBackend::drop(Body& body) {
  const double surface = surface_below(body.position, body.box(), body.name, nullptr, {}, &body);
  if (surface > -1e8) body.position.z() = surface + body.half.z();
}

void KinematicBackend::load(const WorldSpec& spec) {
  if (!spec.scene || !spec.classes || !spec.robot) throw std::invalid_argument("the world needs a scene, classes and a robot");
  bodies_.clear();
  pending_split_.clear();
  pieces_.clear();
  next_view_id_ = 1;
  view_bodies_.clear();
  held_.clear();
  falling_.clear();
  time_ = 0.0;
  rng_.seed(spec.seed);
  force_control_ = motion::ForceController(spec.robot->number("force_kp"), spec.robot->number("force_ki"), kForceIntegralLimit);
  const Scene& scene = *spec.scene;
  if (auto it = scene.properties.find("noise"); it != scene.properties.end()) position_noise_ = it->second.quantity()->value;
  if (auto it = scene.properties.find("yaw_noise"); it != scene.properties.end()) yaw_noise_ = it->second.quantity()->value;
  // The table first, then the objects in the order written, each resting on what is below it.
  std::vector<const SceneObject*> order;
  for (const SceneObject& o : scene.objects) {
    if (o.name == "table") order.insert(order.begin(), &o);
    else order.push_back(&o);
  }
  for (const SceneObject* o : order) {
    Body b;
    b.name = o->name;
    b.cls = o->cls;
    b.yaw = o->yaw.value_or(0.0);
    const ObjectModel model = object_model(*o, *spec.classes);
    shape_into(model.shape, b);
    b.blade = model.blade;
    b.cut_resistance = model.cut_resistance.value_or(0.0);
    b.position = {o->at[0], o->at[1], o->at.size() == 3 ? o->at[2] : 0.0};
    if (o->at.size() == 2) {
      b.position.z() = 10.0;  // from above, onto whatever is there
      const double surface = surface_below(b.position, b.box(), b.name);
      b.position.z() = (surface > -1e8 ? surface : 0.0) + b.half.z();
    }
    if (model.color) b.color = *model.color;
    b.view_id = next_view_id_++;
    view_bodies_[b.view_id] = b;
    bodies_.push_back(b);
  }
  // The arm starts above the table with the hand open and pointing down.
  ee_.position = spec.robot->base() + spec.robot->start();
  ee_.orientation = Eigen::Quaterniond(Eigen::AngleAxisd(M_PI, Eigen::Vector3d::UnitX()));
  commanded_ = ee_;
  force_cmd_.setZero();
  external_.setZero();
  velocity_.setZero();
  // The hand's joints, from the robot's preshapes: a joint whose position is a length slides
  // between 0 and the widest preshape; one whose position is an angle turns ±90°.
  joints_.clear();
  for (const std::string& name : spec.robot->preshapes()) {
    const Value* q = nullptr;
    for (const auto& [n, v] : spec.robot->properties)
      if (n == "preshape" && v.call() && v.call()->name == name) q = v.call()->arg("q");
    if (!q || !q->vector()) continue;
    const auto& e = q->vector()->elements;
    if (joints_.empty()) {
      for (std::size_t j = 0; j < e.size(); ++j) {
        const bool slides = e[j].dimension == Dimension::length;
        joints_.push_back({fmt::format("joint_{}", j), slides ? HandJoint::Kind::prismatic : HandJoint::Kind::revolute,
                           slides ? 0.0 : -kFlexionLimit, slides ? 0.0 : kFlexionLimit, 0.0});
      }
    }
    if (e.size() != joints_.size())
      throw std::invalid_argument(fmt::format("robot {}: preshape {} has {} joint positions, the first one {}", spec.robot->name,
                                              name, e.size(), joints_.size()));
    for (std::size_t j = 0; j < e.size(); ++j)
      if (joints_[j].kind == HandJoint::Kind::prismatic) joints_[j].upper = std::max(joints_[j].upper, e[j].value);
  }
  fingers_ = spec.robot->fingers() > 0 ? spec.robot->fingers() : 2;
  tactile_ = spec.robot->tactile().value_or(true);
  q_.assign(joints_.size(), 0.0);
  q_target_ = q_;
  qdot_.assign(joints_.size(), 0.0);
  lead_ = -1;
}

void KinematicBackend::move_arm(double dt) {
  const Eigen::Vector3d before = ee_.position;
  // The impedance law: the force command shifts the equilibrium by F / k. The hand travels
  // towards it at most at the arm's top speed, so it never jumps over an obstacle.
  // With arm_exert, eq. 2.14's PI loop on the force the hand exerts (the reaction it felt last step).
  const Eigen::Vector3d desired = commanded_.position + force_control_.command(force_cmd_, -external_, dt) / kStiffness;
  Eigen::Vector3d target = desired;
  const Eigen::Vector3d travel = target - before;
  const double reach = kMaxSpeed * dt;
  if (travel.norm() > reach) target = before + travel * (reach / travel.norm());
  const double shortfall = desired.z() - target.z();  // how much further down the arm is told to go
  Body* held = held_.empty() ? nullptr : find(held_);
  // A held object turns with the hand about where it is gripped (the grasp centre); a vessel
  // turned past 90° opens downwards.
  const Eigen::Quaterniond turn = commanded_.orientation * grip_orientation_.inverse();
  const double tilt = std::acos(std::clamp((turn * Eigen::Vector3d::UnitZ()).z(), -1.0, 1.0));
  // Turned about the vertical, the hand swings what it holds round the grasp centre with it.
  const double yaw_turn = 2.0 * std::atan2(turn.z(), turn.w());  // the turn's twist about the vertical
  const Eigen::Vector3d offset =
      held ? Eigen::Vector3d(Eigen::AngleAxisd(yaw_turn, Eigen::Vector3d::UnitZ()) * held_offset_) : Eigen::Vector3d::Zero();
  if (held) held->yaw = grip_yaw_ + yaw_turn;
  if (held && held->open_top) held->inverted = tilt > M_PI / 2;
  // What stops the hand from below: the palm itself, or the bottom of what it holds.
  Eigen::Vector3d lowest_box(1e-6, 1e-6, 0.0);  // the palm: a point
  Eigen::Vector3d lowest_centre = target;
  if (held) {
    lowest_box = held->box();
    lowest_centre = target + offset;
  }
  Eigen::Vector3d probe = lowest_centre;
  probe.z() = std::max(lowest_centre.z(), before.z() + offset.z());
  // What the held object carries moves with it and does not stop it.
  std::vector<Body*> load = held ? carried_by(*held) : std::vector<Body*>{};
  const std::size_t carried = load.size();
  // A held open vessel lying on its side takes in the loose content of a container that it meets
  // and that fits through its opening; that content then goes with it and stops nothing.
  const bool on_its_side = held && held->open_top && tilt > kOnItsSide[0] && tilt < kOnItsSide[1];
  if (on_its_side) {
    const Eigen::Vector3d inner = held->box() - Eigen::Vector3d::Constant(held->wall);
    for (Body& b : bodies_) {
      if (&b == held || std::find(taken_in_.begin(), taken_in_.end(), b.name) != taken_in_.end()) continue;
      if (b.half.x() > inner.x() || b.half.y() > inner.y() || b.half.z() > inner.x()) continue;
      if (!scoopable(b, *held, b.position) || box_distance(lowest_centre, held->box(), b.position, b.box()) > 0.0) continue;
      taken_in_.push_back(b.name);
    }
  }
  for (const std::string& name : taken_in_)
    if (Body* b = find(name)) load.push_back(b);
  const std::size_t lying_in = load.size();
  std::string on;
  double surface = surface_below(probe, lowest_box, held ? held->name : std::string(), &on, load, held);
  // A held open vessel scoops up the loose content it is lowered onto.
  while (held && held->opens_up() && !on.empty() && surface > lowest_centre.z() - lowest_box.z()) {
    Body* content = find(on);
    if (!content || !scoopable(*content, *held, lowest_centre)) break;
    load.push_back(content);
    on.clear();
    surface = surface_below(probe, lowest_box, held->name, &on, load, held);
  }
  const double bottom = lowest_centre.z() - lowest_box.z();
  external_.setZero();
  pressed_.clear();
  if (surface > -1e8 && bottom < surface) {
    target.z() += surface - bottom;
    // The spring between where the arm is told to be and where it is stopped pushes back.
    const double blocked = surface - (bottom + shortfall);
    external_.z() = kStiffness * std::max(blocked, surface - bottom);
    if (!held) pressed_ = on;
  }
  // Pressing on top of an object and moving sideways drags it (push by holding); it stops where
  // it meets another object.
  Eigen::Vector3d shift = target - before;
  shift.z() = 0.0;
  Body* dragged = held ? held : (pressed_.empty() ? nullptr : find(pressed_));
  if (dragged && dragged->name != "table" && shift.norm() > 0.0) {
    const Eigen::Vector3d moved = dragged->position + shift;
    for (const Body& other : bodies_) {
      if (&other == dragged || other.name == "table") continue;
      if (std::find(load.begin(), load.end(), &other) != load.end()) continue;  // it moves along
      if (held && other.opens_up() && held->bottom() >= other.bottom() && overlaps_inside(*dragged, other)) continue;
      const bool below = std::abs(other.top() - dragged->bottom()) < 2e-3;
      const bool on_top = std::abs(dragged->top() - other.bottom()) < 2e-3;
      if (below || on_top) continue;
      if (box_distance(moved, dragged->box(), other.position, other.box()) <= 0.0 &&
          box_distance(dragged->position, dragged->box(), other.position, other.box()) <= 1e-9) {
        target.x() = before.x();  // already in contact: it goes no further that way
        target.y() = before.y();
        break;
      }
    }
    if (!held) dragged->position += target - before - Eigen::Vector3d(0, 0, target.z() - before.z());
  }
  // A held knife pressed down and drawn sideways cuts into what it presses on.
  if (held && held->blade && external_.z() > 0.0 && !on.empty()) {
    Eigen::Vector3d stroke = target - before;
    stroke.z() = 0.0;
    if (Body* cut = find(on)) saw(*cut, external_.z(), stroke.norm());
  }
  ee_.position = target;
  ee_.orientation = commanded_.orientation;
  if (held) {
    // What rests on the held object goes with it, until a tilt past the spill angle lets it go.
    const Eigen::Vector3d moved = ee_.position + offset - held->position;
    held->position += moved;
    for (std::size_t k = 0; k < load.size(); ++k) {
      Body* b = load[k];
      if (k >= carried && k < lying_in) {  // taken in lying on its side: in the vessel's middle
        b->position = held->position;
        if (tilt >= kOnItsSide[1]) {  // mouth down: it falls out
          falling_.push_back({b->name, 0.0});
          taken_in_.erase(std::find(taken_in_.begin(), taken_in_.end(), b->name));
        } else if (tilt < kSpillAngle) {  // upright again: it lies on the inner bottom, carried
          b->position.z() = held->bottom() + held->wall + b->half.z();
          taken_in_.erase(std::find(taken_in_.begin(), taken_in_.end(), b->name));
        }
      } else if (k >= carried) {  // just scooped up: it now lies on the vessel's inner bottom
        b->position.z() = held->bottom() + held->wall + b->half.z();
        b->position.x() += moved.x();
        b->position.y() += moved.y();
      } else if (tilt > kSpillAngle) {
        falling_.push_back({b->name, 0.0});
      } else {
        b->position += moved;
      }
    }
  }
  velocity_ = dt > 0 ? Eigen::Vector3d((ee_.position - before) / dt) : Eigen::Vector3d::Zero();
}

bool KinematicBackend::scoopable(const Body& content, const Body& vessel, const Eigen::Vector3d& vessel_centre) const {
  if (content.name == "table" || &content == &vessel) return false;
  const std::optional<std::string> support = support_of(content.name);
  const Body* container = support ? body(*support) : nullptr;
  if (!container || !container->opens_up() || container == &vessel) return false;
  const Eigen::Vector3d vb = vessel.box(), cb = content.box();
  return std::abs(content.position.x() - vessel_centre.x()) + cb.x() <= vb.x() - vessel.wall &&
         std::abs(content.position.y() - vessel_centre.y()) + cb.y() <= vb.y() - vessel.wall &&
         2 * cb.z() <= 2 * vb.z() - vessel.wall;
}

void KinematicBackend::saw(Body& body, double force, double stroke) {
  if (body.cut_resistance <= 0.0 || stroke <= 0.0) return;
  // The work of the blade (force times stroke) against the resistance of the whole thickness
  // under it (cut_resistance × thickness) takes it down.
  const double thickness = 2 * body.half.z();
  body.cut_depth += force * stroke / (body.cut_resistance * thickness);
  if (body.cut_depth < thickness) return;
  body.cut_depth = 0.0;
  // Through: the blade's wedge pushes the body away from what it touches at the side.
  for (Body& other : bodies_) {
    if (&other == &body || other.name == "table" || other.name == held_) continue;
    if (std::abs(other.top() - body.bottom()) < 2e-3 || std::abs(body.top() - other.bottom()) < 2e-3) continue;
    if (surface_distance(body, other) > 1e-9) continue;
    Eigen::Vector3d away = body.position - other.position;
    away.z() = 0.0;
    if (away.norm() < 1e-9) continue;
    body.position += kKerf * away.normalized();
    drop(body);
    return;
  }
  // Nothing beside it: an elongated body comes apart in two under the blade (after this step).
  if (body.elongated) pending_split_ = body.name;
}

void KinematicBackend::split(const std::string& name) {
  Body* found = find(name);
  const Body* blade = held_.empty() ? nullptr : find(held_);
  if (!found || !blade) return;
  Body whole = *found;
  // Along the body's axis: where the blade's middle is, and how much of the axis the blade covers.
  const Eigen::Vector3d axis(std::cos(whole.yaw), std::sin(whole.yaw), 0.0);
  const double at = std::clamp((blade->position - whole.position).dot(axis), -whole.half.x() + 0.01, whole.half.x() - 0.01);
  const Eigen::Vector3d blade_box = blade->box();
  const double blade_half = std::abs(axis.x()) * blade_box.x() + std::abs(axis.y()) * blade_box.y();
  const double clear = blade_half + 0.003;  // the pieces lie either side of the blade, 3 mm clear
  // [from, to] along the axis; the larger piece keeps the name, the other is NAME.1, NAME.2, …
  std::pair<double, double> big{-whole.half.x(), at}, small{at, whole.half.x()};
  if (big.second - big.first < small.second - small.first) std::swap(big, small);
  auto place = [&](Body& piece, std::pair<double, double> span) {
    const double mid = (span.first + span.second) / 2;
    piece.half.x() = (span.second - span.first) / 2;
    piece.position = whole.position + axis * (mid + (mid < at ? -clear : clear));
    piece.cut_depth = 0.0;
  };
  place(*found, big);
  found->view_id = next_view_id_++;  // a new body for the replay: the whole one is gone
  view_bodies_[found->view_id] = *found;
  Body piece = whole;
  piece.name = fmt::format("{}.{}", name, ++pieces_[name]);
  place(piece, small);
  piece.view_id = next_view_id_++;
  view_bodies_[piece.view_id] = piece;
  bodies_.push_back(piece);
}

std::vector<Body*> KinematicBackend::carried_by(const Body& carrier) {
  std::vector<Body*> out;
  for (Body& b : bodies_) {
    if (&b == &carrier) continue;
    if (std::any_of(falling_.begin(), falling_.end(), [&](const auto& f) { return f.first == b.name; })) continue;
    if (!overlaps_xy(b.position, b.box(), carrier.position, carrier.box())) continue;
    const bool on_top = std::abs(b.bottom() - carrier.top()) < 2e-3;
    const bool inside = carrier.opens_up() && std::abs(b.bottom() - (carrier.bottom() + carrier.wall)) < 2e-3;
    if (on_top || inside) out.push_back(&b);
  }
  return out;
}

void KinematicBackend::release() {
  if (find(held_)) falling_.push_back({held_, 0.0});
  for (const std::string& name : taken_in_) falling_.push_back({name, 0.0});
  taken_in_.clear();
  held_.clear();
}

void KinematicBackend::slide_into_opening(Body& body) {
  const Eigen::Vector3d box = body.box();
  for (const Body& v : bodies_) {
    if (&v == &body || !v.opens_up() || v.name == held_ || body.bottom() < v.top() - 1e-6) continue;
    const Eigen::Vector3d inner = v.box() - Eigen::Vector3d::Constant(v.wall);
    const Eigen::Vector2d off = (body.position - v.position).head<2>();
    if (std::abs(off.x()) >= inner.x() || std::abs(off.y()) >= inner.y()) continue;  // centre not over it
    if (box.x() > inner.x() || box.y() > inner.y()) continue;                         // does not fit
    body.position.x() = v.position.x() + std::clamp(off.x(), -(inner.x() - box.x()), inner.x() - box.x());
    body.position.y() = v.position.y() + std::clamp(off.y(), -(inner.y() - box.y()), inner.y() - box.y());
    return;
  }
}

void KinematicBackend::fall(double dt) {
  // A released object falls freely until it lands on what is below it.
  for (auto it = falling_.begin(); it != falling_.end();) {
    Body* b = find(it->first);
    if (!b) {
      it = falling_.erase(it);
      continue;
    }
    // Falling with its centre over a vessel's opening that it fits through, it tips in over the
    // rim rather than resting across it.
    slide_into_opening(*b);
    // What it carries falls with it.
    const std::vector<Body*> load = carried_by(*b);
    const double surface = surface_below(b->position, b->box(), b->name, nullptr, load, b);
    it->second += 9.81 * dt;
    const double next = b->bottom() - it->second * dt;
    const double z_before = b->position.z();
    const bool landed = surface > -1e8 && next <= surface;
    b->position.z() = landed ? surface + b->half.z() : b->position.z() - it->second * dt;
    for (Body* c : load) c->position.z() += b->position.z() - z_before;
    if (landed) it = falling_.erase(it);
    else ++it;
  }
}

void KinematicBackend::move_hand(double dt) {
  const std::vector<double> before = q_;
  for (std::size_t j = 0; j < q_.size(); ++j) {
    double next;
    if (velocity_mode_) {
      next = q_[j] + qdot_[j] * dt;
    } else {
      const double step = std::clamp(q_target_[j] - q_[j], -q_speed_ * dt, q_speed_ * dt);
      next = q_[j] + step;
    }
    q_[j] = std::clamp(next, joints_[j].lower, joints_[j].upper);
  }
  // How far the leading joint moved the way the hand closes (negative: it opened).
  const bool leads = lead_ >= 0 && static_cast<std::size_t>(lead_) < q_.size();
  const double direction = leads ? (held_.empty() ? qdot_[lead_] : grip_direction_) : 0.0;
  const double closed = leads && direction != 0.0 ? std::copysign(1.0, direction) * (q_[lead_] - before[lead_]) : 0.0;
  const int kind = leads ? kind_index(joints_[lead_]) : 0;
  if (held_.empty()) {
    // Closing on an object between the fingers grips it after a short squeeze. The fingers
    // reach kFingerReach below the palm.
    const Body* candidate = nullptr;
    double best = kGraspReach;
    const Eigen::Vector3d fingers = ee_.position - Eigen::Vector3d(0, 0, kFingerReach / 2);
    for (const Body& b : bodies_) {
      if (b.name == "table") continue;
      double d = box_distance(fingers, Eigen::Vector3d(0, 0, kFingerReach / 2), b.position, b.box());
      if (const auto h = b.handle_position()) {  // or its handle (as a box about the vertical: it is narrow)
        d = std::min(d, box_distance(fingers, Eigen::Vector3d(0, 0, kFingerReach / 2), *h, yawed(b.handle_half, b.yaw)));
      }
      if (d <= best) {
        best = d;
        candidate = &b;
      }
    }
    // Only a grasp (closing by velocity) grips; a preshape that happens to close some joints
    // does not.
    const bool grasping = velocity_mode_ && closing_ && closed > 1e-12;
    if (grasping && candidate) {
      closed_since_contact_ += closed;
      if (closed_since_contact_ >= kSqueeze[kind]) {
        held_ = candidate->name;
        held_offset_ = candidate->position - ee_.position;
        grip_orientation_ = ee_.orientation;
        grip_yaw_ = candidate->yaw;
        grip_at_ = q_;
        grip_direction_ = std::copysign(1.0, qdot_[lead_]);
        grip_speeds_ = qdot_;
        qdot_.assign(q_.size(), 0.0);  // the fingers stop on the object
        q_target_ = q_;
      }
    } else if (!grasping) {
      closed_since_contact_ = 0.0;
    }
  } else if (leads && grip_direction_ * (q_[lead_] - grip_at_[lead_]) < -kLetGo[kind]) {
    release();
    closed_since_contact_ = 0.0;
  } else {
    // A gripping hand does not close further.
    for (std::size_t j = 0; j < q_.size(); ++j) {
      if (grip_speeds_[j] > 0.0) q_[j] = std::min(q_[j], grip_at_[j] + 1e-9);
      if (grip_speeds_[j] < 0.0) q_[j] = std::max(q_[j], grip_at_[j] - 1e-9);
    }
  }
}

void KinematicBackend::step(double dt) {
  move_hand(dt);
  move_arm(dt);
  if (!pending_split_.empty()) split(std::exchange(pending_split_, std::string()));
  fall(dt);
  time_ += dt;
}

std::vector<std::string> KinematicBackend::objects() const {
  std::vector<std::string> out;
  for (const Body& b : bodies_) out.push_back(b.name);
  return out;
}

namespace {
constexpr double kPalmSize[3] = {0.08, 0.08, 0.04};  // m, the box a replay draws for the hand
}

std::vector<ViewPose> KinematicBackend::view_poses() const {
  std::vector<ViewPose> out;
  // The palm's box stands on the end effector's frame, above the grasp point.
  out.push_back({0, ee_.position + ee_.orientation * Eigen::Vector3d(0, 0, -kPalmSize[2] / 2), ee_.orientation});
  for (const Body& b : bodies_) {
    Eigen::Quaterniond q(Eigen::AngleAxisd(b.yaw, Eigen::Vector3d::UnitZ()));
    if (b.inverted) q = q * Eigen::AngleAxisd(M_PI, Eigen::Vector3d::UnitX());
    out.push_back({b.view_id, b.position, q});
  }
  return out;
}

ViewBody KinematicBackend::view_body(int id) const {
  ViewBody v;
  if (id == 0) {
    v.name = "hand";
    v.part = ViewBody::Part::hand;
    v.shapes.push_back({ViewShape::Kind::box, Eigen::Vector3d(kPalmSize[0], kPalmSize[1], kPalmSize[2])});
    return v;
  }
  auto it = view_bodies_.find(id);
  if (it == view_bodies_.end()) throw std::out_of_range(fmt::format("the kinematic world has no body {}", id));
  const Body& b = it->second;
  v.name = b.name;
  v.part = b.name == "table" ? ViewBody::Part::table : ViewBody::Part::object;
  v.color = b.color;
  v.shapes.push_back({ViewShape::Kind::box, 2 * b.half});
  if (b.handle) v.shapes.push_back({ViewShape::Kind::box, 2 * b.handle_half, *b.handle});
  return v;
}

std::optional<std::string> KinematicBackend::support_of(const std::string& object) const {
  const Body* b = body(object);
  if (!b) return std::nullopt;
  std::optional<std::string> best;
  double best_top = -1e9;
  for (const Body& other : bodies_) {
    if (&other == b) continue;
    if (!overlaps_xy(b->position, b->box(), other.position, other.box())) continue;
    double top = other.top();
    if (other.opens_up() && box_distance(b->position, b->box(), other.position, other.box()) <= 0.0 &&
        b->bottom() < other.top())
      top = other.bottom() + other.wall;
    if (std::abs(top - b->bottom()) < 2e-3 && top > best_top) {
      best = other.name;
      best_top = top;
    }
  }
  return best;
}

void KinematicBackend::apply_fault(const Call& op) {
  if (op.name == "snatch") {
    // Take what the hand holds and set it down on the table below the hand (thesis Figure 4.4).
    Body* b = find(held_);
    held_.clear();
    if (b) {
      b->position.z() = b->half.z();
      if (const Body* table = body("table")) b->position.z() = table->top() + b->half.z();
    }
    return;
  }
  const std::string name = op.args.empty() || !op.args[0].value.symbol() ? std::string() : op.args[0].value.symbol()->name;
  Body* b = find(name);
  if (!b) throw std::invalid_argument(fmt::format("{}: there is no object '{}'", op.name, name));
  if (name == held_) held_.clear();
  if (op.name == "remove") {
    bodies_.erase(bodies_.begin() + (b - bodies_.data()));
    return;
  }
  const Value* by = op.arg("by");
  const Value* to = op.arg("to");
  const auto& e = (by ? by : to)->vector()->elements;
  const Eigen::Vector3d v(e[0].value, e[1].value, e.size() > 2 ? e[2].value : 0.0);
  if (by) b->position += v;
  else b->position = {v.x(), v.y(), e.size() > 2 ? v.z() : b->position.z()};
  if (e.size() == 2 || (by && v.z() == 0.0)) {
    b->position.z() = 10.0;
    drop(*b);
  }
}

}  // namespace lam::kinematic
