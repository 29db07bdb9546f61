#pragma once
// The lamrun commands (docs/architecture.md). Each returns the process exit code:
// 0 success, 1 an action failed or a checked file has errors, 2 the input or the set-up is wrong.

#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "lam/core/plugin_registry.hpp"
#include "lam/core/task_runner.hpp"
#include "lam/dsl/load.hpp"

namespace lam::tools {

struct CommonOptions {
  std::vector<std::filesystem::path> act_path;     ///< --act-path, searched before LAM_ACT_PATH
  std::vector<std::filesystem::path> plugin_path;  ///< --plugin-path, searched before LAM_PLUGIN_PATH
  bool quiet = false;
  std::string robot;  ///< --robot: the robot a task runs on (and is checked against), whatever its scene names
};

/// How .act files are loaded: the --act-path folders first, and the primitives the plugins provide.
dsl::LoadOptions load_options(const CommonOptions& options, bool with_std, const PluginRegistry& plugins);

/// Now as YYYYMMDD-HHMMSS, local time: how default output directories are named.
std::string timestamp();

/// Loads a file with the plugins' primitives for a command that runs it, printing its diagnostics;
/// nullopt when it has errors (the command exits 2).
std::optional<dsl::LoadResult> load_to_run(const std::filesystem::path& file, const CommonOptions& options,
                                           const PluginRegistry& plugins);

/// The task a run of `file` runs: the one named, else the file's only one; null, with the reason
/// printed (no such task, with a suggestion; none; several), otherwise.
const Task* task_to_run(const dsl::Program& program, const std::filesystem::path& file, const std::string& task_name);

int check(const std::vector<std::filesystem::path>& files, const CommonOptions& options);
int list(const std::vector<std::filesystem::path>& files, const CommonOptions& options);
/// lamrun show ACTION: the action in words, or with `json` as one JSON object (docs/learning.md).
int show(const std::string& action, const std::vector<std::filesystem::path>& files, const CommonOptions& options,
         bool json = false);
int fsm(const std::string& action, bool dot, const std::vector<std::filesystem::path>& files,
        const CommonOptions& options);
/// The options only a run uses.
struct RunOptions {
  std::string backend = "ode";
  std::string out;    ///< --out; default lam-out/<task>-<timestamp>/
  unsigned seed = 1;
  bool seed_given = false;
  bool json = false;
  bool png = false;   ///< --png: the plots as PNG too
};

/// The seed a run's world takes: --seed, else the scene's `seed`, else 1.
unsigned run_seed(const Scene& scene, const RunOptions& options);

/// What a caller of run() may follow (lamrun view --live): the run's own settings hooks, and the
/// output directory once everything is written.
struct RunHooks {
  /// Once the task, robot and seed are known, before the first step.
  std::function<void(const std::string& task, const std::string& robot, unsigned seed)> on_start;
  std::function<void(const ActionResult&)> on_action;
  std::function<void(const Trace&)> on_sample;
  std::function<void(const Trace&, const TaskResult&, const std::filesystem::path& out)> on_end;
  /// Which robot the task runs on, once the file is loaded and before anything is built: given
  /// the program, the robot --robot or the scene names, and whether --robot named it, the robot to
  /// use; std::invalid_argument refuses the run (exit 2 with its message).
  std::function<std::string(const dsl::Program&, const std::string& robot, bool named)> robot;
  /// Who performs the primitives: given the robot's, the factory the run uses instead (lamrun
  /// demonstrate: a simulated operator's).
  std::function<PrimitiveFactory(PrimitiveFactory robot)> performer;
};

/// lamrun plan: the shortest plan to a goal from its scene (docs/planning.md).
struct PlanOptions {
  std::vector<std::string> actions;  ///< --actions ID,...: the operators; empty: every action of the ontology
  int max_length = 6;   ///< --max-length: the longest plan searched for
  std::filesystem::path pddl;  ///< --pddl DIR: also write domain.pddl and problem.pddl there
  bool run = false;            ///< --run: execute the plan in the simulation, planning again after a failure
  int max_failures = 3;        ///< --max-failures: failed steps before --run gives up
  std::string teacher;         ///< --teacher FILE (invocations one a line, or an .act file's own task) or - (the terminal)
  std::filesystem::path learn; ///< --learn FILE: the preconditions learned, appended as `pre ACTION { … }`
  std::vector<std::filesystem::path> affordances;  ///< --affordances: the campaign evidence typing reads
};
int plan(const std::filesystem::path& file, const std::string& goal, const PlanOptions& options, const CommonOptions& common,
         const RunOptions& run_options);

int plugins(const CommonOptions& options);
/// lamrun plot RUN_DIR: renders the run's timeline.svg and trajectory.svg to PNG beside them.
int plot_pngs(const std::filesystem::path& run_dir);
int run(const std::filesystem::path& file, const std::string& task, const CommonOptions& options,
        const RunOptions& run_options, const RunHooks& hooks = {});

/// lamrun FILE.act [TASK] --in SCENE (docs/replacement.md): the task run in another scene, the
/// objects it lacks replaced (thesis 4.3).
struct ReplaceOptions {
  std::string scene;                                 ///< --in
  std::vector<std::filesystem::path> affordances;    ///< --affordances: the campaign evidence
};
int run_in_scene(const std::filesystem::path& file, const std::string& task, const ReplaceOptions& options,
                 const CommonOptions& common, const RunOptions& run_options);

/// lamrun demonstrate FILE.act [TASK] --operator NAME (docs/learning.md): the task performed
/// by a simulated human operator, recorded for lamrun learn.
struct DemonstrateOptions {
  std::string operator_name = "kinesthetic";
};
int demonstrate(const std::filesystem::path& file, const std::string& task, const CommonOptions& options,
                const RunOptions& run_options, const DemonstrateOptions& demonstrate_options);

/// lamrun bench FILE.act [CAMPAIGN] (docs/campaigns.md).
struct BenchOptions {
  std::string campaign;
  int jobs = 0;             ///< parallel trials; 0: every core
  int trials = 0;           ///< per case; 0: the campaign's
  std::optional<int> retries;  ///< recoveries a trial may make; unset: the campaign's
  std::optional<unsigned> seed;
  double trial_timeout = 600;  ///< wall seconds a trial may take before it is killed
  bool slurm = false;          ///< submit the trials as a Slurm job array and merge when it ends
  int chunk = 0;               ///< --slurm: trials per array task (0: 10)
  std::string partition;       ///< --slurm: the partition, else the cluster's default
  std::string merge;           ///< --merge DIR: the outputs of a campaign's directory, from its trials
};
int bench(const std::filesystem::path& file, const CommonOptions& options, const RunOptions& run_options,
          const BenchOptions& bench_options);

/// lamrun adt check FILE...: reads each action data table strictly (docs/adt.md); 0 when all are
/// sound, 2 when any is not, each error named.
int adt_check(const std::vector<std::filesystem::path>& files, bool quiet);
/// lamrun adt list DIR...: the ADTs in the folders (a database) and below, one a line: action,
/// objects, outcome, source. Broken files are named on stderr and make the exit 2.
int adt_list(const std::vector<std::filesystem::path>& dirs);

/// lamrun compile "INSTRUCTION" --scene FILE.act[:SCENE] --adt-db DIR... (docs/compilation.md).
struct CompileOptions {
  std::string instruction;
  std::string scene;                            ///< FILE.act or FILE.act:SCENE
  std::vector<std::filesystem::path> databases; ///< --adt-db, folders of ADTs
  std::filesystem::path output;                 ///< -o; default OUT/compiled.act
  bool run = false;                             ///< --run: execute the compiled task
  int attempts = 5;                             ///< --attempts: runs, each failure moving a column to its next candidates
  bool store = true;                            ///< store the executed ADTs in the first database (--no-store: not)
};
int compile(const CompileOptions& options, const CommonOptions& common, const RunOptions& run_options);

/// lamrun learn REC... --name ID (docs/learning.md).
struct LearnOptions {
  std::vector<std::filesystem::path> recordings;  ///< CSV files, or run directories holding trace.csv
  std::string name;                               ///< the learned action's id
  std::filesystem::path output;                   ///< -o; default ID.act
  std::vector<std::filesystem::path> truth;       ///< --truth, one per recording: truth.json or a run's trace
  std::filesystem::path plots;                    ///< --out DIR: the segmentation and measures SVGs
  std::string compare;                            ///< --compare ACTION; default the first with the learned SEC
  std::optional<std::filesystem::path> topics;    ///< --topics: a bag's topics (docs/learning.md)
  bool quiet = false;
};
int learn(const LearnOptions& options, const CommonOptions& common);

/// lamrun view RUN_DIR: serves the run directory on `host`:`port` (0: a free port) until Ctrl-C.
struct ViewOptions {
  std::string host = "127.0.0.1";
  int port = 0;
  bool live = false;     ///< view --live FILE.act [TASK]: run the task and stream it
  double speed = 1.0;    ///< --live: simulated seconds per wall second (0: as fast as it runs)
};
int view(const std::filesystem::path& run_dir, const ViewOptions& options);
int view_live(const std::filesystem::path& file, const std::string& task, const CommonOptions& options,
              const RunOptions& run_options, const ViewOptions& view_options);

}  // namespace lam::tools
