#include "lam/learning/recording.hpp"

#include <charconv>
#include <cmath>
#include <fstream>
#include <map>

#include <fmt/format.h>

namespace lam::learning {

std::vector<std::string_view> split_csv(std::string_view line) {
  std::vector<std::string_view> cells;
  std::size_t start = 0;
  while (true) {
    const std::size_t comma = line.find(',', start);
    cells.push_back(line.substr(start, comma == std::string_view::npos ? std::string_view::npos : comma - start));
    if (comma == std::string_view::npos) return cells;
    start = comma + 1;
  }
}

namespace {

bool ends_with(std::string_view s, std::string_view suffix) {
  return s.size() > suffix.size() && s.substr(s.size() - suffix.size()) == suffix;
}

/// The columns of the header the learner reads, by what they hold.
struct Columns {
  std::map<std::string, std::size_t, std::less<>> named;
  std::vector<std::size_t> hand_q, tactile;
  struct Object {
    std::string name;
    std::array<std::optional<std::size_t>, 4> xyz_yaw;
    std::optional<std::size_t> top;
  };
  std::vector<Object> objects;
  struct Relation {
    std::string a, b;
    std::size_t column;
  };
  std::vector<Relation> relations;
};

Columns parse_header(const std::vector<std::string_view>& header, const std::string& where) {
  Columns c;
  std::map<std::string, std::size_t> object_index;
  std::vector<std::pair<std::string, std::size_t>> tops;
  for (std::size_t i = 0; i < header.size(); ++i) {
    const std::string_view h = header[i];
    if (h.starts_with("hand_q")) {
      c.hand_q.push_back(i);
    } else if (h.starts_with("tactile_")) {
      c.tactile.push_back(i);
    } else if (h.starts_with("rel_")) {
      const std::string_view pair = h.substr(4);
      const std::size_t sep = pair.find("__");
      if (sep == std::string_view::npos || sep == 0 || sep + 2 >= pair.size())
        throw RecordingError(fmt::format("{}: column {} ('{}') is not rel_<a>__<b>", where, i + 1, h));
      c.relations.push_back({std::string(pair.substr(0, sep)), std::string(pair.substr(sep + 2)), i});
    } else if (h.starts_with("obj_")) {
      static constexpr std::array<std::string_view, 4> kSuffix = {"_x", "_y", "_z", "_yaw"};
      bool known = false;
      for (std::size_t k = 0; k < kSuffix.size() && !known; ++k) {
        if (!ends_with(h.substr(4), kSuffix[k])) continue;
        const std::string name(h.substr(4, h.size() - 4 - kSuffix[k].size()));
        auto [it, fresh] = object_index.emplace(name, c.objects.size());
        if (fresh) c.objects.push_back({name, {}, std::nullopt});
        c.objects[it->second].xyz_yaw[k] = i;
        known = true;
      }
      if (!known) throw RecordingError(fmt::format("{}: column {} ('{}') is not obj_<name>_x|y|z|yaw", where, i + 1, h));
    } else if (h.starts_with("top_") && h.size() > 4) {
      tops.emplace_back(std::string(h.substr(4)), i);
    } else {
      c.named.emplace(std::string(h), i);
    }
  }
  for (const char* needed : {"t", "ee_x", "ee_y", "ee_z", "ee_qw", "ee_qx", "ee_qy", "ee_qz", "grasped"}) {
    if (!c.named.count(needed))
      throw RecordingError(fmt::format("{}: the header has no '{}' column (a recording needs t, ee_x … ee_qz, "
                                       "hand_q*, grasped, obj_* and rel_*: docs/learning.md)",
                                       where, needed));
  }
  if (c.hand_q.empty()) throw RecordingError(fmt::format("{}: the header has no hand_q0 column: no hand joint is recorded", where));
  for (const Columns::Object& o : c.objects) {
    for (std::size_t k = 0; k < 3; ++k) {
      if (!o.xyz_yaw[k])
        throw RecordingError(fmt::format("{}: object {} has no obj_{}_{} column", where, o.name, o.name, "xyz"[k]));
    }
  }
  for (const auto& [name, column] : tops) {
    auto it = object_index.find(name);
    if (it == object_index.end())
      throw RecordingError(fmt::format("{}: column {} ('top_{}') names no object of the obj_<name>_* columns", where,
                                       column + 1, name));
    c.objects[it->second].top = column;
  }
  if (c.relations.empty())
    throw RecordingError(fmt::format("{}: the header has no rel_<a>__<b> column: no touching relation is recorded", where));
  return c;
}

}  // namespace

const ObjectTrack* Recording::object(const std::string& name) const {
  for (const ObjectTrack& o : objects)
    if (o.name == name) return &o;
  return nullptr;
}

const RelationTrack* Recording::relation(const std::string& a, const std::string& b) const {
  for (const RelationTrack& r : relations)
    if ((r.a == a && r.b == b) || (r.a == b && r.b == a)) return &r;
  return nullptr;
}

Recording read_recording(const std::filesystem::path& given) {
  std::filesystem::path path = given;
  if (std::filesystem::is_directory(path)) path /= "trace.csv";
  std::ifstream in(path);
  if (!in) throw RecordingError(fmt::format("{}: cannot be read", path.string()));
  Recording r = read_recording(in, path.string());
  r.path = path;
  return r;
}

Recording read_recording(std::istream& in, const std::string& where) {

  std::string line;
  if (!std::getline(in, line) || line.empty()) throw RecordingError(fmt::format("{}: the file is empty", where));
  if (line.find('"') != std::string::npos)
    throw RecordingError(fmt::format("{}:1: quoted cells are not part of the recording layout", where));
  const std::string header_line = line;
  const std::vector<std::string_view> header = split_csv(header_line);
  const Columns columns = parse_header(header, where);

  Recording r;
  r.path = where;
  for (const Columns::Object& o : columns.objects) r.objects.push_back({o.name, {}, {}});
  for (const Columns::Relation& rel : columns.relations) r.relations.push_back({rel.a, rel.b, {}});

  std::size_t line_no = 1;
  while (std::getline(in, line)) {
    ++line_no;
    if (line.empty()) continue;
    const std::vector<std::string_view> cells = split_csv(line);
    if (cells.size() != header.size())
      throw RecordingError(fmt::format("{}:{}: {} cells, the header has {}", where, line_no, cells.size(), header.size()));
    auto cell_name = [&](std::size_t i) { return std::string(header[i]); };
    auto number = [&](std::size_t i) {
      const std::string_view s = cells[i];
      double v = 0.0;
      const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
      if (s.empty() || ec != std::errc() || end != s.data() + s.size() || !std::isfinite(v))
        throw RecordingError(fmt::format("{}:{}: column '{}' holds '{}', not a finite number", where, line_no,
                                         cell_name(i), s));
      return v;
    };
    auto optional_number = [&](std::size_t i) -> std::optional<double> {
      if (cells[i].empty()) return std::nullopt;
      return number(i);
    };
    auto named = [&](const char* name) { return number(columns.named.at(name)); };

    const double t = named("t");
    // Two samples in one stamp (a trace's last tick, a bag's repeated stamp): the first stands.
    if (!r.t.empty() && t == r.t.back()) continue;
    if (!r.t.empty() && t < r.t.back())
      throw RecordingError(fmt::format("{}:{}: time {} comes before {}", where, line_no, t, r.t.back()));
    r.t.push_back(t);
    motion::Pose pose;
    pose.position = {named("ee_x"), named("ee_y"), named("ee_z")};
    pose.orientation = Eigen::Quaterniond(named("ee_qw"), named("ee_qx"), named("ee_qy"), named("ee_qz"));
    if (pose.orientation.norm() < 1e-6)
      throw RecordingError(fmt::format("{}:{}: the end effector's quaternion is zero", where, line_no));
    pose.orientation.normalize();
    r.ee.push_back(pose);
    Eigen::VectorXd q(static_cast<Eigen::Index>(columns.hand_q.size()));
    for (std::size_t j = 0; j < columns.hand_q.size(); ++j) q[static_cast<Eigen::Index>(j)] = number(columns.hand_q[j]);
    r.hand_q.push_back(q);
    double tactile = 0.0;
    for (std::size_t pad : columns.tactile) tactile += optional_number(pad).value_or(0.0);
    r.tactile.push_back(tactile);
    r.grasped.push_back(named("grasped") != 0.0);
    Eigen::Vector3d force = Eigen::Vector3d::Zero();
    if (columns.named.count("force_x") && columns.named.count("force_y") && columns.named.count("force_z"))
      force = {named("force_x"), named("force_y"), named("force_z")};
    r.force.push_back(force);
    r.contact_z.push_back(columns.named.count("contact_z") && named("contact_z") != 0.0);
    for (std::size_t k = 0; k < columns.objects.size(); ++k) {
      const auto& idx = columns.objects[k].xyz_yaw;
      const std::optional<double> x = optional_number(*idx[0]), y = optional_number(*idx[1]), z = optional_number(*idx[2]);
      const std::optional<double> yaw = idx[3] ? optional_number(*idx[3]) : std::optional<double>(0.0);
      if (x && y && z)
        r.objects[k].pose.push_back(Eigen::Vector4d(*x, *y, *z, yaw.value_or(0.0)));
      else
        r.objects[k].pose.push_back(std::nullopt);
      if (columns.objects[k].top) r.objects[k].top.push_back(optional_number(*columns.objects[k].top));
    }
    for (std::size_t k = 0; k < columns.relations.size(); ++k) {
      const std::string_view s = cells[columns.relations[k].column];
      Rel rel = Rel::A;
      if (!s.empty()) {
        const std::optional<Rel> parsed = s.size() == 1 ? rel_from_char(s[0]) : std::nullopt;
        if (!parsed || *parsed == Rel::Any)
          throw RecordingError(fmt::format("{}:{}: column '{}' holds '{}', not N, T or A", where, line_no,
                                           cell_name(columns.relations[k].column), s));
        rel = *parsed;
      }
      r.relations[k].values.push_back(rel);
    }
  }
  if (r.size() < 2)
    throw RecordingError(fmt::format("{}: {} sample{}; a recording needs at least two", where, r.size(),
                                     r.size() == 1 ? "" : "s"));
  return r;
}

}  // namespace lam::learning
