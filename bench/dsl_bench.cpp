// How fast .act files load: the whole library, one action, and error-heavy input.
//   build/bench/dsl_bench --benchmark_min_time=1

#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>

#include <benchmark/benchmark.h>

#include "lam/core/fsm.hpp"
#include "lam/core/validation.hpp"
#include "lam/dsl/load.hpp"

namespace {

lam::dsl::LoadOptions library_options() {
  lam::dsl::LoadOptions options;
  options.act_path = {std::filesystem::path(LAM_SOURCE_DIR) / "actions",
                      std::filesystem::path(LAM_SOURCE_DIR) / "robots"};
  return options;
}

void BM_LoadStandardLibrary(benchmark::State& state) {
  const auto options = library_options();
  const auto std_act = std::filesystem::path(LAM_SOURCE_DIR) / "actions" / "std.act";
  std::size_t bytes = 0;
  for (const auto& f : std::filesystem::directory_iterator(std::filesystem::path(LAM_SOURCE_DIR) / "actions"))
    bytes += std::filesystem::file_size(f);
  for (auto _ : state) {
    auto result = lam::dsl::load_files({std_act}, options);
    benchmark::DoNotOptimize(result);
    if (!result.ok()) state.SkipWithError("the library has errors");
  }
  state.SetBytesProcessed(static_cast<std::int64_t>(state.iterations() * bytes));
}
BENCHMARK(BM_LoadStandardLibrary)->Unit(benchmark::kMillisecond);

void BM_ParseOneAction(benchmark::State& state) {
  const std::string text = R"(
action put_on_top "Put on top" {
  category without_main_support / primary_is_secondary_support
  roles manipulator, main, primary, secondary, secondary_support = primary
  sec {
    manipulator, main       : N T T T N
    main, secondary         : N N N T T
    main, primary           : T T N N N
    primary, secondary      : T T T T T
    main, secondary_support : T T N N N
  }
  primitives {
    1: hand_preshape(), arm_move(main, offset = (0, 0, 10 cm)), arm_move(main), hand_grasp()
    2: arm_move(primary, over = main, offset = (0, 0, 15 cm))
    3: arm_move(secondary, from = top, offset = (0, 0, 4 cm))
    4: hand_release(), arm_move(secondary, from = top, offset = (0, 0, 20 cm))
  }
  rules { manipulator, main : 1, 3; main, secondary : 5; main, primary : 7 }
})";
  lam::dsl::LoadOptions options;
  options.act_path.clear();
  for (auto _ : state) {
    auto result = lam::dsl::load_source(text, "bench.act", options);
    benchmark::DoNotOptimize(result);
  }
  state.SetBytesProcessed(static_cast<std::int64_t>(state.iterations() * text.size()));
}
BENCHMARK(BM_ParseOneAction)->Unit(benchmark::kMicrosecond);

void BM_ParseNoise(benchmark::State& state) {
  std::mt19937 rng(1);
  std::uniform_int_distribution<int> byte(32, 126);
  std::string text(static_cast<std::size_t>(state.range(0)), ' ');
  for (char& c : text) c = static_cast<char>(byte(rng));
  lam::dsl::LoadOptions options;
  options.act_path.clear();
  options.follow_imports = false;
  for (auto _ : state) {
    auto result = lam::dsl::load_source(text, "noise.act", options);
    benchmark::DoNotOptimize(result);
  }
  state.SetBytesProcessed(static_cast<std::int64_t>(state.iterations() * text.size()));
}
BENCHMARK(BM_ParseNoise)->Arg(1 << 16)->Arg(1 << 20)->Unit(benchmark::kMillisecond);

void BM_ValidateAndBuildFsm(benchmark::State& state) {
  const auto result = lam::dsl::load_files({std::filesystem::path(LAM_SOURCE_DIR) / "actions" / "std.act"},
                                           library_options());
  for (auto _ : state) {
    for (const lam::ActionDef& a : result.program.ontology.actions()) {
      benchmark::DoNotOptimize(lam::validate_action(a));
      benchmark::DoNotOptimize(lam::make_fsm(a));
    }
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations() * result.program.ontology.actions().size()));
}
BENCHMARK(BM_ValidateAndBuildFsm)->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
