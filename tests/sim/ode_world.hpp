#pragma once
// A simulated world for the sim tests: std.act, a scene of the standard robot and the given
// items (and a task), loaded into the ODE backend.

#include <algorithm>
#include <cmath>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "lam/core/perception.hpp"
#include "lam/dsl/load.hpp"
#include "ode_backend.hpp"

namespace lam::sim_test {

struct World {
  dsl::LoadResult program;
  sim::OdeBackend backend;
};

/// `text` loaded with the library, its scene `s` put into the backend with `robot`.
inline std::unique_ptr<World> load_world(const std::string& text, unsigned seed, const std::string& robot = "lwr_sdh") {
  auto w = std::make_unique<World>();
  dsl::LoadOptions options;
  options.act_path = {std::string(LAM_SOURCE_DIR) + "/actions", std::string(LAM_SOURCE_DIR) + "/robots"};
  w->program = dsl::load_source(text, "world.act", options);
  std::string diagnostics;
  for (const auto& d : w->program.diagnostics) diagnostics += dsl::format(d);
  if (!w->program.ok()) throw std::runtime_error(diagnostics);
  const dsl::Program& p = w->program.program;
  w->backend.load({&p.scenes.at("s"), &p.classes, &p.robots.at(robot), seed});
  return w;
}

/// A world made of std.act and a scene with these items.
inline std::unique_ptr<World> world(const std::string& scene_items, unsigned seed = 1) {
  return load_world("import \"std.act\"\nscene s {\n  robot lwr_sdh\n" + scene_items + "\n}\n", seed);
}

/// A world of std.act and a scene with these items, and its task `t` of these lines.
/// `declarations` (classes, say) go before the scene.
inline std::unique_ptr<World> world_with_task(const std::string& scene_items, const std::string& task_lines,
                                              const std::string& declarations = "", const std::string& robot = "lwr_sdh") {
  return load_world("import \"std.act\"\n" + declarations + "\nscene s {\n  robot " + robot + "\n" + scene_items +
                        "\n}\ntask t in s {\n" + task_lines + "\n}\n",
                    1, robot);
}

/// Steps the world for this long.
inline void run(sim::OdeBackend& b, double seconds) {
  const int n = static_cast<int>(std::lround(seconds / sim::OdeBackend::kStep));
  for (int k = 0; k < n; ++k) b.step(sim::OdeBackend::kStep);
}

/// Moves the set point from the current pose to `goal` along a minimum-jerk path, then waits.
inline void move_to(sim::OdeBackend& b, const motion::Pose& goal, double duration, double settle) {
  const motion::Pose from = b.arm().pose();
  const int n = static_cast<int>(duration / sim::OdeBackend::kStep);
  for (int k = 1; k <= n; ++k) {
    const double s = static_cast<double>(k) / n;
    const double u = s * s * s * (10 - 15 * s + 6 * s * s);
    b.arm().command_pose({from.position + u * (goal.position - from.position), from.orientation.slerp(u, goal.orientation)});
    b.step(sim::OdeBackend::kStep);
  }
  run(b, settle);
}

/// Preshapes the hand, brings the grasp centre onto the object from above, closes the hand by
/// velocity until it holds (or 5 s pass), and lifts by `lift`.
struct GraspResult {
  bool grasped = false;
  double lifted = 0.0;  ///< how far the object rose
  double slipped = 0.0; ///< how far it moved in the hand while held
  bool held_at_end = false;
  std::vector<double> tactile;
};
inline GraspResult grasp_and_lift(World& w, const std::string& object, const std::string& preshape, double lift, double hold) {
  sim::OdeBackend& b = w.backend;
  const std::vector<double> q = w.program.program.robots.at("lwr_sdh").preshape(preshape);
  b.hand().command_positions(q, 1.0);
  run(b, 1.5);
  const motion::Pose start = *b.object_pose(object);
  // Where the hand takes it: its middle, or the middle of its handle (a spoon's, a board's).
  Eigen::Vector3d take = start.position;
  for (const PerceivedObject& o : b.perception().perceive())
    if (o.name == object && o.handle) take = *o.handle;
  motion::Pose above = b.arm().pose();
  above.position = take + Eigen::Vector3d(0, 0, 0.10);
  move_to(b, above, 2.0, 0.5);
  motion::Pose at = above;
  at.position = take;
  // As arm_move does: a preshape with a height keeps the grasp centre that far above the bottom.
  if (const auto height = w.program.program.robots.at("lwr_sdh").preshape_height(preshape)) {
    double bottom = start.position.z();
    for (const PerceivedObject& o : b.perception().perceive())
      if (o.name == object) bottom = o.position.z() - (o.top - o.position.z());
    at.position.z() = std::max(at.position.z(), bottom + *height);
  }
  move_to(b, at, 2.0, 0.5);
  std::vector<double> close = w.program.program.robots.at("lwr_sdh").closing(preshape, 7);
  for (double& v : close) v *= 0.5;
  b.hand().command_velocities(close, HandDriver::Motion::closing);
  for (int k = 0; k < 5000 && b.attached().empty(); ++k) b.step(sim::OdeBackend::kStep);
  b.hand().stop_fingers();
  GraspResult r;
  r.grasped = b.attached() == object;
  r.tactile = b.hand().tactile();
  motion::Pose up = at;
  up.position.z() += lift;
  move_to(b, up, 2.0, 0.5);
  r.lifted = b.object_pose(object)->position.z() - start.position.z();
  const Eigen::Vector3d in_hand = b.object_pose(object)->position - b.arm().pose().position;
  run(b, hold);
  r.slipped = (b.object_pose(object)->position - b.arm().pose().position - in_hand).norm();
  r.held_at_end = b.attached() == object;
  return r;
}

}  // namespace lam::sim_test
