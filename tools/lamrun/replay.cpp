#include "replay.hpp"

#include <zlib.h>

#include <cmath>
#include <fstream>
#include <map>
#include <stdexcept>

#include <fmt/format.h>

#include "replay_assets.hpp"
#include "xml_escape.hpp"

namespace lam::replay {

namespace {

const char* kind_name(ViewShape::Kind kind) {
  switch (kind) {
    case ViewShape::Kind::box: return "box";
    case ViewShape::Kind::sphere: return "sphere";
    case ViewShape::Kind::cylinder: return "cylinder";
    case ViewShape::Kind::capsule: return "capsule";
  }
  return "box";
}

nlohmann::json vec(const Eigen::Vector3d& v) { return {v.x(), v.y(), v.z()}; }

/// Where each body is first and last present: sample indices.
std::map<int, std::pair<std::size_t, std::size_t>> presence(const Trace& trace) {
  std::map<int, std::pair<std::size_t, std::size_t>> out;
  const auto& s = trace.samples();
  for (std::size_t i = 0; i < s.size(); ++i)
    for (const ViewPose& b : s[i].bodies) {
      auto [it, inserted] = out.try_emplace(b.id, i, i);
      if (!inserted) it->second.second = i;
    }
  return out;
}

/// Appends v as a zigzag LEB128 varint.
void put(std::vector<std::uint8_t>& out, std::int64_t v) {
  auto z = (static_cast<std::uint64_t>(v) << 1) ^ static_cast<std::uint64_t>(v >> 63);
  while (z >= 0x80) {
    out.push_back(static_cast<std::uint8_t>(z | 0x80));
    z >>= 7;
  }
  out.push_back(static_cast<std::uint8_t>(z));
}

/// A value in whole units, as the change from the last one of its stream.
struct Delta {
  std::int64_t last = 0;
  void put(std::vector<std::uint8_t>& out, double value, double unit) {
    const auto now = static_cast<std::int64_t>(std::llround(value / unit));
    replay::put(out, now - last);
    last = now;
  }
};

/// The change-list of a per-sample value: [[sample, value], …] at every change.
template <typename F>
nlohmann::json changes(const std::vector<TraceSample>& s, std::size_t from, std::size_t to, F value) {
  nlohmann::json out = nlohmann::json::array();
  nlohmann::json last;
  for (std::size_t i = from; i < to; ++i) {
    nlohmann::json v = value(s[i]);
    if (i == from || v != last) out.push_back({i, v});
    last = std::move(v);
  }
  return out;
}

nlohmann::json actions_json(const Trace& trace, const TaskResult& result) {
  nlohmann::json out = nlohmann::json::array();
  for (const ActionResult& a : result.actions) out.push_back(action_json(a, &trace));
  return out;
}

/// The page template with its one `what` replaced.
std::string fill_in(std::string text, const std::string& what, const std::string& with) {
  const std::size_t at = text.find(what);
  if (at == std::string::npos) throw std::logic_error("the replay page template lacks " + what);
  text.replace(at, what.size(), with);
  return text;
}

/// JSON safe inside a <script> element: no "</" that could close it.
std::string script_safe(std::string json) {
  for (std::size_t at = json.find("</"); at != std::string::npos; at = json.find("</", at + 3)) json.replace(at, 2, "<\\/");
  return json;
}

}  // namespace

nlohmann::json action_json(const ActionResult& a, const Trace* trace) {
  static const std::vector<TraceSample> none;
  const auto& s = trace ? trace->samples() : none;
  nlohmann::json rows = nlohmann::json::array();
  std::size_t from = 0;
  while (from < s.size() && s[from].action != a.index) ++from;
  std::size_t to = from;
  while (to < s.size() && s[to].action == a.index) ++to;
  for (const SecRow& row : a.sec_expected.rows()) {
    const std::string oa = a.object(row.pair.a), ob = a.object(row.pair.b);
    const auto key = relation_key(oa, ob);
    nlohmann::json expected = nlohmann::json::array();
    for (Rel r : row.values) expected.push_back(std::string(1, to_char(r)));
    rows.push_back({{"roles", to_string(row.pair)},
                    {"objects", {oa, ob}},
                    {"expected", expected},
                    {"dont_care", row.type() == RowType::dont_care},
                    {"observed", changes(s, from, to, [&](const TraceSample& x) {
                       auto it = x.relations.find(key);
                       return std::string(1, to_char(it == x.relations.end() ? Rel::A : it->second));
                     })}});
  }
  nlohmann::json recoveries = nlohmann::json::array();
  for (const Recovery& r : a.recoveries)
    recoveries.push_back({{"column", r.column}, {"cause", r.cause}, {"resumed_at", r.resumed_at}});
  return {{"index", a.index},
          {"action", a.action},
          {"outcome", a.outcome},
          {"reason", a.reason},
          {"t_start", a.t_start},
          {"t_end", a.t_end},
          {"columns", a.columns},
          {"column_reached", a.column_reached},
          {"bindings", a.bindings},
          {"sec_match", a.sec_match},
          {"recoveries", recoveries},
          {"rows", rows}};
}

nlohmann::json body_json(int id, const ViewBody& b, std::size_t first, std::size_t last) {
  nlohmann::json shapes = nlohmann::json::array();
  for (const ViewShape& sh : b.shapes) {
    const Eigen::Quaterniond& q = sh.orientation;
    shapes.push_back({{"kind", kind_name(sh.kind)},
                      {"size", vec(sh.size)},
                      {"position", vec(sh.position)},
                      {"orientation", {q.w(), q.x(), q.y(), q.z()}}});
  }
  return {{"id", id}, {"name", b.name}, {"part", part_name(b.part)}, {"color", b.color},
          {"first", first}, {"last", last}, {"shapes", shapes}};
}

void add_sample_markers(nlohmann::json& out, const TraceSample* before, const TraceSample& s,
                        const std::vector<ActionResult>& actions) {
  if (s.action != 0 && (!before || before->action != s.action)) {
    std::string id;
    for (const ActionResult& a : actions)
      if (a.index == s.action) id = a.action;
    out.push_back({{"t", s.t}, {"kind", "action"}, {"label", fmt::format("action {} ({}) starts", s.action, id)}});
  } else if (s.action != 0 && before && before->column != s.column) {
    out.push_back({{"t", s.t}, {"kind", "column"}, {"label", fmt::format("column {}", s.column)}});
  }
  if (s.primitive == "(recovery)" && (!before || before->primitive != "(recovery)"))
    out.push_back({{"t", s.t}, {"kind", "recovery"}, {"label", fmt::format("recovery in column {}", s.column)}});
}

nlohmann::json markers_json(const Trace& trace, const TaskResult& result) {
  const auto& s = trace.samples();
  nlohmann::json out = nlohmann::json::array();
  for (std::size_t i = 0; i < s.size(); ++i) add_sample_markers(out, i > 0 ? &s[i - 1] : nullptr, s[i], result.actions);
  for (const AppliedFault& f : result.faults)
    out.push_back({{"t", f.t}, {"kind", "fault"}, {"label", "fault: " + f.operation}});
  return out;
}

nlohmann::json bodies_json(const Trace& trace) {
  nlohmann::json out = nlohmann::json::array();
  for (const auto& [id, range] : presence(trace)) {
    auto it = trace.bodies().find(id);
    if (it != trace.bodies().end()) out.push_back(body_json(id, it->second, range.first, range.second));
  }
  return out;
}

std::vector<std::uint8_t> pack_samples(const Trace& trace) {
  const auto ranges = presence(trace);
  std::vector<int> ids;
  for (const auto& [id, range] : ranges)
    if (trace.bodies().count(id)) ids.push_back(id);
  struct Stream {
    Delta v[7];
    Eigen::Quaterniond last = Eigen::Quaterniond::Identity();
  };
  std::vector<Stream> streams(ids.size());
  std::vector<const ViewPose*> here;  // this sample's poses by body id
  Delta time, ee[3];
  std::vector<std::uint8_t> out;
  const auto& samples = trace.samples();
  for (std::size_t i = 0; i < samples.size(); ++i) {
    const TraceSample& s = samples[i];
    std::fill(here.begin(), here.end(), nullptr);
    time.put(out, s.t, 1e-3);
    for (int k = 0; k < 3; ++k) ee[k].put(out, s.ee.position[k], kPositionUnit);
    for (const ViewPose& b : s.bodies) {
      if (b.id >= static_cast<int>(here.size())) here.resize(b.id + 1, nullptr);
      here[b.id] = &b;
    }
    for (std::size_t k = 0; k < ids.size(); ++k) {
      const int id = ids[k];
      const auto& [first, last] = ranges.at(id);
      if (i < first || i > last) continue;
      Stream& st = streams[k];
      const ViewPose* now = id < static_cast<int>(here.size()) ? here[id] : nullptr;
      Eigen::Vector3d p;
      Eigen::Quaterniond q;
      if (now) {
        p = now->position;
        q = now->orientation.normalized();
        if (q.dot(st.last) < 0) q.coeffs() = -q.coeffs();  // the same rotation, the nearer sign: small changes
      } else {  // absent for a sample in its range: where it was
        p = Eigen::Vector3d(st.v[0].last, st.v[1].last, st.v[2].last) * kPositionUnit;
        q = st.last;
      }
      st.last = q;
      for (int k = 0; k < 3; ++k) st.v[k].put(out, p[k], kPositionUnit);
      const double c[4] = {q.w(), q.x(), q.y(), q.z()};
      for (int k = 0; k < 4; ++k) st.v[3 + k].put(out, c[k], 1.0 / kQuaternionUnit);
    }
  }
  return out;
}

nlohmann::json replay_json(const Trace& trace, const TaskResult& result, const RunInfo& info) {
  const auto& s = trace.samples();
  nlohmann::json tracks{
      {"action", changes(s, 0, s.size(), [](const TraceSample& x) { return x.action; })},
      {"column", changes(s, 0, s.size(), [](const TraceSample& x) { return x.column; })},
      {"primitive", changes(s, 0, s.size(), [](const TraceSample& x) { return x.primitive; })},
      {"grasped", changes(s, 0, s.size(), [](const TraceSample& x) { return x.grasped; })},
      {"contact_z", changes(s, 0, s.size(), [](const TraceSample& x) { return x.contact_z; })},
      {"goal", changes(s, 0, s.size(), [](const TraceSample& x) {
         return x.goal ? nlohmann::json{std::round(x.goal->x() * 1e4) / 1e4, std::round(x.goal->y() * 1e4) / 1e4,
                                        std::round(x.goal->z() * 1e4) / 1e4}
                       : nlohmann::json(nullptr);
       })}};
  nlohmann::json faults = nlohmann::json::array();
  for (const AppliedFault& f : result.faults)
    faults.push_back({{"t", f.t}, {"action", f.action}, {"column", f.column}, {"operation", f.operation}});
  return {{"format", 1},
          {"task", result.task},
          {"file", info.file},
          {"robot", info.robot},
          {"backend", info.backend},
          {"seed", info.seed},
          {"live", info.live},
          {"outcome", result.interrupted ? "interrupted" : result.success ? "success" : "failure"},
          {"reason", result.reason},
          {"sim_time", result.sim_time},
          {"samples", s.size()},
          {"units", {{"time", 1e-3}, {"position", kPositionUnit}, {"quaternion", 1.0 / kQuaternionUnit}}},
          {"bodies", bodies_json(trace)},
          {"packed", base64(deflate(pack_samples(trace)))},
          {"tracks", tracks},
          {"actions", actions_json(trace, result)},
          {"faults", faults},
          {"markers", markers_json(trace, result)}};
}

std::string replay_html(const Trace& trace, const TaskResult& result, const RunInfo& info) {
  // The small parts first, the data last: nothing inserted is searched for a placeholder again.
  std::string page = fill_in(assets::page_html, "@LAM_TITLE@", tools::xml_escape("lam replay: " + result.task));
  page = fill_in(page, "/*@LAM_CSS@*/", assets::page_css);
  page = fill_in(page, "/*@LAM_PAGE@*/", assets::page_js);
  page = fill_in(page, "/*@LAM_THREE@*/", assets::three_js);
  page = fill_in(page, "/*@LAM_ORBIT@*/", assets::orbit_controls_js);
  return fill_in(page, "/*@LAM_DATA@*/", script_safe(replay_json(trace, result, info).dump()));
}

void write(const Trace& trace, const TaskResult& result, const RunInfo& info, const std::filesystem::path& dir) {
  std::ofstream out(dir / "replay.html", std::ios::binary);
  out << replay_html(trace, result, info);
  if (!out) throw std::runtime_error(fmt::format("cannot write {}", (dir / "replay.html").string()));
}

std::vector<std::uint8_t> deflate(const std::vector<std::uint8_t>& bytes) {
  uLongf size = compressBound(static_cast<uLong>(bytes.size()));
  std::vector<std::uint8_t> out(size);
  if (compress2(out.data(), &size, bytes.data(), static_cast<uLong>(bytes.size()), Z_DEFAULT_COMPRESSION) != Z_OK)
    throw std::runtime_error("zlib could not compress the replay");
  out.resize(size);
  return out;
}

std::vector<std::uint8_t> inflate(const std::vector<std::uint8_t>& bytes) {
  z_stream z{};
  if (inflateInit(&z) != Z_OK) throw std::runtime_error("zlib: inflateInit failed");
  std::vector<std::uint8_t> out;
  std::uint8_t chunk[1 << 16];
  z.next_in = const_cast<Bytef*>(bytes.data());
  z.avail_in = static_cast<uInt>(bytes.size());
  int rc = Z_OK;
  while (rc == Z_OK) {
    z.next_out = chunk;
    z.avail_out = sizeof chunk;
    rc = ::inflate(&z, Z_NO_FLUSH);
    out.insert(out.end(), chunk, chunk + (sizeof chunk - z.avail_out));
  }
  inflateEnd(&z);
  if (rc != Z_STREAM_END) throw std::runtime_error("zlib: the data is not a whole zlib stream");
  return out;
}

std::string base64(const std::vector<std::uint8_t>& bytes) {
  static constexpr char kAlphabet[] = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  out.reserve((bytes.size() + 2) / 3 * 4);
  for (std::size_t i = 0; i < bytes.size(); i += 3) {
    const std::uint32_t n = (bytes[i] << 16) | (i + 1 < bytes.size() ? bytes[i + 1] << 8 : 0) |
                            (i + 2 < bytes.size() ? bytes[i + 2] : 0);
    out += kAlphabet[(n >> 18) & 63];
    out += kAlphabet[(n >> 12) & 63];
    out += i + 1 < bytes.size() ? kAlphabet[(n >> 6) & 63] : '=';
    out += i + 2 < bytes.size() ? kAlphabet[n & 63] : '=';
  }
  return out;
}

}  // namespace lam::replay
