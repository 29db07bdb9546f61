// Objects in the ODE world from their classes' shapes, and the geometry vision and the faults use:
// resting heights, bounding boxes, vessels, surface gaps and supports.

#include "world.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <fmt/format.h>

namespace lam::sim {

int World::add_object(const SceneObject& o, ObjectModel model, const Eigen::Vector3d& at, bool rest) {
  Object ob;
  ob.name = o.name;
  ob.cls = o.cls;
  ob.model = std::move(model);
  ob.spec = o;
  ob.root = o.name;
  const ObjectShape& shape = ob.model.shape;
  const double mass = ob.model.mass;
  const bool is_table = o.name == "table";
  const int index = static_cast<int>(objects.size());
  GeomInfo& info = infos.emplace_back();
  info.kind = is_table ? GeomInfo::Kind::table : GeomInfo::Kind::object;
  info.object = index;
  info.friction = ob.model.friction;
  dMass dm;
  dMassSetZero(&dm);
  auto add = [&](dGeomID g, const Eigen::Vector3d& offset = Eigen::Vector3d::Zero(),
                 const Eigen::Matrix3d& rot = Eigen::Matrix3d::Identity()) {
    dGeomSetData(g, &info);
    dGeomSetCategoryBits(g, is_table ? kTableBits : kObjectBits);
    dGeomSetCollideBits(g, is_table ? (kRobotBits | kObjectBits) : (kRobotBits | kObjectBits | kTableBits));
    ob.geoms.push_back(g);
    pending_offsets_.push_back({offset, rot});
  };
  pending_offsets_.clear();
  switch (shape.kind) {
    case ObjectShape::Kind::box:
      add(dCreateBox(space, shape.size.x(), shape.size.y(), shape.size.z()));
      dMassSetBoxTotal(&dm, mass, shape.size.x(), shape.size.y(), shape.size.z());
      // The handle does not bear on what the box stands on (fewer contacts); the mass stays the box's.
      if (shape.handle) add(dCreateBox(space, shape.handle->x(), shape.handle->y(), shape.handle->z()), *shape.handle_centre());
      break;
    case ObjectShape::Kind::sphere:
      add(dCreateSphere(space, shape.radius));
      dMassSetSphereTotal(&dm, mass, shape.radius);
      break;
    case ObjectShape::Kind::cylinder:
      add(dCreateCylinder(space, shape.radius, shape.length));
      dMassSetCylinderTotal(&dm, mass, 3, shape.radius, shape.length);
      break;
    case ObjectShape::Kind::capsule:
      // Lying along x (docs/dsl.md); ODE's capsule runs along z.
      add(dCreateCapsule(space, shape.radius, shape.length), Eigen::Vector3d::Zero(),
          Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitY()).toRotationMatrix());
      dMassSetCapsuleTotal(&dm, mass, 1, shape.radius, shape.length);
      break;
    case ObjectShape::Kind::vessel: {
      // A bottom and a ring of sixteen wall boxes standing on it (so that only the bottom meets
      // what the vessel stands on: fewer contacts).
      const double r = shape.radius, h = shape.height, w = shape.wall;
      add(dCreateCylinder(space, r, w), Eigen::Vector3d(0, 0, -h / 2 + w / 2));
      constexpr int kWalls = 16;
      const double chord = 2 * r * std::tan(M_PI / kWalls) + 1e-4;
      for (int k = 0; k < kWalls; ++k) {
        const double a = 2 * M_PI * k / kWalls;
        add(dCreateBox(space, w, chord, h - w), Eigen::Vector3d((r - w / 2) * std::cos(a), (r - w / 2) * std::sin(a), w / 2),
            Eigen::AngleAxisd(a, Eigen::Vector3d::UnitZ()).toRotationMatrix());
      }
      dMassSetCylinderTotal(&dm, mass, 3, r, h);
      // A scoop's handle, flush with the rim; as a box's, it adds no mass.
      if (shape.handle) add(dCreateBox(space, shape.handle->x(), shape.handle->y(), shape.handle->z()), *shape.handle_centre());
      break;
    }
  }
  Eigen::Vector3d position = at;
  if (rest) position.z() = rest_height(ob, at) + ob.half().z() + 5e-4;
  const double yaw = o.yaw.value_or(0.0);
  const Eigen::Matrix3d r = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  if (!is_table) {
    ob.body = dBodyCreate(world);
    dBodySetMass(ob.body, &dm);
    dBodySetAngularDamping(ob.body, 0.002);
    Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
    pose.translation() = position;
    pose.linear() = r;
    set_body_pose(ob.body, pose);
  }
  for (std::size_t k = 0; k < ob.geoms.size(); ++k) {
    const auto& [offset, rot] = pending_offsets_[k];
    dGeomID g = ob.geoms[k];
    if (ob.body) {
      dGeomSetBody(g, ob.body);
      dGeomSetOffsetPosition(g, offset.x(), offset.y(), offset.z());
      set_rotation(g, rot, true);
    } else {
      const Eigen::Vector3d p = position + r * offset;
      dGeomSetPosition(g, p.x(), p.y(), p.z());
      set_rotation(g, r * rot, false);
    }
  }
  objects.push_back(std::move(ob));
  object_index[o.name] = index;
  return index;
}

bool World::flows(const Object& o) const { return o.model.flows || (o.liquid >= 0 && objects[o.liquid].model.flows); }

bool World::inside(const Object& vessel, const Eigen::Vector3d& point, double margin) const {
  if (!vessel.is_vessel() || !vessel.body) return false;
  const Eigen::Vector3d local = body_pose(vessel.body).inverse() * point;
  const double half_height = vessel.half().z();
  return local.head<2>().norm() < vessel.shape().inner_radius() + margin && local.z() > -half_height &&
         local.z() < half_height + margin;
}

bool World::in_vessel(int vessel, int object) const {
  const Object& v = objects[vessel];
  const Object& o = objects[object];
  if (!o.body || !v.is_vessel()) return false;
  const bool was = in_vessel_.count({vessel, object}) > 0;
  // Its centre in the vessel, or, for a long object without a handle, its lower end — while the
  // hand holds it, while the vessel bears it, and from then on until that end leaves: a knife
  // dipped into a bowl to stir is in it with its middle still above the rim, and so is one let go
  // standing in a cup (it drops the last millimetre onto the floor, then leans on the rim). What
  // has a handle has its working end where its centre is (a spoon's head); what lies loose on
  // something else (a piece sliding off a board) goes in by its centre.
  const double margin = was ? kLeaveVessel : 0.0;
  const auto borne_by_vessel = [&] {
    const auto it = support.find(object);
    return it != support.end() && it->second == vessel;
  };
  const bool dipped = o.shape().elongated() && !o.shape().handle && (was || object == attached || borne_by_vessel()) &&
                      inside(v, lowest_point(o), margin);
  const bool now = inside(v, vec(dBodyGetPosition(o.body)), margin) || dipped;
  if (now != was) now ? (void)in_vessel_.insert({vessel, object}) : (void)in_vessel_.erase({vessel, object});
  return now;
}

Eigen::Vector3d World::lowest_point(const Object& object) const {
  Eigen::Vector3d lowest = Eigen::Vector3d::Constant(1e9);
  const auto consider = [&](const Eigen::Vector3d& p) {
    if (p.z() < lowest.z()) lowest = p;
  };
  for (dGeomID g : object.geoms) {
    const Eigen::Vector3d p = vec(dGeomGetPosition(g));
    const Eigen::Matrix3d r = rotation(dGeomGetRotation(g));
    switch (dGeomGetClass(g)) {
      case dBoxClass: {
        dVector3 lengths;
        dGeomBoxGetLengths(g, lengths);
        for (int corner = 0; corner < 8; ++corner)
          consider(p + r * Eigen::Vector3d((corner & 1 ? 0.5 : -0.5) * lengths[0], (corner & 2 ? 0.5 : -0.5) * lengths[1],
                                           (corner & 4 ? 0.5 : -0.5) * lengths[2]));
        break;
      }
      case dCapsuleClass:
      case dCylinderClass: {
        dReal radius = 0, length = 0;
        if (dGeomGetClass(g) == dCapsuleClass)
          dGeomCapsuleGetParams(g, &radius, &length);
        else
          dGeomCylinderGetParams(g, &radius, &length);
        for (double end : {-0.5, 0.5}) consider(p + end * length * r.col(2) - Eigen::Vector3d(0, 0, radius));
        break;
      }
      case dSphereClass:
        consider(p - Eigen::Vector3d(0, 0, dGeomSphereGetRadius(g)));
        break;
      default: {
        dReal aabb[6];
        dGeomGetAABB(g, aabb);
        consider({p.x(), p.y(), aabb[4]});
      }
    }
  }
  return lowest.z() < 1e8 ? lowest : (object.body ? vec(dBodyGetPosition(object.body)) : Eigen::Vector3d::Zero());
}

double World::distance(int i, int j) const {
  if (touching.count({std::min(i, j), std::max(i, j)})) return 0.0;
  const Object& a = objects[i];
  const Object& b = objects[j];
  if (in_vessel(j, i) || in_vessel(i, j)) return 0.0;
  // What is in a vessel touches only the vessel and what is in it with it: the vessel's bottom
  // and walls lie between it and anything outside, however thin they are (an apple in a bucket
  // does not touch the table the bucket stands on, though it is 5 mm above it).
  for (std::size_t v = 0; v < objects.size(); ++v) {
    if (static_cast<int>(v) == i || static_cast<int>(v) == j || objects[v].removed || !objects[v].is_vessel()) continue;
    if (in_vessel(static_cast<int>(v), i) != in_vessel(static_cast<int>(v), j)) return kBehindVessel;
  }
  const auto [la, ha] = aabb(a);
  const auto [lb, hb] = aabb(b);
  const double boxes = (la - hb).cwiseMax(lb - ha).cwiseMax(0.0).norm();
  if (boxes > kNearGap) return boxes;
  // A liquid's drops keep their bounding boxes: pour tips the bottle back once its median drop is
  // that far from it, and measured exactly that came before the bottle had emptied.
  const bool exact_balls = !flows(a) && !flows(b);
  double nearest = 1e9;
  for (dGeomID ga : a.geoms)
    for (dGeomID gb : b.geoms) nearest = std::min(nearest, geom_gap(ga, gb, exact_balls));
  return std::max(boxes, nearest);
}

double World::rest_height(const Object& ob, const Eigen::Vector3d& at) const {
  const Eigen::Vector3d half = ob.half();
  double surface = -1e9;
  for (const Object& other : objects) {
    if (other.removed || &other == &ob) continue;
    const auto [lo, hi] = aabb(other);
    if (at.x() + half.x() <= lo.x() || at.x() - half.x() >= hi.x() || at.y() + half.y() <= lo.y() ||
        at.y() - half.y() >= hi.y())
      continue;
    double top = hi.z();
    if (other.is_vessel()) {
      const Eigen::Vector3d c = (lo + hi) / 2;
      if (std::hypot(at.x() - c.x(), at.y() - c.y()) + std::hypot(half.x(), half.y()) <= other.shape().inner_radius())
        top = lo.z() + other.shape().wall;
    }
    surface = std::max(surface, top);
  }
  return surface > -1e8 ? surface : 0.0;
}

bool World::free_on_table(const Object& ob, const Eigen::Vector3d& at, int self) const {
  const Eigen::Vector3d half = ob.half();
  for (std::size_t i = 0; i < objects.size(); ++i) {
    const Object& other = objects[i];
    if (other.removed || static_cast<int>(i) == self) continue;
    const auto [lo, hi] = aabb(other);
    const bool over = at.x() + half.x() > lo.x() - 0.02 && at.x() - half.x() < hi.x() + 0.02 &&
                      at.y() + half.y() > lo.y() - 0.02 && at.y() - half.y() < hi.y() + 0.02;
    if (other.body == nullptr) {  // the table: it must be under the object
      if (at.x() < lo.x() || at.x() > hi.x() || at.y() < lo.y() || at.y() > hi.y()) return false;
    } else if (over) {
      return false;
    }
  }
  return true;
}

std::pair<Eigen::Vector3d, Eigen::Vector3d> World::aabb(const Object& ob) const {
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(1e9), hi = Eigen::Vector3d::Constant(-1e9);
  for (dGeomID g : ob.geoms) {
    dReal box[6];
    dGeomGetAABB(g, box);
    lo = lo.cwiseMin(Eigen::Vector3d(box[0], box[2], box[4]));
    hi = hi.cwiseMax(Eigen::Vector3d(box[1], box[3], box[5]));
  }
  return {lo, hi};
}

const World::Object* World::find(const std::string& name) const {
  auto it = object_index.find(name);
  return it == object_index.end() || objects[it->second].removed ? nullptr : &objects[it->second];
}

std::optional<std::string> World::support_of(const std::string& object) const {
  const Object* o = find(object);
  if (!o) return std::nullopt;
  if (!o->particles.empty()) {
    // A liquid is held by what most of its particles are in, or rest on past the other particles.
    std::map<int, int> votes;
    for (int p : o->particles) {
      int holder = -1;
      for (std::size_t v = 0; v < objects.size() && holder < 0; ++v)
        if (inside(objects[v], vec(dBodyGetPosition(objects[p].body)))) holder = static_cast<int>(v);
      for (int at = p, hops = 0; holder < 0 && hops < 64; ++hops) {
        auto it = support.find(at);
        if (it == support.end()) break;
        if (objects[it->second].liquid < 0) holder = it->second;
        at = it->second;
      }
      if (holder >= 0) ++votes[holder];
    }
    if (votes.empty()) return std::nullopt;
    const auto most = std::max_element(votes.begin(), votes.end(), [](const auto& a, const auto& b) { return a.second < b.second; });
    return objects[most->first].name;
  }
  auto it = support.find(static_cast<int>(o - objects.data()));
  if (it == support.end()) return std::nullopt;
  return objects[it->second].name;
}

}  // namespace lam::sim
