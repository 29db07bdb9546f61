#pragma once
// A simulated world for the sim tests: std.act, a scene of the standard robot and the given
// items (and a task), loaded into the ODE backend.

#include <cmath>
#include <memory>
#include <stdexcept>
#include <string>

#include "lam/dsl/load.hpp"
#include "ode_backend.hpp"

namespace lam::sim_test {

struct World {
  dsl::LoadResult program;
  sim::OdeBackend backend;
};

/// `text` loaded with the library, its scene `s` put into the backend.
inline std::unique_ptr<World> load_world(const std::string& text, unsigned seed) {
  auto w = std::make_unique<World>();
  dsl::LoadOptions options;
  options.act_path = {std::string(LAM_SOURCE_DIR) + "/actions", std::string(LAM_SOURCE_DIR) + "/robots"};
  w->program = dsl::load_source(text, "world.act", options);
  std::string diagnostics;
  for (const auto& d : w->program.diagnostics) diagnostics += dsl::format(d);
  if (!w->program.ok()) throw std::runtime_error(diagnostics);
  const dsl::Program& p = w->program.program;
  w->backend.load({&p.scenes.at("s"), &p.classes, &p.robots.at("lwr_sdh"), seed});
  return w;
}

/// A world made of std.act and a scene with these items.
inline std::unique_ptr<World> world(const std::string& scene_items, unsigned seed = 1) {
  return load_world("import \"std.act\"\nscene s {\n  robot lwr_sdh\n" + scene_items + "\n}\n", seed);
}

/// A world of std.act and a scene with these items, and its task `t` of these lines.
/// `declarations` (classes, say) go before the scene.
inline std::unique_ptr<World> world_with_task(const std::string& scene_items, const std::string& task_lines,
                                              const std::string& declarations = "") {
  return load_world("import \"std.act\"\n" + declarations + "\nscene s {\n  robot lwr_sdh\n" + scene_items +
                        "\n}\ntask t in s {\n" + task_lines + "\n}\n",
                    1);
}

/// Steps the world for this long.
inline void run(sim::OdeBackend& b, double seconds) {
  const int n = static_cast<int>(std::lround(seconds / sim::OdeBackend::kStep));
  for (int k = 0; k < n; ++k) b.step(sim::OdeBackend::kStep);
}

}  // namespace lam::sim_test
