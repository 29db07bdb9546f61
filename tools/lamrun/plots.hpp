#pragma once
// The plots a run leaves (docs/output.md), as SVG that any browser shows:
//
// - timeline.svg, the layout of thesis Figures 2.18 and 2.23: end-effector position with the
//   running primitive's goal as markers; tactile pads; the external force along z with the
//   contact_z flag shaded; each action's SEC rows over time, coloured by the monitored relation
//   (blue T, yellow N, grey A or don't care); action intervals marked and named.
// - trajectory.svg, thesis Figure 2.20: the end-effector path in an isometric view with the
//   objects where they started (hollow) and ended (filled).
//
// Every series is an element with an id (ee_x, ee_y, ee_z, goal, tactile_0 …, force_z,
// contact_z, sec_ACTION_ROW, trajectory, object_NAME) so tests and scripts can find it.

#include <filesystem>
#include <string>

#include "lam/core/task_runner.hpp"
#include "lam/core/trace.hpp"

namespace lam::plots {

std::string timeline_svg(const Trace& trace, const TaskResult& result);
std::string trajectory_svg(const Trace& trace);

/// Writes timeline.svg and trajectory.svg into `dir`.
void write(const Trace& trace, const TaskResult& result, const std::filesystem::path& dir);

}  // namespace lam::plots
