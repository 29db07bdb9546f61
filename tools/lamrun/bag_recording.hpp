#pragma once
// ROS 1 bags as recordings (docs/learning.md, "ROS bags"): lamrun learn has
// tools/ros/lam_bag_to_recording.py, which reads the bag with Debian's python3-rosbag, write the
// recording as CSV, and reads that.

#include <filesystem>
#include <optional>

#include "lam/learning/recording.hpp"

namespace lam::tools {

/// The recording in a bag, its topics as `topics` (a JSON mapping file) names them, or by the
/// defaults. Throws learning::RecordingError naming the bag and what is wrong (no mapped topic,
/// no converter, no python3-rosbag).
learning::Recording read_bag(const std::filesystem::path& bag, const std::optional<std::filesystem::path>& topics);

}  // namespace lam::tools
