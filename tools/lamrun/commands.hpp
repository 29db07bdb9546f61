#pragma once
// The lamrun commands (docs/architecture.md). Each returns the process exit code:
// 0 success, 1 an action failed or a checked file has errors, 2 the input or the set-up is wrong.

#include <filesystem>
#include <string>
#include <vector>

#include "lam/core/plugin_registry.hpp"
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

int check(const std::vector<std::filesystem::path>& files, const CommonOptions& options);
int list(const std::vector<std::filesystem::path>& files, const CommonOptions& options);
int show(const std::string& action, const std::vector<std::filesystem::path>& files, const CommonOptions& options);
int fsm(const std::string& action, bool dot, const std::vector<std::filesystem::path>& files,
        const CommonOptions& options);
/// The options only a run uses.
struct RunOptions {
  std::string backend = "ode";
  std::string out;    ///< --out; default lam-out/<task>-<timestamp>/
  unsigned seed = 1;
  bool seed_given = false;
  bool json = false;
};

int plugins(const CommonOptions& options);
int run(const std::filesystem::path& file, const std::string& task, const CommonOptions& options,
        const RunOptions& run_options);

}  // namespace lam::tools
