#include "bag_recording.hpp"

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <fmt/format.h>

extern char** environ;

namespace lam::tools {

namespace {

namespace fs = std::filesystem;

/// The converter: beside the sources while developing, in the share folder once installed.
std::optional<fs::path> converter() {
  std::vector<fs::path> candidates{fs::path(LAM_SOURCE_DIR) / "tools" / "ros" / "lam_bag_to_recording.py"};
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (!ec) candidates.push_back(exe.parent_path().parent_path() / "share" / "lam" / "lam_bag_to_recording.py");
  candidates.push_back(fs::path(LAM_SHARE_DIR) / "lam_bag_to_recording.py");
  for (const fs::path& c : candidates)
    if (fs::exists(c)) return c;
  return std::nullopt;
}

/// Debian's python3, where python3-rosbag installs (another python3 first on PATH, a virtual
/// environment's, would not have it).
std::string python() { return fs::exists("/usr/bin/python3") ? "/usr/bin/python3" : "python3"; }

/// A fresh folder under the system's temporary one, removed when it goes.
struct TemporaryFolder {
  fs::path path;
  TemporaryFolder() {
    std::string pattern = (fs::temp_directory_path() / "lam-bag-XXXXXX").string();
    if (!::mkdtemp(pattern.data())) throw learning::RecordingError("cannot make a temporary folder for the bag's recording");
    path = pattern;
  }
  ~TemporaryFolder() {
    std::error_code ec;
    fs::remove_all(path, ec);
  }
};

}  // namespace

learning::Recording read_bag(const fs::path& bag, const std::optional<fs::path>& topics) {
  const std::optional<fs::path> script = converter();
  if (!script)
    throw learning::RecordingError(fmt::format("{}: lam_bag_to_recording.py, which reads bags, is not installed", bag.string()));
  if (!fs::exists(bag)) throw learning::RecordingError(fmt::format("{}: cannot be read", bag.string()));
  const TemporaryFolder dir;
  const fs::path csv = dir.path / "recording.csv", errors = dir.path / "errors.txt";
  std::vector<std::string> args{python(), script->string(), bag.string(), csv.string()};
  if (topics) args.push_back(topics->string());
  std::vector<char*> argv;
  for (std::string& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  posix_spawn_file_actions_t files;
  posix_spawn_file_actions_init(&files);
  posix_spawn_file_actions_addopen(&files, STDERR_FILENO, errors.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  pid_t pid = 0;
  const int spawned = posix_spawnp(&pid, argv[0], &files, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&files);
  if (spawned != 0)
    throw learning::RecordingError(fmt::format("{}: reading a bag needs python3 with Debian's python3-rosbag", bag.string()));
  int status = 0;
  ::waitpid(pid, &status, 0);
  std::ifstream err(errors);
  std::stringstream said;
  said << err.rdbuf();
  std::string message = said.str();
  while (!message.empty() && message.back() == '\n') message.pop_back();
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) {
    if (message.find("No module named 'rosbag'") != std::string::npos || message.find("No module named") != std::string::npos)
      throw learning::RecordingError(fmt::format("{}: reading a bag needs Debian's python3-rosbag and the message "
                                                 "packages (apt-get install python3-rosbag python3-geometry-msgs "
                                                 "python3-sensor-msgs python3-std-msgs python3-tf2-msgs)", bag.string()));
    // The converter's own messages name the bag (or the mapping file) already.
    throw learning::RecordingError(message.empty() ? fmt::format("{}: the bag could not be converted", bag.string()) : message);
  }
  std::ifstream in(csv);
  learning::Recording r = learning::read_recording(in, bag.string());
  r.path = bag;
  return r;
}

}  // namespace lam::tools
