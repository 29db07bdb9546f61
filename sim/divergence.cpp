// Watching for the solver blowing up (docs/simulation.md, "When the simulation diverges").

#include <cmath>

#include <fmt/format.h>

#include "world.hpp"

namespace lam::sim {

namespace {

/// How fast a body goes (m/s), or infinity when its state is no longer a number.
double speed(dBodyID body) {
  const dReal* p = dBodyGetPosition(body);
  const dReal* v = dBodyGetLinearVel(body);
  for (int k = 0; k < 3; ++k)
    if (!std::isfinite(p[k]) || !std::isfinite(v[k])) return INFINITY;
  return std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
}

}  // namespace

void World::watch_divergence() {
  if (divergence) return;  // the first says where it began
  auto check = [&](dBodyID body, const std::string& name) {
    const double v = speed(body);
    if (v <= kDivergedSpeed) return false;
    divergence = fmt::format(
        "the simulation diverged at t = {:.3f} s: {} {}, faster than anything on a table moves (ODE's solver "
        "blew up; nothing after this is physics)",
        time, name, std::isfinite(v) ? fmt::format("moved at {:.0f} m/s", v) : std::string("left the numbers"));
    return true;
  };
  for (const Group& g : groups)
    if (g.body && check(g.body, "the robot's " + model.links[static_cast<std::size_t>(g.root)].name)) return;
  for (const Object& o : objects)
    if (o.solid() && !o.removed && check(o.body, o.name)) return;
}

}  // namespace lam::sim
