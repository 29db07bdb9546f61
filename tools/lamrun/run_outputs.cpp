#include "run_outputs.hpp"

#include <fstream>
#include <iostream>

#include <fmt/format.h>

#include "commands.hpp"
#include "plots.hpp"
#include "replay.hpp"
#include "sec_json.hpp"
#include "lam/adt/adt_from_run.hpp"
#include "lam/adt/adt_xml.hpp"

namespace lam::tools {

RunWorld open_world(const PluginRegistry& registry, const std::string& backend, const Scene& scene,
                    const ClassLibrary& classes, const RobotDecl& placed, unsigned seed) {
  RunWorld world;
  world.backend = registry.create_as<Backend>(ComponentKind::backend, backend);
  world.backend->load({&scene, &classes, &placed, seed});
  world.sensors.grasped = registry.create_as<Sensor>(ComponentKind::sensor, "grasped");
  world.sensors.contact_z = registry.create_as<Sensor>(ComponentKind::sensor, "contact_z");
  world.sensors.grasped->configure(placed);
  world.sensors.contact_z->configure(placed);
  return world;
}

nlohmann::json report_json(const TaskResult& r, const RunIdentity& who, double wall) {
  nlohmann::json actions = nlohmann::json::array();
  for (const ActionResult& a : r.actions) {
    nlohmann::json recoveries = nlohmann::json::array();
    for (const Recovery& rec : a.recoveries)
      recoveries.push_back({{"column", rec.column}, {"cause", rec.cause}, {"resumed_at", rec.resumed_at}});
    actions.push_back({{"index", a.index},
                       {"action", a.action},
                       {"bindings", a.bindings},
                       {"outcome", a.outcome},
                       {"reason", a.reason.empty() ? nlohmann::json(nullptr) : nlohmann::json(a.reason)},
                       {"columns", a.columns},
                       {"column_reached", a.outcome == "not_run" ? 0 : a.column_reached},
                       {"retries", a.recoveries.size()},
                       {"recoveries", recoveries},
                       {"t_start", a.t_start},
                       {"t_end", a.t_end},
                       {"sec_expected", sec_json(a.sec_expected)},
                       {"sec_observed", a.outcome == "not_run" ? nlohmann::json(nullptr) : sec_json(a.sec_observed)},
                       {"sec_match", a.sec_match}});
  }
  nlohmann::json faults = nlohmann::json::array();
  for (const AppliedFault& f : r.faults)
    faults.push_back({{"t", f.t}, {"action", f.action}, {"column", f.column}, {"operation", f.operation}});
  return {{"task", r.task},
          {"file", who.file},
          {"seed", who.seed},
          {"backend", who.backend},
          {"outcome", r.interrupted ? "interrupted" : r.success ? "success" : "failure"},
          {"reason", r.reason.empty() ? nlohmann::json(nullptr) : nlohmann::json(r.reason)},
          {"sim_time", r.sim_time},
          {"wall_time", wall},
          {"real_time_factor", wall > 0 ? r.sim_time / wall : 0.0},
          {"interrupted", r.interrupted},
          {"actions", actions},
          {"faults", faults}};
}

bool write_run_outputs(const std::filesystem::path& out, const nlohmann::json& report, const Trace& trace,
                       const TaskResult& result, const RunIdentity& who, const RobotDecl& placed, const Scene& scene,
                       bool png) {
  std::error_code ec;
  std::filesystem::create_directories(out, ec);
  if (ec) {
    std::cerr << fmt::format("lamrun: cannot create {}: {}\n", out.string(), ec.message());
    return false;
  }
  std::ofstream(out / "report.json") << report.dump(2) << "\n";
  std::ofstream csv(out / "trace.csv");
  trace.write_csv(csv);
  if (!trace.samples().empty()) {
    plots::write(trace, result, {placed.base(), placed.reach()}, out);
    if (png && plot_pngs(out) != 0) return false;
  }
  replay::write(trace, result, {who.file, who.robot, who.backend, who.seed}, out);
  // One action data table per executed action (thesis 3.3.1; docs/adt.md).
  for (const ActionResult& a : result.actions) {
    if (a.outcome == "not_run") continue;
    try {
      adt::write_adt(out / "adt" / fmt::format("{:02}_{}.xml", a.index, a.action), adt::adt_of(a, scene, who.robot, "../trace.csv"));
    } catch (const adt::AdtError& e) {
      std::cerr << "lamrun: " << e.what() << "\n";
      return false;
    }
  }
  return true;
}

}  // namespace lam::tools
