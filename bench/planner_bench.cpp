// The planner's speed (docs/performance.md): thesis Figure 4.5, and a goal that needs 6 actions
// over 12 objects with every action of the library as an operator (issue target: under 1 s).

#include <benchmark/benchmark.h>

#include "lam/core/planner.hpp"
#include "lam/dsl/load.hpp"

namespace {

const lam::dsl::Program& library() {
  static const lam::dsl::LoadResult loaded = [] {
    lam::dsl::LoadOptions options;
    options.act_path = {LAM_SOURCE_DIR "/actions", LAM_SOURCE_DIR "/robots"};
    return lam::dsl::load_source("import \"std.act\"\n", LAM_SOURCE_DIR "/bench/planner.act", options);
  }();
  if (!loaded.ok()) throw std::runtime_error("the library does not load");
  return loaded.program;
}

/// Six apples and five boxes on the table; the goal puts apple i on box i (the sixth on the
/// fifth apple) and every apple off the table: six actions at the least.
lam::PlanningProblem twelve_objects(const std::vector<std::string>& actions) {
  lam::PlanningProblem p;
  for (const lam::ActionDef& a : library().ontology.actions())
    if (actions.empty() || std::find(actions.begin(), actions.end(), a.id) != actions.end())
      p.actions.push_back(lam::planner_action(a));
  for (int i = 1; i <= 6; ++i) p.objects.push_back("apple" + std::to_string(i));
  for (int i = 1; i <= 5; ++i) p.objects.push_back("box" + std::to_string(i));
  p.objects.push_back("table");
  for (const std::string& o : p.objects)
    if (o != "table") p.initial.set(o, "table", true);
  for (int i = 1; i <= 5; ++i) p.goal.push_back({true, "apple" + std::to_string(i), "box" + std::to_string(i)});
  p.goal.push_back({true, "apple6", "apple5"});
  for (int i = 1; i <= 6; ++i) p.goal.push_back({false, "apple" + std::to_string(i), "table"});
  p.fixed = {"table"};
  return p;
}

void report(benchmark::State& state, const lam::PlanningProblem& p) {
  lam::SearchStats stats;
  std::size_t length = 0;
  for (auto _ : state) {
    stats = {};
    const auto plan = lam::shortest_plan(p, 8, &stats);
    if (!plan) state.SkipWithError("no plan");
    length = plan ? plan->size() : 0;
    benchmark::DoNotOptimize(plan);
  }
  state.counters["actions"] = static_cast<double>(p.actions.size());
  state.counters["plan_length"] = static_cast<double>(length);
  state.counters["grounded_steps"] = static_cast<double>(stats.steps);
  state.counters["expanded"] = static_cast<double>(stats.expanded);
  state.counters["generated"] = static_cast<double>(stats.generated);
}

void BM_TwelveObjectsSixActions_EveryAction(benchmark::State& state) { report(state, twelve_objects({})); }
BENCHMARK(BM_TwelveObjectsSixActions_EveryAction)->Unit(benchmark::kMillisecond);

void BM_TwelveObjectsSixActions_PutOnTopAndTakeDown(benchmark::State& state) {
  report(state, twelve_objects({"put_on_top", "take_down"}));
}
BENCHMARK(BM_TwelveObjectsSixActions_PutOnTopAndTakeDown)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
