// The motion maths on the control loop's budget (1 ms a tick):
//   build/bench/motion_bench

#include <benchmark/benchmark.h>

#include "lam/core/motion/cartesian_dmp.hpp"
#include "lam/core/motion/force_control.hpp"
#include "lam/core/motion/periodic.hpp"

namespace {

using lam::motion::CartesianDmp;
using lam::motion::Pose;

const Pose kStart{Eigen::Vector3d(0.5, 0.2, 0.3), Eigen::Quaterniond::Identity()};
const Pose kGoal{Eigen::Vector3d(0.1, -0.2, 0.05), Eigen::Quaterniond(Eigen::AngleAxisd(1.0, Eigen::Vector3d::UnitZ()))};

void BM_DmpStep(benchmark::State& state) {
  // One control tick of a 6-D movement (3 position DMPs with 10 kernels each, one angle DMP).
  CartesianDmp dmp(kStart, kGoal, 2.0, {lam::motion::half_sine_weights(10, 5.0), lam::motion::half_sine_weights(10, 5.0),
                                        lam::motion::half_sine_weights(10, -30.0)});
  for (auto _ : state) benchmark::DoNotOptimize(dmp.step(1e-3));
}
BENCHMARK(BM_DmpStep);

void BM_WholeTrajectory(benchmark::State& state) {
  // A 2 s movement and its settling, at 1 kHz: 2,500 ticks.
  for (auto _ : state) {
    CartesianDmp dmp(kStart, kGoal, 2.0, {lam::motion::half_sine_weights(10, 5.0), {}, lam::motion::half_sine_weights(10, -30.0)});
    for (int k = 0; k < 2500; ++k) benchmark::DoNotOptimize(dmp.step(1e-3));
  }
  state.SetItemsProcessed(state.iterations() * 2500);
}
BENCHMARK(BM_WholeTrajectory)->Unit(benchmark::kMicrosecond);

void BM_PeriodicAndForce(benchmark::State& state) {
  const lam::motion::PeriodicMotion cut{{-0.6, 0.7, 0.0}, {0.008, -0.01, 0.0}, {0, 0, 0}, 1.8};
  lam::motion::ForceController force(0.5, 4.0);
  double t = 0;
  for (auto _ : state) {
    t += 1e-3;
    benchmark::DoNotOptimize(cut.at(t));
    benchmark::DoNotOptimize(force.command({0, 0, -8}, {0, 0, -7.9}, 1e-3));
  }
}
BENCHMARK(BM_PeriodicAndForce);

}  // namespace

BENCHMARK_MAIN();
