#include "lam/learning/evaluation.hpp"

#include <cmath>
#include <fstream>
#include <map>
#include <stdexcept>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "lam/learning/learning_params.hpp"
#include "lam/learning/recording.hpp"

namespace lam::learning {

namespace {

/// "arm_move(R)" with R named by the object the role binds, when it binds one.
std::string by_object(const std::string& kind, const RoleBinding* roles) {
  if (!roles || !kind.starts_with("arm_move(")) return kind;
  const std::optional<Role> role = role_from_name(kind.substr(9, kind.size() - 10));
  const auto bound = role ? roles->objects.find(*role) : roles->objects.end();
  return bound == roles->objects.end() ? kind : "arm_move(" + bound->second + ")";
}

}  // namespace

Evaluation evaluate(const std::vector<TruePrimitive>& truth, const std::vector<LearnedPrimitive>& found,
                    const RoleBinding* roles) {
  Evaluation e;
  e.truth = static_cast<int>(truth.size());
  e.found = static_cast<int>(found.size());
  std::vector<bool> matched(truth.size(), false);
  for (const LearnedPrimitive& p : found) {
    const std::string kind = by_object(p.kind(), roles);
    for (std::size_t i = 0; i < truth.size(); ++i) {
      if (matched[i] || truth[i].column != p.column || by_object(truth[i].kind, roles) != kind) continue;
      matched[i] = true;
      ++e.correct;
      break;
    }
  }
  return e;
}

std::vector<TruePrimitive> read_truth(const std::filesystem::path& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error(fmt::format("{}: cannot be read", path.string()));
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(in);
  } catch (const nlohmann::json::parse_error& e) {
    throw std::runtime_error(fmt::format("{}: not JSON: {}", path.string(), e.what()));
  }
  if (!j.is_object() || !j.contains("primitives") || !j["primitives"].is_array())
    throw std::runtime_error(fmt::format("{}: no \"primitives\" array", path.string()));
  std::vector<TruePrimitive> out;
  for (std::size_t i = 0; i < j["primitives"].size(); ++i) {
    const nlohmann::json& p = j["primitives"][i];
    if (!p.is_object() || !p.contains("type") || !p["type"].is_string() || !p.contains("column") ||
        !p["column"].is_number_integer())
      throw std::runtime_error(fmt::format("{}: primitives[{}] needs a \"type\" string and a \"column\" integer",
                                           path.string(), i));
    TruePrimitive t;
    const std::string type = p["type"].get<std::string>();
    const std::string target = p.contains("target") && p["target"].is_string() ? p["target"].get<std::string>() : "";
    t.kind = type == "arm_move" ? fmt::format("arm_move({})", target.empty() ? "free" : target) : type;
    t.column = p["column"].get<int>();
    t.t_start = p.value("t_start", 0.0);
    t.t_end = p.value("t_end", 0.0);
    out.push_back(std::move(t));
  }
  return out;
}

namespace {

/// Follows the engine's columns sample by sample: a new primitive where its number changes. An
/// arm_move(goal) goes to a place on the secondary object (docs/dsl.md): the object a person
/// reaches for there, and the one a learner can find (a place is no object). A primitive is named
/// by what it did, in the thesis's terms (3.2.3.2): an arm_move that only turned the hand where
/// it was (a new heading) is an arm_rotate.
class TruthFollower {
 public:
  void add(double t, int number, int column, const std::string& type, const std::string& target,
           const motion::Pose& ee) {
    if (number == 0) return;
    if (number != last_) {
      finish();
      const std::string reached = target == "goal" ? "secondary" : target;
      out_.push_back({type == "arm_move" ? fmt::format("arm_move({})", reached) : type, column, t, t});
      start_ = ee;
      last_ = number;
    }
    out_.back().t_end = t;
    end_ = ee;
  }
  std::vector<TruePrimitive> take() {
    finish();
    return std::move(out_);
  }

 private:
  void finish() {
    if (out_.empty() || !out_.back().kind.starts_with("arm_move(")) return;
    const LearningParams thesis;
    if ((end_.position - start_.position).norm() < thesis.rotate_translation &&
        end_.orientation.angularDistance(start_.orientation) > thesis.rotate_angle)
      out_.back().kind = "arm_rotate";
  }
  std::vector<TruePrimitive> out_;
  int last_ = 0;
  motion::Pose start_, end_;
};

}  // namespace

std::vector<TruePrimitive> truth_of(const Trace& trace) {
  TruthFollower truth;
  for (const TraceSample& s : trace.samples())
    truth.add(s.t, s.primitive_number, s.column, s.primitive, s.primitive_target, s.ee);
  return truth.take();
}

std::vector<TruePrimitive> truth_from_trace(const std::filesystem::path& given) {
  std::filesystem::path path = given;
  if (std::filesystem::is_directory(path)) path /= "trace.csv";
  std::ifstream in(path);
  if (!in) throw std::runtime_error(fmt::format("{}: cannot be read", path.string()));
  std::string line;
  std::getline(in, line);
  std::map<std::string, std::size_t, std::less<>> index;
  {
    const std::vector<std::string_view> header = split_csv(line);
    for (std::size_t i = 0; i < header.size(); ++i) index.emplace(std::string(header[i]), i);
  }
  for (const char* needed : {"t", "column", "primitive", "primitive_target", "primitive_number", "ee_x", "ee_y",
                             "ee_z", "ee_qw", "ee_qx", "ee_qy", "ee_qz"})
    if (!index.count(needed))
      throw std::runtime_error(fmt::format("{}: no '{}' column: not a run's trace, it holds no ground truth", path.string(), needed));
  TruthFollower truth;
  for (int row = 2; std::getline(in, line); ++row) {
    const std::vector<std::string_view> cells = split_csv(line);
    const auto cell = [&](const char* name) {
      const std::size_t i = index.find(name)->second;
      return i < cells.size() ? std::string(cells[i]) : std::string();
    };
    if (cell("primitive_number").empty()) continue;
    try {
      motion::Pose ee;
      ee.position = {std::stod(cell("ee_x")), std::stod(cell("ee_y")), std::stod(cell("ee_z"))};
      ee.orientation = Eigen::Quaterniond(std::stod(cell("ee_qw")), std::stod(cell("ee_qx")), std::stod(cell("ee_qy")),
                                          std::stod(cell("ee_qz")));
      truth.add(std::stod(cell("t")), std::stoi(cell("primitive_number")), std::stoi(cell("column")),
                cell("primitive"), cell("primitive_target"), ee);
    } catch (const std::logic_error&) {
      throw std::runtime_error(
          fmt::format("{}:{}: the time, column, primitive number or hand pose is not a number", path.string(), row));
    }
  }
  return truth.take();
}

void write_truth(const std::filesystem::path& path, const std::vector<TruePrimitive>& truth,
                 const std::map<std::string, std::string>& about) {
  nlohmann::json j = nlohmann::json::object();
  for (const auto& [key, value] : about) j[key] = value;
  nlohmann::json primitives = nlohmann::json::array();
  for (const TruePrimitive& p : truth) {
    const std::size_t paren = p.kind.find('(');
    const auto ms = [](double t) { return std::round(t * 1000.0) / 1000.0; };
    nlohmann::json e{{"type", p.kind.substr(0, paren)}, {"column", p.column}, {"t_start", ms(p.t_start)}, {"t_end", ms(p.t_end)}};
    if (paren != std::string::npos) e["target"] = p.kind.substr(paren + 1, p.kind.size() - paren - 2);
    primitives.push_back(std::move(e));
  }
  j["primitives"] = std::move(primitives);
  std::ofstream out(path);
  out << j.dump(2) << "\n";
  if (!out) throw std::runtime_error(fmt::format("{}: cannot be written", path.string()));
}

}  // namespace lam::learning
