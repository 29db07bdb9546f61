#pragma once
// The plots a run leaves (docs/output.md), as SVG that any browser shows, and as PNG on request:
//
// - timeline.svg, the layout of thesis Figures 2.18 and 2.23: end-effector position with the
//   running primitive's goal as markers; tactile pads; the external force along z with the
//   contact_z flag shaded; each action's SEC rows over time, coloured by the monitored relation
//   (blue T, yellow N, grey A or don't care), labelled with roles and objects, with the SEC's
//   column changes ticked; action intervals named; recoveries and faults marked. Every series has
//   a legend above its panel, off the data; time runs from 0 s with round ticks.
// - trajectory.svg, thesis Figure 2.20 as two views fitted to everything drawn: from above (x, y)
//   and from the side (x, z), in metres from the robot's base, with the table's edges, the base
//   and its reach circle, the end-effector path, and each object (cut pieces included) in its
//   class's colour where it started (hollow) and ended (filled).
//
// Every series is an element with an id (ee_x, ee_y, ee_z, goal, tactile_0 …, force_z,
// contact_z, sec_ACTION_ROW, sec_columns_ACTION, recovery_N, fault_N, legend_PANEL, trajectory,
// object_NAME, table, base, reach) so tests and scripts can find it.

#include <filesystem>
#include <string>

#include <Eigen/Core>

#include "lam/core/task_runner.hpp"
#include "lam/core/trace.hpp"

namespace lam::plots {

/// What the trajectory draws besides the trace: the robot's base and reach (0: none drawn).
struct RobotPlace {
  Eigen::Vector3d base = Eigen::Vector3d::Zero();
  double reach = 0.0;
};

std::string timeline_svg(const Trace& trace, const TaskResult& result);
std::string trajectory_svg(const Trace& trace, const RobotPlace& robot = {});

/// Writes timeline.svg and trajectory.svg into `dir`.
void write(const Trace& trace, const TaskResult& result, const RobotPlace& robot, const std::filesystem::path& dir);

/// Renders an SVG file to PNG with librsvg at `scale` times its size; "" on success, else why not.
std::string render_png(const std::filesystem::path& svg, const std::filesystem::path& png, double scale = 1.5);

}  // namespace lam::plots
