// replay.html in a real browser (docs/output.md): headless Chromium (Debian's chromium, software
// WebGL) opens a run's page from disk and the tests read what it shows — the state the page
// publishes in #lam-state, the side panel, and screenshots of the canvas.

#include <gtest/gtest.h>
#include <png.h>
#include <unistd.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <fmt/format.h>
#include <nlohmann/json.hpp>

namespace lam {
namespace {

namespace fs = std::filesystem;

struct Output {
  int rc = -1;
  std::string text;
};

Output shell(const std::string& command) {
  Output out;
  FILE* pipe = ::popen((command + " 2>/dev/null").c_str(), "r");
  if (!pipe) return out;
  std::array<char, 4096> buf{};
  while (std::size_t n = std::fread(buf.data(), 1, buf.size(), pipe)) out.text.append(buf.data(), n);
  out.rc = ::pclose(pipe);
  return out;
}

constexpr int kWidth = 1280, kHeight = 760;  // the window; the canvas is left of the 360 px panel
constexpr int kCanvasWidth = kWidth - 360, kCanvasHeight = kHeight - 60;

class ReplayInBrowser : public ::testing::Test {
 protected:
  void SetUp() override {
    char dir[] = "/tmp/lam-replay-test-XXXXXX";
    ASSERT_NE(::mkdtemp(dir), nullptr);
    tmp_ = dir;
    ASSERT_EQ(shell("command -v chromium").rc, 0) << "chromium is missing: scripts/install-deps.sh installs it";
  }
  void TearDown() override { fs::remove_all(tmp_); }

  /// Runs lamrun on a file; the run's directory.
  fs::path run(const std::string& name, const std::string& args) {
    const fs::path out = tmp_ / name;
    const Output r = shell(fmt::format("{} --quiet --out {} {}", LAM_LAMRUN, out.string(), args));
    EXPECT_TRUE(fs::exists(out / "replay.html")) << "lamrun " << args << " wrote no replay.html (exit " << r.rc << ")";
    return out;
  }

  std::string chromium(const std::string& what, const std::string& url, double t) {
    // A profile per call: tests may run side by side.
    const fs::path profile = tmp_ / fmt::format("profile-{}", calls_++);
    return fmt::format("timeout 120 chromium --headless --no-sandbox --use-gl=swiftshader --enable-unsafe-swiftshader "
                       "--user-data-dir={} --window-size={},{} --virtual-time-budget=15000 {} '{}#t={}'",
                       profile.string(), kWidth, kHeight, what, url, t);
  }
  static std::string file_url(const fs::path& run_dir) { return "file://" + fs::absolute(run_dir / "replay.html").string(); }

  /// The page's DOM once it has settled at time t. A headless Chromium that fails to start or
  /// dumps before the page has run (seen once in many runs on a loaded machine) is tried once
  /// more; a page that runs and reports errors is not.
  std::string dom(const std::string& url, double t) {
    Output r = shell(chromium("--dump-dom", url, t));
    if (r.rc != 0 || !state(r.text).is_object()) {
      std::cerr << "chromium: exit " << r.rc << ", " << r.text.size() << " bytes without the page's state; once more\n";
      r = shell(chromium("--dump-dom", url, t));
    }
    EXPECT_EQ(r.rc, 0) << "chromium failed";
    return r.text;
  }
  std::string dom(const fs::path& run_dir, double t) { return dom(file_url(run_dir), t); }

  /// What the page says it shows (#lam-state), and the text of one element.
  static nlohmann::json state(const std::string& html) {
    const std::string open = "<pre id=\"lam-state\" hidden=\"\">";
    const std::size_t at = html.find(open);
    if (at == std::string::npos) return nullptr;
    const std::size_t from = at + open.size(), to = html.find("</pre>", from);
    return nlohmann::json::parse(unescape(html.substr(from, to - from)), nullptr, false);
  }
  static std::string element_text(const std::string& html, const std::string& id) {
    const std::size_t at = html.find(fmt::format("id=\"{}\">", id));
    if (at == std::string::npos) return {};
    const std::size_t from = html.find('>', at) + 1;
    return unescape(html.substr(from, html.find('<', from) - from));
  }
  static std::string unescape(std::string s) {
    for (const auto& [from, to] : std::vector<std::pair<std::string, std::string>>{{"&lt;", "<"}, {"&gt;", ">"}, {"&quot;", "\""}, {"&amp;", "&"}})
      for (std::size_t p = s.find(from); p != std::string::npos; p = s.find(from, p + to.size())) s.replace(p, from.size(), to);
    return s;
  }

  /// A screenshot at time t as RGBA rows.
  std::vector<std::uint8_t> screenshot(const fs::path& run_dir, double t) {
    const fs::path png = tmp_ / fmt::format("shot-{}.png", calls_);
    shell(chromium("--screenshot=" + png.string(), file_url(run_dir), t));
    png_image image{};
    image.version = PNG_IMAGE_VERSION;
    std::vector<std::uint8_t> pixels;
    if (!png_image_begin_read_from_file(&image, png.c_str())) {
      ADD_FAILURE() << "no screenshot at t = " << t;
      return pixels;
    }
    image.format = PNG_FORMAT_RGBA;
    EXPECT_EQ(image.width, static_cast<unsigned>(kWidth));
    pixels.resize(PNG_IMAGE_SIZE(image));
    png_image_finish_read(&image, nullptr, pixels.data(), 0, nullptr);
    return pixels;
  }
  static std::uint32_t pixel(const std::vector<std::uint8_t>& rgba, int x, int y) {
    const std::size_t o = 4 * (static_cast<std::size_t>(y) * kWidth + x);
    return rgba[o] << 16 | rgba[o + 1] << 8 | rgba[o + 2];
  }

  struct Row {
    double t;
    int action, column;
    Eigen::Vector3d ee;
    std::map<std::string, Eigen::Vector3d> objects;  ///< as perceived
  };
  static std::vector<std::string> cells(const std::string& line) {
    std::vector<std::string> f;
    std::stringstream ss(line);
    for (std::string cell; std::getline(ss, cell, ',');) f.push_back(cell);
    return f;
  }
  /// trace.csv's t, action, column, ee and object positions.
  static std::vector<Row> trace(const fs::path& run_dir) {
    std::ifstream in(run_dir / "trace.csv");
    std::string line;
    std::getline(in, line);
    const std::vector<std::string> header = cells(line);
    std::map<std::string, std::size_t> object_x;
    for (std::size_t k = 0; k < header.size(); ++k)
      if (header[k].rfind("obj_", 0) == 0 && header[k].size() > 6 && header[k].substr(header[k].size() - 2) == "_x")
        object_x[header[k].substr(4, header[k].size() - 6)] = k;
    std::vector<Row> rows;
    while (std::getline(in, line)) {
      const std::vector<std::string> f = cells(line);
      if (f.size() < 7) continue;
      Row r{std::stod(f[0]), f[1].empty() ? 0 : std::stoi(f[1]), f[2].empty() ? 0 : std::stoi(f[2]),
            {std::stod(f[4]), std::stod(f[5]), std::stod(f[6])}, {}};
      for (const auto& [name, k] : object_x)
        if (k + 2 < f.size() && !f[k].empty()) r.objects[name] = {std::stod(f[k]), std::stod(f[k + 1]), std::stod(f[k + 2])};
      rows.push_back(std::move(r));
    }
    return rows;
  }
  /// The row the page shows at time t: the last one at or before it.
  static const Row& row_at(const std::vector<Row>& rows, double t) {
    std::size_t i = 0;
    while (i + 1 < rows.size() && rows[i + 1].t <= t + 1e-9) ++i;
    return rows[i];
  }

  fs::path tmp_;
  int calls_ = 0;
};

Eigen::Vector3d vec(const nlohmann::json& j) { return {j.at(0).get<double>(), j.at(1).get<double>(), j.at(2).get<double>()}; }

TEST_F(ReplayInBrowser, PageFromDiskLoadsWithoutErrorsAndShowsTheTraceAtAGivenTime) {
  const fs::path dir = run("ode", "examples/benchmarks/put_on_top.act");
  const std::vector<Row> rows = trace(dir);
  ASSERT_GT(rows.size(), 100u);
  for (double f : {0.3, 0.7}) {
    const double t = std::round(rows.back().t * f * 100) / 100 + 0.005;  // between two samples
    const std::string html = dom(dir, t);
    const nlohmann::json s = state(html);
    ASSERT_TRUE(s.is_object()) << "the page published no state at t = " << t;
    EXPECT_EQ(s["errors"], nlohmann::json::array()) << s["errors"].dump();
    EXPECT_EQ(s["samples"], rows.size());
    EXPECT_NEAR(s["t"].get<double>(), t, 1e-9);
    const Row& r = row_at(rows, t);
    EXPECT_EQ(s["action"], r.action) << "t = " << t;
    EXPECT_EQ(s["column"], r.column) << "t = " << t;
    EXPECT_LT((vec(s["ee"]) - r.ee).norm(), 2e-4) << "t = " << t;
    // The side panel says the same.
    EXPECT_EQ(element_text(html, "column").rfind(fmt::format("{} of ", r.column), 0), 0u) << element_text(html, "column");
    EXPECT_NE(html.find("<th class=\"current\">" + std::to_string(r.column) + "</th>"), std::string::npos)
        << "the SEC table highlights column " << r.column;
  }
}

TEST_F(ReplayInBrowser, CanvasIsDrawnAndTheRobotIsWhereTheTraceSaysItIs) {
  const fs::path dir = run("ode", "examples/benchmarks/put_on_top.act");
  const std::vector<Row> rows = trace(dir);
  // Two times the end effector is far apart.
  const Row& a = rows.front();
  const Row* b = &rows.front();
  for (const Row& r : rows)
    if ((r.ee - a.ee).norm() > (b->ee - a.ee).norm()) b = &r;
  ASSERT_GT((b->ee - a.ee).norm(), 0.1);
  const nlohmann::json sa = state(dom(dir, a.t)), sb = state(dom(dir, b->t));
  ASSERT_TRUE(sa.is_object() && sb.is_object()) << "the page published no state at t = " << a.t << " or " << b->t;
  ASSERT_TRUE(sa["hand"].is_array() && sb["hand"].is_array()) << "the page draws the hand";
  // The drawn hand is at the end effector (its palm a hand-span above the grasp point) and moves
  // as it does; every object is drawn where the trace saw it (vision's noise is 1 mm).
  EXPECT_LT((vec(sa["hand"]) - a.ee).norm(), 0.2);
  EXPECT_LT((vec(sb["hand"]) - b->ee).norm(), 0.2);
  EXPECT_LT(((vec(sb["hand"]) - vec(sa["hand"])) - (b->ee - a.ee)).norm(), 0.02);
  for (const auto& [s, r] : {std::pair{&sa, &a}, std::pair{&sb, b}}) {
    ASSERT_EQ((*s)["objects"].size(), r->objects.size() - 1) << "every object but the table: " << (*s)["objects"].dump();
    for (const auto& [name, at] : r->objects) {
      if (name != "table") EXPECT_LT((vec((*s)["objects"][name]) - at).norm(), 0.01) << name << " at t = " << r->t;
    }
  }

  const std::vector<std::uint8_t> first = screenshot(dir, a.t), second = screenshot(dir, b->t);
  ASSERT_FALSE(first.empty() || second.empty());
  std::map<std::uint32_t, int> colours;
  int differing = 0;
  for (int y = 0; y < kCanvasHeight; ++y)
    for (int x = 0; x < kCanvasWidth; ++x) {
      ++colours[pixel(first, x, y)];
      differing += pixel(first, x, y) != pixel(second, x, y);
    }
  EXPECT_GT(colours.size(), 50u) << "the canvas is drawn, not one colour";
  EXPECT_GT(differing, kCanvasWidth * kCanvasHeight / 200) << "the arm moved on the canvas";
}

TEST_F(ReplayInBrowser, EveryRobotAndBackendWritesAPageThatWorks) {
  for (const auto& [name, args] : std::vector<std::pair<std::string, std::string>>{
           {"panda", "--robot panda examples/benchmarks/put_on_top.act"},
           {"kinematic", "--backend kinematic examples/benchmarks/cut.act"}}) {
    const fs::path dir = run(name, args);
    const nlohmann::json s = state(dom(dir, 1.0));
    ASSERT_TRUE(s.is_object()) << name;
    EXPECT_EQ(s["errors"], nlohmann::json::array()) << name << ": " << s["errors"].dump();
    EXPECT_GT(s["bodies"].get<int>(), 3) << name;
    EXPECT_TRUE(s["hand"].is_array()) << name;
  }
}

TEST_F(ReplayInBrowser, LiveViewStreamsTheRunToThePage) {
  const fs::path out = tmp_ / "live";
  // The shell says its pid, then becomes the server; its lines say where it serves and when the run ended.
  FILE* server = ::popen(fmt::format("echo $$; exec {} view --live --speed 0 --quiet --backend kinematic --out {} "
                                     "examples/benchmarks/put_on_top.act",
                                     LAM_LAMRUN, out.string())
                             .c_str(),
                         "r");
  ASSERT_NE(server, nullptr);
  char line[512];
  std::string pid, url;
  bool ended = false;
  while (!ended && std::fgets(line, sizeof line, server)) {
    const std::string l = line;
    if (pid.empty()) pid = l.substr(0, l.find('\n'));
    if (const std::size_t at = l.find("http://"); at != std::string::npos) url = l.substr(at, l.find('/', at + 7) + 1 - at);
    ended = l.find("the run has ended") != std::string::npos;
  }
  ASSERT_TRUE(ended && !url.empty()) << "the live server did not run the task";
  const std::vector<Row> rows = trace(out);
  const double t = rows.at(rows.size() / 2).t + 0.005;  // between two samples
  // Headless Chromium dumps the page when its virtual time runs out, not when the stream does;
  // on a loaded machine that was once 11 samples before the end. Such a dump is taken again.
  nlohmann::json s = state(dom(url, t));
  for (int tries = 1; tries < 3 && s.is_object() && s["done"] != true; ++tries) {
    std::cerr << "the page was dumped at " << s["samples"] << " of " << rows.size() << " samples; once more\n";
    s = state(dom(url, t));
  }
  shell("kill -INT " + pid);
  ::pclose(server);
  ASSERT_TRUE(s.is_object()) << "the live page published no state";
  EXPECT_EQ(s["errors"], nlohmann::json::array()) << s["errors"].dump();
  EXPECT_EQ(s["live"], true);
  EXPECT_EQ(s["done"], true) << "the page saw the run end";
  EXPECT_EQ(s["samples"], rows.size()) << "every sample reached the page";
  EXPECT_EQ(s["column"], row_at(rows, t).column);
  EXPECT_LT((vec(s["ee"]) - row_at(rows, t).ee).norm(), 1e-6);
}

}  // namespace
}  // namespace lam
