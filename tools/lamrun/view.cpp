// lamrun view RUN_DIR and lamrun view --live FILE.act (docs/output.md, "Watching a run"): a small
// HTTP server (cpp-httplib) on 127.0.0.1 that serves a run directory, or runs a task and streams
// its samples to the replay page as server-sent events while it runs.

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <csignal>
#include <fstream>
#include <iostream>
#include <mutex>
#include <set>
#include <sstream>
#include <thread>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "commands.hpp"
#include "replay.hpp"

// Last: it brings <resolv.h>, whose `_res` macro breaks Eigen's headers if they come after it.
#include <httplib.h>

namespace lam::tools {

namespace {

namespace fs = std::filesystem;

std::atomic<bool> g_view_stop{false};
void on_view_interrupt(int) { g_view_stop = true; }

std::string content_type(const fs::path& file) {
  const std::string ext = file.extension().string();
  if (ext == ".html") return "text/html; charset=utf-8";
  if (ext == ".json") return "application/json";
  if (ext == ".csv") return "text/csv; charset=utf-8";
  if (ext == ".svg") return "image/svg+xml";
  if (ext == ".png") return "image/png";
  return "application/octet-stream";
}

/// Serves a regular file under `root`; 403 for a path that leads outside it, 404 for none.
void serve_file(const fs::path& root, const httplib::Request& req, httplib::Response& res) {
  std::string rel = req.path;
  while (!rel.empty() && rel.front() == '/') rel.erase(rel.begin());
  if (rel.empty()) rel = "replay.html";
  std::error_code ec;
  const fs::path file = fs::weakly_canonical(root / rel, ec);
  const auto [r, f] = std::mismatch(root.begin(), root.end(), file.begin(), file.end());
  if (ec || r != root.end()) {
    res.status = 403;
    res.set_content(fmt::format("{} is outside the run directory\n", req.path), "text/plain");
    return;
  }
  if (!fs::is_regular_file(file, ec)) {
    res.status = 404;
    res.set_content(fmt::format("{}: no such file in the run directory\n", req.path), "text/plain");
    return;
  }
  std::ifstream in(file, std::ios::binary);
  std::ostringstream body;
  body << in.rdbuf();
  res.set_content(body.str(), content_type(file));
}

/// Binds the server, says where, and serves until Ctrl-C (or SIGTERM).
int serve(httplib::Server& server, const ViewOptions& options, const std::string& what,
          const std::function<void()>& while_serving = {}) {
  // SO_REUSEADDR only: cpp-httplib's default also sets SO_REUSEPORT, with which a second server
  // on a port in use would share it silently instead of being refused.
  server.set_socket_options([](socket_t sock) {
    int yes = 1;
    ::setsockopt(sock, SOL_SOCKET, SO_REUSEADDR, &yes, sizeof yes);
  });
  const int port = options.port == 0 ? server.bind_to_any_port(options.host)
                                     : (server.bind_to_port(options.host, options.port) ? options.port : -1);
  if (port < 0) {
    std::cerr << fmt::format("lamrun view: cannot listen on {}:{} (in use, or not an address of this machine)\n",
                             options.host, options.port);
    return 2;
  }
  std::cout << fmt::format("lamrun view: {} at http://{}:{}/ (Ctrl-C stops)", what, options.host, port) << std::endl;
  g_view_stop = false;
  std::signal(SIGINT, on_view_interrupt);
  std::signal(SIGTERM, on_view_interrupt);
  std::thread listener([&] { server.listen_after_bind(); });
  std::thread stopper([&] {
    while (!g_view_stop) std::this_thread::sleep_for(std::chrono::milliseconds(100));
    server.stop();
  });
  if (while_serving) while_serving();
  stopper.join();
  listener.join();
  std::signal(SIGINT, SIG_DFL);
  std::signal(SIGTERM, SIG_DFL);
  std::cout << "lamrun view: stopped" << std::endl;
  return 0;
}

/// A live run's events for the page, kept from the start so that a page opened late (or
/// reloaded) sees the whole run: `body` (a new body's shapes), `action` (an invocation starts),
/// `sample` (one trace sample) and `end` (the outcome and the run's markers).
class LiveStream {
 public:
  void push(const std::string& event, const nlohmann::json& data) {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      events_.push_back(fmt::format("event: {}\ndata: {}\n\n", event, data.dump()));
      if (event == "end") ended_ = true;
    }
    changed_.notify_all();
  }
  /// Writes the events from `next` on; false when the stream has ended and all were written.
  /// What is pending goes out in one write, outside the lock: a page that opens late gets the
  /// backlog at once, and a slow page never holds up the run's push().
  bool write_from(std::size_t& next, httplib::DataSink& sink) {
    std::string pending;
    bool more = true;
    {
      std::unique_lock<std::mutex> lock(mutex_);
      changed_.wait_for(lock, std::chrono::milliseconds(200), [&] { return next < events_.size() || g_view_stop; });
      for (; next < events_.size(); ++next) pending += events_[next];
      more = !(ended_ || g_view_stop);
    }
    if (!pending.empty() && !sink.write(pending.data(), pending.size())) return false;
    return more;
  }
  void set_page(std::string page) {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      page_ = std::move(page);
    }
    changed_.notify_all();
  }
  /// The live page, once the run has started (waiting up to 10 s for it).
  std::string page() {
    std::unique_lock<std::mutex> lock(mutex_);
    changed_.wait_for(lock, std::chrono::seconds(10), [&] { return !page_.empty(); });
    return page_;
  }
  void set_out(const fs::path& out) {
    std::lock_guard<std::mutex> lock(mutex_);
    out_ = out;
  }
  fs::path out() {
    std::lock_guard<std::mutex> lock(mutex_);
    return out_;
  }

 private:
  std::mutex mutex_;
  std::condition_variable changed_;
  std::vector<std::string> events_;
  bool ended_ = false;
  std::string page_;
  fs::path out_;
};

}  // namespace

int view(const fs::path& run_dir, const ViewOptions& options) {
  std::error_code ec;
  const fs::path root = fs::canonical(run_dir, ec);
  if (ec || !fs::is_directory(root)) {
    std::cerr << fmt::format("lamrun view: {} is not a directory\n", run_dir.string());
    return 2;
  }
  if (!fs::exists(root / "replay.html"))
    std::cerr << fmt::format("lamrun view: warning: {} has no replay.html (is it a run directory?)\n", run_dir.string());
  httplib::Server server;
  server.Get(".*", [&](const httplib::Request& req, httplib::Response& res) { serve_file(root, req, res); });
  return serve(server, options, fmt::format("serving {}", root.string()));
}

int view_live(const fs::path& file, const std::string& task, const CommonOptions& options, const RunOptions& run_options,
              const ViewOptions& view_options) {
  LiveStream stream;
  httplib::Server server;
  server.Get("/", [&](const httplib::Request&, httplib::Response& res) {
    const std::string page = stream.page();
    if (page.empty()) {
      res.status = 503;
      res.set_content("the run has not started\n", "text/plain");
      return;
    }
    res.set_content(page, "text/html; charset=utf-8");
  });
  server.Get("/events", [&](const httplib::Request&, httplib::Response& res) {
    auto next = std::make_shared<std::size_t>(0);
    res.set_header("Cache-Control", "no-cache");
    res.set_chunked_content_provider("text/event-stream", [&stream, next](std::size_t, httplib::DataSink& sink) {
      if (!stream.write_from(*next, sink)) sink.done();
      return true;
    });
  });
  server.Get(".*", [&](const httplib::Request& req, httplib::Response& res) {
    const fs::path out = stream.out();
    if (out.empty()) {
      res.status = 404;
      res.set_content("the run's files are written when it ends\n", "text/plain");
      return;
    }
    serve_file(fs::canonical(out), req, res);
  });

  // The run's side: bodies as they first appear, each sample, each invocation, and the end.
  std::set<int> sent;
  std::vector<ActionResult> actions;
  std::chrono::steady_clock::time_point wall_start;
  RunHooks hooks;
  hooks.on_start = [&](const std::string& task_name, const std::string& robot, unsigned seed) {
    TaskResult empty;
    empty.task = task_name;
    stream.set_page(replay::replay_html(Trace{}, empty, {file.string(), robot, run_options.backend, seed, true}));
    wall_start = std::chrono::steady_clock::now();
  };
  hooks.on_action = [&](const ActionResult& a) {
    actions.push_back(a);
    stream.push("action", replay::action_json(a, nullptr));
  };
  hooks.on_sample = [&](const Trace& trace) {
    const std::size_t i = trace.samples().size() - 1;
    const TraceSample& s = trace.samples().back();
    for (const ViewPose& p : s.bodies)
      if (sent.insert(p.id).second) stream.push("body", replay::body_json(p.id, trace.bodies().at(p.id), i, i));
    nlohmann::json poses = nlohmann::json::array();
    for (const ViewPose& p : s.bodies) {
      const Eigen::Quaterniond& q = p.orientation;
      poses.push_back({p.id, p.position.x(), p.position.y(), p.position.z(), q.w(), q.x(), q.y(), q.z()});
    }
    nlohmann::json rows = nlohmann::json::array(), markers = nlohmann::json::array();
    for (const ActionResult& a : actions) {
      if (a.index != s.action) continue;
      for (const SecRow& row : a.sec_expected.rows()) {
        auto it = s.relations.find(relation_key(a.object(row.pair.a), a.object(row.pair.b)));
        rows.push_back(std::string(1, to_char(it == s.relations.end() ? Rel::A : it->second)));
      }
    }
    replay::add_sample_markers(markers, i > 0 ? &trace.samples()[i - 1] : nullptr, s, actions);
    nlohmann::json goal = s.goal ? nlohmann::json{s.goal->x(), s.goal->y(), s.goal->z()} : nlohmann::json(nullptr);
    stream.push("sample", {{"t", s.t},
                           {"ee", {s.ee.position.x(), s.ee.position.y(), s.ee.position.z()}},
                           {"poses", poses},
                           {"action", s.action},
                           {"column", s.column},
                           {"primitive", s.primitive},
                           {"grasped", s.grasped},
                           {"contact_z", s.contact_z},
                           {"goal", goal},
                           {"rows", rows},
                           {"markers", markers}});
    // Paced: simulated time runs at `speed` times the wall clock, as a robot would move.
    if (view_options.speed > 0)
      std::this_thread::sleep_until(wall_start + std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                                                     std::chrono::duration<double>(s.t / view_options.speed)));
  };
  hooks.on_end = [&](const Trace& trace, const TaskResult& result, const fs::path& out) {
    nlohmann::json actions_done = nlohmann::json::array();
    for (const ActionResult& a : result.actions) actions_done.push_back(replay::action_json(a, &trace));
    stream.set_out(out);
    stream.push("end", {{"outcome", result.success ? "success" : "failure"},
                        {"reason", result.reason},
                        {"sim_time", result.sim_time},
                        {"actions", actions_done},
                        {"markers", replay::markers_json(trace, result)},
                        {"out", out.string()}});
  };

  int code = 0;
  const int served = serve(server, view_options, fmt::format("running {} live", file.string()), [&] {
    code = run(file, task, options, run_options, hooks);
    std::signal(SIGINT, on_view_interrupt);  // the run had its own: Ctrl-C ends a run, then the server
    if (!g_view_stop)
      std::cout << fmt::format("lamrun view: the run has ended (exit {}); still serving (Ctrl-C stops)", code) << std::endl;
    if (code == 2) g_view_stop = true;  // it could not start: nothing to watch
  });
  return served != 0 ? served : code;
}

}  // namespace lam::tools
