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
  // Every step looks at speeds only; the sentence is written once, when a body is past the limit.
  auto report = [&](double v, const std::string& name) {
    divergence = fmt::format(
        "the simulation diverged at t = {:.3f} s: {} {}, faster than anything on a table moves (ODE's solver "
        "blew up; nothing after this is physics)",
        time, name, std::isfinite(v) ? fmt::format("moved at {:.0f} m/s", v) : std::string("left the numbers"));
  };
  for (const Group& g : groups) {
    if (!g.body) continue;
    if (const double v = speed(g.body); v > kDivergedSpeed)
      return report(v, "the robot's " + model.links[static_cast<std::size_t>(g.root)].name);
  }
  for (const Object& o : objects) {
    if (!o.solid() || o.removed) continue;
    if (const double v = speed(o.body); v > kDivergedSpeed) return report(v, o.name);
  }
}

}  // namespace lam::sim
