// The world's teardown: ODE's world, space and contact group.

#include "world.hpp"


namespace lam::sim {

World::~World() { destroy(); }

void World::destroy() {
  if (contact_group) dJointGroupDestroy(contact_group);
  if (space) dSpaceDestroy(space);  // destroys the geoms in it
  if (world) dWorldDestroy(world);  // and the bodies and joints
  contact_group = nullptr;
  space = nullptr;
  world = nullptr;
}

}  // namespace lam::sim
