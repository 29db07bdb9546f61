// Cutting (thesis 2.4.2, Table B.9): a held blade pressed and drawn across a cuttable object
// sinks in, and splits a capsule in two.

#include "world.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>

namespace lam::sim {

void World::cut() {
  if (attached < 0 || !objects[attached].model.blade) return;
  std::map<int, std::pair<double, Eigen::Vector3d>> pressed;  // object → (force, force-weighted point)
  for (const Contact& c : contacts) {
    const GeomInfo* blade = c.a->object == attached ? c.a : c.b->object == attached ? c.b : nullptr;
    const GeomInfo* other = blade == c.a ? c.b : c.a;
    if (!blade || other->object < 0 || other->object == attached) continue;
    if (objects[other->object].model.cut_resistance.value_or(0.0) <= 0.0) continue;
    const double f = std::abs(c.force_on_a().dot(c.normal));
    // (Eigen leaves a default-made vector unset: start the sum at zero.)
    auto& [force, point] = pressed.try_emplace(other->object, 0.0, Eigen::Vector3d::Zero()).first->second;
    force += f;
    point += f * c.position;
  }
  for (Object& o : objects) {
    if (pressed.count(static_cast<int>(&o - objects.data()))) continue;
    o.just_cut = false;  // the blade left it
    o.saw_force = 0.0;
    o.saw_velocity.setZero();
  }
  for (auto& [index, fp] : pressed) {
    Object& o = objects[index];
    if (fp.first <= 0.0 || !o.body || o.just_cut) continue;
    const Eigen::Vector3d at = fp.second / fp.first;
    dVector3 vb, vo;
    dBodyGetPointVel(objects[attached].body, at.x(), at.y(), at.z(), vb);
    dBodyGetPointVel(o.body, at.x(), at.y(), at.z(), vo);
    Eigen::Vector3d v = vec(vb) - vec(vo);
    v.z() = 0.0;
    // A blade does not saw faster than a hand draws it (and a glitch of the solver does not saw).
    if (!v.allFinite()) continue;
    if (v.norm() > kMaxSawSpeed) v *= kMaxSawSpeed / v.norm();
    // Filtered, so that the solver's contact jitter does not saw: the stroke does.
    const double a = kStep / (kSawFilter + kStep);
    o.saw_force += a * (fp.first - o.saw_force);
    o.saw_velocity += a * (v - o.saw_velocity);
    const double thickness = 2 * o.half().z();
    o.cut_depth += o.saw_force * o.saw_velocity.norm() * kStep / (*o.model.cut_resistance * thickness);
    if (o.cut_depth >= thickness) split(index);
  }
}

void World::split(int index) {
  Object& o = objects[index];
  if (o.shape().kind != ObjectShape::Kind::capsule) return;  // only elongated fruit splits in this simulation
  const Eigen::Isometry3d pose = body_pose(o.body);
  const double r = o.shape().radius, half = o.shape().length / 2 + r;
  // Where the blade's middle is along the axis: the pieces go to either side of the whole blade.
  const double s = std::clamp((pose.inverse() * vec(dBodyGetPosition(objects[attached].body))).x(), -half + 0.01, half - 0.01);
  dVector3 v, w;
  std::copy_n(dBodyGetLinearVel(o.body), 3, v);
  std::copy_n(dBodyGetAngularVel(o.body), 3, w);
  struct Piece {
    double from, to;
  };
  // The blade stands in the cut: the pieces lie on either side of it, 3 mm clear.
  const Eigen::Vector3d axis = pose.linear() * Eigen::Vector3d::UnitX();
  const Eigen::Matrix3d blade = body_pose(objects[attached].body).linear();
  double blade_half = 0.0;
  for (int k = 0; k < 3; ++k) blade_half += std::abs(axis.dot(blade.col(k))) * objects[attached].half()[k];
  const double kerf = blade_half + 0.003;
  Piece a{-half, s}, b{s, half};
  if (a.to - a.from < b.to - b.from) std::swap(a, b);  // a: the larger, keeps the name
  const SceneObject spec = o.spec;
  const std::string root = o.root;
  const double mass = o.model.mass, length = 2 * half;
  for (dGeomID g : o.geoms) dGeomDestroy(g);
  dBodyDestroy(o.body);
  o.geoms.clear();
  o.body = nullptr;
  o.removed = true;
  int& count = pieces[root];
  const Piece both[2] = {a, b};
  for (int n = 0; n < 2; ++n) {
    const Piece& p = both[n];
    SceneObject piece = spec;
    if (n == 1) piece.name = fmt::format("{}.{}", root, ++count);
    const double extent = p.to - p.from;
    Call shape{"capsule", {{"radius", Value{Quantity{r, Dimension::length}}},
                           {"length", Value{Quantity{std::max(0.0, extent - 2 * r - 0.002), Dimension::length}}}}};
    piece.overrides["shape"] = Value{CallBox(std::move(shape))};
    piece.overrides["mass"] = Value{Quantity{mass * extent / length, Dimension::mass}};
    const int k = add_object(piece, object_model(piece, *classes), Eigen::Vector3d::Zero(), false);
    objects[k].root = root;
    objects[k].just_cut = true;
    Eigen::Isometry3d t = pose;
    t.translate(Eigen::Vector3d((p.from + p.to) / 2 + (p.to <= s + 1e-9 ? -kerf : kerf), 0, 0));
    set_body_pose(objects[k].body, t);
    dBodySetLinearVel(objects[k].body, v[0], v[1], v[2]);
    dBodySetAngularVel(objects[k].body, w[0], w[1], w[2]);
  }
}

}  // namespace lam::sim
