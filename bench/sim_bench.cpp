// The ODE simulation's step rate and real-time factor (issue: the simulation, "speed, measured"):
//   build/bench/sim_bench
// Each benchmark runs 1 s of simulated time (1,000 steps of 1 ms) per iteration, with the arm
// under impedance control moving along a slow circle so that the controller and the contacts
// work as in a run; items/s is steps per second and the real-time factor is steps/s ÷ 1000.
// Each scene is also stepped in MuJoCo (`…_MuJoCo`: the same bodies, shapes, masses, step and
// solver sweeps, bench/mjcf_scene.hpp), and the run ends with ODE's steps/s over MuJoCo's.

#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <iostream>
#include <map>

#include <fmt/format.h>
#include <mujoco/mujoco.h>

#include "lam/dsl/load.hpp"
#include "mjcf_scene.hpp"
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
  std::vector<std::pair<std::string, Eigen::Vector3d>> at;
  for (const std::string& name : w.backend.objects())
    if (auto p = w.backend.object_pose(name)) at.emplace_back(name, p->position);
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
  // How far the farthest object went, in millimetres: the scene stayed a scene.
  double drift = 0.0;
  for (const auto& [name, p0] : at)
    if (auto p = w.backend.object_pose(name)) drift = std::max(drift, (p->position - p0).norm());
  state.counters["drift_mm"] = 1000.0 * drift;
}

/// The same scene in MuJoCo, its robot's joints held by a PD law with gravity compensation and
/// the first arm joint swinging slowly, so that the arm moves as in the ODE benchmark.
struct MujocoWorld {
  mjModel* model = nullptr;
  mjData* data = nullptr;
  std::vector<int> qpos, dof;  // of the robot's joints
  std::vector<double> q0;
  ~MujocoWorld() {
    if (data) mj_deleteData(data);
    if (model) mj_deleteModel(model);
  }
};

std::unique_ptr<MujocoWorld> mujoco_world(const World& w, const std::string& robot = "lwr_sdh") {
  const auto& p = w.program.program;
  const lam::bench::MjcfScene scene =
      lam::bench::mjcf_scene(p.robots.at(robot), p.scenes.at("s"), p.classes, w.backend);
  mjVFS vfs;
  mj_defaultVFS(&vfs);
  if (mj_makeEmptyFileVFS(&vfs, "scene.xml", static_cast<int>(scene.xml.size())) != 0)
    throw std::runtime_error("MuJoCo: no room for the model in its file system");
  std::memcpy(vfs.filedata[vfs.nfile - 1], scene.xml.data(), scene.xml.size());
  auto mw = std::make_unique<MujocoWorld>();
  char error[1000] = "";
  mw->model = mj_loadXML("scene.xml", &vfs, error, sizeof error);
  mj_deleteVFS(&vfs);
  if (!mw->model) throw std::runtime_error(fmt::format("MuJoCo refuses the scene: {}", error));
  mw->data = mj_makeData(mw->model);
  for (std::size_t k = 0; k < scene.robot_joints.size(); ++k) {
    const int j = mj_name2id(mw->model, mjOBJ_JOINT, scene.robot_joints[k].c_str());
    mw->qpos.push_back(mw->model->jnt_qposadr[j]);
    mw->dof.push_back(mw->model->jnt_dofadr[j]);
    mw->q0.push_back(scene.robot_q[k]);
    mw->data->qpos[mw->model->jnt_qposadr[j]] = scene.robot_q[k];
  }
  mj_forward(mw->model, mw->data);
  return mw;
}

void simulate_mujoco(benchmark::State& state, MujocoWorld& w) {
  double t = 0.0;
  std::size_t contacts = 0;
  const std::vector<double> start(w.data->qpos, w.data->qpos + w.model->nq);
  for (auto _ : state) {
    for (int k = 0; k < 1000; ++k) {
      for (std::size_t j = 0; j < w.qpos.size(); ++j) {
        const double target = w.q0[j] + (j == 0 ? 0.1 * std::sin(t) : 0.0);
        const double kp = j < 7 ? 100.0 : 0.5;  // damped by the joints themselves (bench/mjcf_scene.cpp)
        w.data->qfrc_applied[w.dof[j]] = kp * (target - w.data->qpos[w.qpos[j]]) + w.data->qfrc_bias[w.dof[j]];
      }
      mj_step(w.model, w.data);
      t += w.model->opt.timestep;
      contacts += static_cast<std::size_t>(w.data->ncon);
    }
  }
  state.SetItemsProcessed(state.iterations() * 1000);
  state.counters["real_time_factor"] = benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
  state.counters["contacts_per_step"] = static_cast<double>(contacts) / static_cast<double>(state.iterations() * 1000);
  // That the scene stayed a scene: how far the farthest free body went (objects at rest, drops in
  // the bottle), in millimetres.
  double drift = 0.0;
  for (int j = 0; j < w.model->njnt; ++j) {
    if (w.model->jnt_type[j] != mjJNT_FREE) continue;
    const int a = w.model->jnt_qposadr[j];
    drift = std::max(drift, std::hypot(w.data->qpos[a] - start[a], w.data->qpos[a + 1] - start[a + 1],
                                       w.data->qpos[a + 2] - start[a + 2]));
  }
  state.counters["drift_mm"] = 1000.0 * drift;
}

void BM_ArmAlone(benchmark::State& state) {
  auto w = world("");
  simulate(state, *w);
}
BENCHMARK(BM_ArmAlone)->Unit(benchmark::kMillisecond)->MinTime(3.0);

void BM_ArmAlone_MuJoCo(benchmark::State& state) {
  auto w = world("");
  auto m = mujoco_world(*w);
  simulate_mujoco(state, *m);
}
BENCHMARK(BM_ArmAlone_MuJoCo)->Unit(benchmark::kMillisecond)->MinTime(3.0);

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

void BM_SaladScene_MuJoCo(benchmark::State& state) {
  auto w = world(kSaladObjects);
  auto m = mujoco_world(*w);
  simulate_mujoco(state, *m);
}
BENCHMARK(BM_SaladScene_MuJoCo)->Unit(benchmark::kMillisecond)->MinTime(3.0);

// The same with the kitchen physics' cost: the dressing's sixteen drops in the bottle (issue 5).
void BM_SaladSceneWithDressing(benchmark::State& state) {
  auto w = world(std::string(kSaladObjects) + "object dressing1 : salad_dressing at (0.30, -0.40)");
  simulate(state, *w);
}
BENCHMARK(BM_SaladSceneWithDressing)->Unit(benchmark::kMillisecond)->MinTime(3.0);

void BM_SaladSceneWithDressing_MuJoCo(benchmark::State& state) {
  auto w = world(std::string(kSaladObjects) + "object dressing1 : salad_dressing at (0.30, -0.40)");
  auto m = mujoco_world(*w);
  simulate_mujoco(state, *m);
}
BENCHMARK(BM_SaladSceneWithDressing_MuJoCo)->Unit(benchmark::kMillisecond)->MinTime(3.0);

// The same with a jar screwed shut (a lid on a thread) and a cube glued on a box (a part on its
// joint), and for comparison with the lid and the cube lying beside them on the table: what the
// two mechanisms add to a step (docs/simulation.md, "Breaking off", "Threads").
void BM_SaladSceneWithLidAndPart(benchmark::State& state) {
  auto w = world(std::string(kSaladObjects) +
                 "object jar1 : jar at (0.30, 0.45)\nobject lid1 : jar_lid at (0.30, 0.45)\n"
                 "object box1 : box at (0.75, 0.30)\nobject part1 : glued_cube at (0.75, 0.30)");
  simulate(state, *w);
}
BENCHMARK(BM_SaladSceneWithLidAndPart)->Unit(benchmark::kMillisecond)->MinTime(3.0);

void BM_SaladSceneWithLidAndPartApart(benchmark::State& state) {
  auto w = world(std::string(kSaladObjects) +
                 "object jar1 : jar at (0.30, 0.45)\nobject lid1 : jar_lid at (0.20, 0.45)\n"
                 "object box1 : box at (0.75, 0.30)\nobject part1 : small_cube at (0.75, 0.45)");
  simulate(state, *w);
}
BENCHMARK(BM_SaladSceneWithLidAndPartApart)->Unit(benchmark::kMillisecond)->MinTime(3.0);

/// The console's report, then ODE's steps/s over MuJoCo's for each scene run in both.
class RatioReporter : public benchmark::ConsoleReporter {
 public:
  void ReportRuns(const std::vector<Run>& runs) override {
    ConsoleReporter::ReportRuns(runs);
    for (const Run& r : runs) {
      if (r.run_type != Run::RT_Iteration && r.aggregate_name != "median") continue;
      if (auto it = r.counters.find("items_per_second"); it != r.counters.end()) steps_[r.run_name.function_name] = it->second;
    }
  }
  void Finalize() override {
    ConsoleReporter::Finalize();
    for (const auto& [name, ode] : steps_) {
      const auto mj = steps_.find(name + "_MuJoCo");
      if (mj == steps_.end() || mj->second <= 0) continue;
      std::cout << fmt::format("{}: ODE {:.0f} steps/s, MuJoCo {:.0f} steps/s, ODE/MuJoCo {:.2f}\n", name, ode.value,
                               mj->second.value, ode.value / mj->second.value);
    }
  }

 private:
  std::map<std::string, benchmark::Counter> steps_;
};

}  // namespace

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  RatioReporter reporter;
  benchmark::RunSpecifiedBenchmarks(&reporter);
  benchmark::Shutdown();
  return 0;
}
