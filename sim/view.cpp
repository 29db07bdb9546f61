// The bodies a replay draws (docs/output.md, replay.html): each group of robot links, each object
// and each drop of a liquid, with the shapes the simulation collides, and where they are now.
// Ids: the robot's groups first, then the objects in the order they were made (cut pieces last).

#include <fmt/format.h>

#include "world.hpp"

namespace lam::sim {

namespace {

ViewShape shape_of(dGeomID g) {
  ViewShape s;
  dReal r = 0, l = 0;
  switch (dGeomGetClass(g)) {
    case dBoxClass: {
      dVector3 e;
      dGeomBoxGetLengths(g, e);
      s.kind = ViewShape::Kind::box;
      s.size = vec(e);
      break;
    }
    case dSphereClass:
      s.kind = ViewShape::Kind::sphere;
      s.size.x() = dGeomSphereGetRadius(g);
      break;
    case dCylinderClass:
      dGeomCylinderGetParams(g, &r, &l);
      s.kind = ViewShape::Kind::cylinder;
      s.size = {r, l, 0};
      break;
    case dCapsuleClass:
      dGeomCapsuleGetParams(g, &r, &l);
      s.kind = ViewShape::Kind::capsule;
      s.size = {r, l, 0};
      break;
    default: break;  // the world makes no other kind
  }
  dQuaternion q;
  if (dGeomGetBody(g)) {
    s.position = vec(dGeomGetOffsetPosition(g));
    dGeomGetOffsetQuaternion(g, q);
  } else {  // static: placed in the world
    s.position = vec(dGeomGetPosition(g));
    dGeomGetQuaternion(g, q);
  }
  s.orientation = Eigen::Quaterniond(q[0], q[1], q[2], q[3]);
  return s;
}

ViewPose pose_of(int id, dBodyID body) {
  ViewPose p;
  p.id = id;
  if (!body) return p;  // static: its shapes are placed in the world
  p.position = vec(dBodyGetPosition(body));
  const dReal* q = dBodyGetQuaternion(body);
  p.orientation = Eigen::Quaterniond(q[0], q[1], q[2], q[3]);
  return p;
}

}  // namespace

std::vector<ViewPose> OdeBackend::view_poses() const {
  const World& w = *world_;
  std::vector<ViewPose> out;
  out.reserve(w.groups.size() + w.objects.size());
  for (std::size_t g = 0; g < w.groups.size(); ++g) out.push_back(pose_of(static_cast<int>(g), w.groups[g].body));
  for (std::size_t k = 0; k < w.objects.size(); ++k) {
    const World::Object& o = w.objects[k];
    if (o.removed || o.geoms.empty()) continue;  // gone, or a liquid (its drops are objects of their own)
    out.push_back(pose_of(static_cast<int>(w.groups.size() + k), o.body));
  }
  return out;
}

ViewBody OdeBackend::view_body(int id) const {
  const World& w = *world_;
  ViewBody b;
  const auto groups = static_cast<int>(w.groups.size());
  if (id >= 0 && id < groups) {
    const World::Group& group = w.groups[id];
    b.name = w.model.links[group.root].name;
    b.part = static_cast<std::size_t>(group.root) >= w.arm_link_count ? ViewBody::Part::hand : ViewBody::Part::arm;
    for (dGeomID g : w.robot_geoms)
      if (dGeomGetBody(g) == group.body) b.shapes.push_back(shape_of(g));
    return b;
  }
  if (id < groups || id - groups >= static_cast<int>(w.objects.size()))
    throw std::out_of_range(fmt::format("the simulation has no body {}", id));
  const World::Object& o = w.objects[id - groups];
  b.name = o.name;
  b.part = o.liquid >= 0 ? ViewBody::Part::drop : o.body ? ViewBody::Part::object : ViewBody::Part::table;
  if (o.model.color) b.color = *o.model.color;
  for (dGeomID g : o.geoms) b.shapes.push_back(shape_of(g));
  return b;
}

}  // namespace lam::sim
