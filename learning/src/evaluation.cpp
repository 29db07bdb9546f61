#include "lam/learning/evaluation.hpp"

#include <fstream>
#include <map>
#include <sstream>
#include <stdexcept>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

namespace lam::learning {

Evaluation evaluate(const std::vector<TruePrimitive>& truth, const std::vector<LearnedPrimitive>& found) {
  Evaluation e;
  e.truth = static_cast<int>(truth.size());
  e.found = static_cast<int>(found.size());
  std::vector<bool> matched(truth.size(), false);
  for (const LearnedPrimitive& p : found) {
    for (std::size_t i = 0; i < truth.size(); ++i) {
      if (matched[i] || truth[i].column != p.column || truth[i].kind != p.kind()) continue;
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

std::vector<TruePrimitive> truth_from_trace(const std::filesystem::path& given) {
  std::filesystem::path path = given;
  if (std::filesystem::is_directory(path)) path /= "trace.csv";
  std::ifstream in(path);
  if (!in) throw std::runtime_error(fmt::format("{}: cannot be read", path.string()));
  std::string line;
  std::getline(in, line);
  std::map<std::string, std::size_t> index;
  {
    std::stringstream header(line);
    std::string cell;
    for (std::size_t i = 0; std::getline(header, cell, ','); ++i) index[cell] = i;
  }
  for (const char* needed : {"t", "column", "primitive", "primitive_target", "primitive_number"})
    if (!index.count(needed))
      throw std::runtime_error(fmt::format("{}: no '{}' column: not a run's trace, it holds no ground truth", path.string(), needed));
  std::vector<TruePrimitive> out;
  int last = 0;
  while (std::getline(in, line)) {
    std::vector<std::string> cells;
    std::stringstream row(line);
    std::string cell;
    while (std::getline(row, cell, ',')) cells.push_back(cell);
    while (cells.size() < index.size()) cells.emplace_back();
    const std::string& number = cells[index["primitive_number"]];
    if (number.empty()) continue;
    const double t = std::stod(cells[index["t"]]);
    const int n = std::stoi(number);
    if (n != last) {
      const std::string& type = cells[index["primitive"]];
      const std::string& target = cells[index["primitive_target"]];
      out.push_back({type == "arm_move" ? fmt::format("arm_move({})", target) : type, std::stoi(cells[index["column"]]), t, t});
      last = n;
    }
    out.back().t_end = t;
  }
  return out;
}

}  // namespace lam::learning
