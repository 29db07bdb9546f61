// The ODE simulation's step rate and real-time factor (issue: the simulation, "speed, measured"):
//   build/bench/sim_bench
// Each benchmark runs 1 s of simulated time (1,000 steps of 1 ms) per iteration, with the arm
// under impedance control moving along a slow circle so that the controller and the contacts
// work as in a run; items/s is steps per second and the real-time factor is steps/s ÷ 1000.

#include <benchmark/benchmark.h>

#include <cmath>

#include "lam/dsl/load.hpp"
#include "ode_backend.hpp"

namespace {

struct World {
  lam::dsl::LoadResult program;
  lam::sim::OdeBackend backend;
};

std::unique_ptr<World> world(const std::string& items, const std::string& robot = "lwr_sdh") {
  auto w = std::make_unique<World>();
  lam::dsl::LoadOptions options;
  options.act_path = {std::string(LAM_SOURCE_DIR) + "/actions", std::string(LAM_SOURCE_DIR) + "/robots"};
  w->program = lam::dsl::load_source("import \"std.act\"\nscene s {\n  robot " + robot + "\n" + items + "\n}\n", "bench.act", options);
  if (!w->program.ok()) throw std::runtime_error("the benchmark scene does not load");
  const auto& p = w->program.program;
  w->backend.load({&p.scenes.at("s"), &p.classes, &p.robots.at(robot), 1});
  return w;
}

void simulate(benchmark::State& state, World& w) {
  const lam::motion::Pose start = w.backend.arm().pose();
  double t = 0.0;
  std::size_t contacts = 0;
  for (auto _ : state) {
    for (int k = 0; k < 1000; ++k) {
      lam::motion::Pose p = start;
      p.position += 0.05 * Eigen::Vector3d(std::cos(t), std::sin(t), 0.0);
      w.backend.arm().command_pose(p);
      w.backend.step(lam::sim::OdeBackend::kStep);
      t += lam::sim::OdeBackend::kStep;
      contacts += w.backend.contacts();
    }
  }
  state.SetItemsProcessed(state.iterations() * 1000);
  state.counters["real_time_factor"] = benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
  state.counters["contacts_per_step"] = static_cast<double>(contacts) / static_cast<double>(state.iterations() * 1000);
}

void BM_ArmAlone(benchmark::State& state) {
  auto w = world("");
  simulate(state, *w);
}
BENCHMARK(BM_ArmAlone)->Unit(benchmark::kMillisecond)->MinTime(3.0);

// The second standard robot: the Panda and the Franka Hand (10 bodies, 7 hinges, 2 sliders).
void BM_PandaArmAlone(benchmark::State& state) {
  auto w = world("", "panda");
  simulate(state, *w);
}
BENCHMARK(BM_PandaArmAlone)->Unit(benchmark::kMillisecond)->MinTime(3.0);

// The salad's objects (thesis 2.4.3): cucumber on the table, cutting board, knife, bowl with a
// cube in it, bottle, spoon, and the hand holding an apple.
constexpr const char* kSaladObjects =
    "object cucumber1 : cucumber at (0.45, -0.25)\n"
    "object board1 : cutting_board at (0.55, 0.10)\n"
    "object knife1 : yellow_knife at (0.35, 0.30)\n"
    "object bowl1 : white_bowl at (0.70, -0.20)\n"
    "object piece1 : small_cube at (0.70, -0.20)\n"
    "object bottle1 : glass_bottle at (0.30, -0.40)\n"
    "object spoon1 : orange_spoon at (0.65, 0.35)\n"
    "object apple1 : red_apple at (0.40, 0.00)\n";

void BM_SaladScene(benchmark::State& state) {
  auto w = world(kSaladObjects);
  simulate(state, *w);
}
BENCHMARK(BM_SaladScene)->Unit(benchmark::kMillisecond)->MinTime(3.0);

// The same with the kitchen physics' cost: the dressing's sixteen drops in the bottle (issue 5).
void BM_SaladSceneWithDressing(benchmark::State& state) {
  auto w = world(std::string(kSaladObjects) + "object dressing1 : salad_dressing at (0.30, -0.40)");
  simulate(state, *w);
}
BENCHMARK(BM_SaladSceneWithDressing)->Unit(benchmark::kMillisecond)->MinTime(3.0);

}  // namespace

BENCHMARK_MAIN();
