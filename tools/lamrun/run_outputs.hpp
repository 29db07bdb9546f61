#pragma once
// What a run needs and what it leaves (docs/output.md), shared by lamrun FILE.act and lamrun plan
// --run: the world the scene is loaded into with the robot's sensors, and report.json,
// trace.csv, the plots, replay.html and the action data tables written at the end.

#include <filesystem>
#include <memory>
#include <string>

#include <nlohmann/json.hpp>

#include "lam/core/backend.hpp"
#include "lam/core/plugin_registry.hpp"
#include "lam/core/task_runner.hpp"

namespace lam::tools {

/// The scene loaded into a backend, with the grasped and contact_z sensors configured for the robot.
struct RunWorld {
  std::shared_ptr<Backend> backend;
  SensorSet sensors;
};

/// Throws what the plugins throw (an unknown backend, a scene the backend refuses).
RunWorld open_world(const PluginRegistry& registry, const std::string& backend, const Scene& scene,
                    const ClassLibrary& classes, const RobotDecl& placed, unsigned seed);

/// Who ran what, for the report and the replay page.
struct RunIdentity {
  std::string file;
  std::string robot;
  std::string backend;
  unsigned seed = 1;
};

/// report.json's object (docs/output.md).
nlohmann::json report_json(const TaskResult& result, const RunIdentity& who, double wall);

/// Writes the run's outputs into `out` (created): report.json (`report`), trace.csv, the plots
/// (with `png`, as PNG too), replay.html and adt/. Prints why and returns false where it cannot.
bool write_run_outputs(const std::filesystem::path& out, const nlohmann::json& report, const Trace& trace,
                       const TaskResult& result, const RunIdentity& who, const RobotDecl& placed, const Scene& scene,
                       bool png);

}  // namespace lam::tools
