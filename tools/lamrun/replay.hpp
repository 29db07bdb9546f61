#pragma once
// replay.html (docs/output.md): one self-contained page that replays a run in 3-D — the bodies of
// the simulation as they moved, the action, its SEC column and primitive, the relations as the SEC
// table with the current column highlighted, the grasped and contact flags, and markers where
// columns change, recoveries happen and faults fire. three.js (Debian's libjs-three) is inlined,
// so the page works from disk with no network and no server.
//
// The trace is packed into the page: per sample the time (ms), the end effector (0.1 mm) and
// every present body's pose (0.1 mm, quaternions in 1/32767), each as the change from the
// sample before, zigzag varints, then zlib and base64. The page inflates it with the browser's
// DecompressionStream.

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "lam/core/task_runner.hpp"
#include "lam/core/trace.hpp"

namespace lam::replay {

/// What the page says about the run besides the trace.
struct RunInfo {
  std::string file, robot, backend;
  unsigned seed = 1;
  bool live = false;  ///< served by `lamrun view --live`: the page takes its samples from the server
};

/// Units of the packed values.
inline constexpr double kPositionUnit = 1e-4;    ///< m
inline constexpr double kQuaternionUnit = 32767;  ///< per unit component

/// One invocation as the page shows it: its SEC rows with the objects bound, and what was observed
/// of each row in the trace (nothing when `trace` is null: a live run fills it in).
nlohmann::json action_json(const ActionResult& action, const Trace* trace);
/// One body as the page draws it, present from sample `first` to `last`.
nlohmann::json body_json(int id, const ViewBody& body, std::size_t first, std::size_t last);
/// The markers of the time slider: where actions start, columns change, recoveries begin, faults fire.
nlohmann::json markers_json(const Trace& trace, const TaskResult& result);
/// Appends the markers sample `s` makes after `before` (null for the first): an action starting
/// (named from `actions`), a column changing, a recovery beginning.
void add_sample_markers(nlohmann::json& out, const TraceSample* before, const TraceSample& s,
                        const std::vector<ActionResult>& actions);

/// The bodies of the trace with the sample range each is present in, and its shapes.
nlohmann::json bodies_json(const Trace& trace);
/// The packed samples (before zlib): see the header comment.
std::vector<std::uint8_t> pack_samples(const Trace& trace);
/// Everything the page draws from, as one JSON object (docs/output.md, "replay.html").
nlohmann::json replay_json(const Trace& trace, const TaskResult& result, const RunInfo& info);
/// The whole page.
std::string replay_html(const Trace& trace, const TaskResult& result, const RunInfo& info);
/// Writes DIR/replay.html.
void write(const Trace& trace, const TaskResult& result, const RunInfo& info, const std::filesystem::path& dir);

/// zlib (RFC 1950) and base64, as the page reads them; exposed for tests.
std::vector<std::uint8_t> deflate(const std::vector<std::uint8_t>& bytes);
std::vector<std::uint8_t> inflate(const std::vector<std::uint8_t>& bytes);
std::string base64(const std::vector<std::uint8_t>& bytes);

}  // namespace lam::replay
