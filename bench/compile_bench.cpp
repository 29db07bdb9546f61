// How fast an instruction compiles against a large ADT database (docs/compilation.md, thesis
// 3.3.2): parse, bind, list and rank the candidates of every primitive, write the action; and how
// long reading a database from disk takes, file by file and through its folder's index.
//   build/bench/compile_bench --benchmark_min_time=1

#include <filesystem>
#include <random>

#include <fmt/format.h>

#include <benchmark/benchmark.h>

#include "lam/adt/adt_xml.hpp"
#include "lam/compile/adt_database.hpp"
#include "lam/compile/adt_index.hpp"
#include "lam/compile/compiled_action.hpp"
#include "lam/compile/instruction.hpp"
#include "lam/compile/scene_analysis.hpp"
#include "lam/dsl/load.hpp"

namespace {

using namespace lam;
using namespace lam::compile;

const dsl::Program& program() {
  static const dsl::LoadResult loaded = [] {
    dsl::LoadOptions options;
    options.act_path = {std::filesystem::path(LAM_SOURCE_DIR) / "actions", std::filesystem::path(LAM_SOURCE_DIR) / "robots"};
    return dsl::load_source(R"(import "std.act"
scene desk { robot lwr_sdh
  object bottle1 : glass_bottle at (0.45, -0.2)
  object plate1 : green_plate at (0.55, 0.18) })",
                            "desk.act", options);
  }();
  return loaded.program;
}

/// An ADT of a library action with objects of random classes, each primitive having run as
/// written with its offset drawn anew: what a database of many executions holds.
adt::ActionDataTable executed(const ActionDef& a, std::mt19937& rng, const std::vector<std::string>& classes) {
  std::uniform_int_distribution<std::size_t> pick(0, classes.size() - 1);
  std::uniform_real_distribution<double> offset(-0.02, 0.2);
  adt::ActionDataTable t;
  t.name = a.id;
  t.instruction = a.id + "(…)";
  t.refframe = "world";
  t.robot = "lwr_sdh";
  t.recording_uri = "trace.csv";
  t.outcome = "success";
  t.sec_match = true;
  t.sec = sec_lines(a);
  for (Role r : {Role::main, Role::primary, Role::secondary})
    if (a.has_role(r)) t.objects[r] = {"o", classes[pick(rng)], {}};
  for (std::size_t s = 0; s < a.steps.size(); ++s) {
    adt::ActionChunk chunk;
    chunk.column = static_cast<int>(s) + 1;
    chunk.context = "a chunk";
    chunk.grasp_ungrasp = "none";
    for (const PrimitiveCall& call : a.steps[s]) {
      adt::AdtPrimitive p;
      p.name = call.name;
      const std::string target = call.symbol("target");
      p.arguments = target.empty() ? "" : fmt::format("target = {}, offset = (0, 0, {:.3f} m)", target, offset(rng));
      p.ended = "done";
      chunk.primitives.push_back(p);
    }
    t.chunks.push_back(chunk);
  }
  return t;
}

std::vector<adt::ActionDataTable> tables(std::size_t n) {
  std::mt19937 rng(7);
  const auto& actions = program().ontology.actions();
  const std::vector<std::string> classes = program().classes.names();
  std::uniform_int_distribution<std::size_t> pick(0, actions.size() - 1);
  std::vector<adt::ActionDataTable> out;
  for (std::size_t i = 0; i < n; ++i) out.push_back(executed(actions[pick(rng)], rng, classes));
  return out;
}

void BM_CompileInstruction(benchmark::State& state) {
  AdtDatabase db;
  std::size_t i = 0;
  for (adt::ActionDataTable& t : tables(static_cast<std::size_t>(state.range(0))))
    db.add(std::move(t), fmt::format("db/{:05}.xml", i++));
  const dsl::Program& p = program();
  const Scene& scene = p.scenes.at("desk");
  const SceneFacts facts{{{"bottle1", "glass_bottle"}, {"plate1", "green_plate"}, {"table", "kitchen_table"}},
                         {{"bottle1", "table"}, {"plate1", "table"}}};
  std::size_t candidates = 0;
  for (auto _ : state) {
    const Instruction instruction = parse_instruction("Shake the bottle and put it on the plate", p.ontology, scene, p.classes);
    const auto bound = bind_instruction(instruction, p.ontology, facts);
    const ActionDef& tmpl = *p.ontology.find(instruction.actions[0].action);
    RoleClasses classes;
    for (const auto& [role, object] : bound[0]) classes[role] = facts.classes.at(object);
    const CompiledAction c = compile_action(tmpl, "shake_compiled", invoked_roles(tmpl, bound[0]), classes, db, p.classes);
    std::string text = action_text(c, db);
    benchmark::DoNotOptimize(text);
    candidates = 0;
    for (const auto& step : c.steps)
      for (const Replacement& r : step) candidates += r.candidates.size();
  }
  state.counters["adts"] = static_cast<double>(db.tables().size());
  state.counters["candidates"] = static_cast<double>(candidates);
}
BENCHMARK(BM_CompileInstruction)->Arg(1000)->Arg(10000)->Unit(benchmark::kMillisecond);

/// N ADTs written to a fresh folder.
std::filesystem::path database_folder(std::size_t n) {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / fmt::format("lam_compile_bench_db_{}", n);
  std::filesystem::remove_all(dir);
  std::size_t i = 0;
  for (const adt::ActionDataTable& t : tables(n)) adt::write_adt(dir / fmt::format("{:05}.xml", i++), t);
  return dir;
}

/// Every file parsed: the folder's index removed before each read.
void BM_ReadDatabase(benchmark::State& state) {
  const std::filesystem::path dir = database_folder(static_cast<std::size_t>(state.range(0)));
  for (auto _ : state) {
    std::filesystem::remove(dir / kIndexFile);
    std::vector<std::string> errors;
    AdtDatabase db = read_database({dir}, errors);
    benchmark::DoNotOptimize(db);
    if (!errors.empty()) state.SkipWithError(errors.front().c_str());
  }
  std::filesystem::remove_all(dir);
  state.counters["adts"] = static_cast<double>(state.range(0));
}
BENCHMARK(BM_ReadDatabase)->Arg(1000)->Unit(benchmark::kMillisecond);

/// Through the folder's index, every file unchanged: what a second compilation pays.
void BM_ReadIndexedDatabase(benchmark::State& state) {
  const std::filesystem::path dir = database_folder(static_cast<std::size_t>(state.range(0)));
  std::vector<std::string> errors;
  read_database({dir}, errors);  // builds the index
  for (auto _ : state) {
    AdtDatabase db = read_database({dir}, errors);
    benchmark::DoNotOptimize(db);
    if (!errors.empty()) state.SkipWithError(errors.front().c_str());
  }
  std::filesystem::remove_all(dir);
  state.counters["adts"] = static_cast<double>(state.range(0));
}
BENCHMARK(BM_ReadIndexedDatabase)->Arg(10000)->Iterations(5)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
