#include "affordances.hpp"

#include <fstream>
#include <iostream>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

namespace lam::tools {

namespace {

/// The evidence of an affordances.json (lamrun bench writes them; actions/affordances/ has the
/// library's, per robot). Throws std::runtime_error naming the path and the element.
std::vector<AffordanceEvidence> read_affordances(const std::filesystem::path& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error(fmt::format("{}: cannot read the file", path.string()));
  nlohmann::json j;
  try {
    in >> j;
  } catch (const nlohmann::json::exception& e) {
    throw std::runtime_error(fmt::format("{}: not JSON: {}", path.string(), e.what()));
  }
  if (!j.is_array()) throw std::runtime_error(fmt::format("{}: expected a list of affordances", path.string()));
  std::vector<AffordanceEvidence> out;
  for (std::size_t i = 0; i < j.size(); ++i) {
    const nlohmann::json& r = j[i];
    try {
      out.push_back({r.at("class").get<std::string>(), r.at("action").get<std::string>(), r.at("role").get<std::string>(),
                     r.at("successes").get<int>(), r.at("trials").get<int>()});
    } catch (const nlohmann::json::exception& e) {
      throw std::runtime_error(fmt::format("{}: entry {}: {}", path.string(), i + 1, e.what()));
    }
    if (out.back().successes < 0 || out.back().trials < out.back().successes)
      throw std::runtime_error(fmt::format("{}: entry {}: successes must be between 0 and trials", path.string(), i + 1));
  }
  return out;
}

/// The robot's evidence shipped with the library: affordances/ROBOT.json along the library path.
std::optional<std::filesystem::path> library_affordances(const CommonOptions& common, const std::string& robot) {
  std::vector<std::filesystem::path> path = common.act_path;
  for (const auto& p : dsl::LoadOptions::default_act_path()) path.push_back(p);
  for (const auto& dir : path) {
    const std::filesystem::path f = dir / "affordances" / (robot + ".json");
    std::error_code ec;
    if (std::filesystem::is_regular_file(f, ec)) return f;
  }
  return std::nullopt;
}

}  // namespace

std::optional<std::vector<AffordanceEvidence>> campaign_evidence(const std::vector<std::filesystem::path>& files,
                                                                 const CommonOptions& common, const std::string& robot) {
  std::vector<std::filesystem::path> read = files;
  if (read.empty())
    if (auto shipped = library_affordances(common, robot)) read.push_back(*shipped);
  std::vector<AffordanceEvidence> evidence;
  try {
    for (const auto& f : read) {
      std::vector<AffordanceEvidence> more = read_affordances(f);
      evidence.insert(evidence.end(), more.begin(), more.end());
    }
  } catch (const std::runtime_error& e) {
    std::cerr << "lamrun: --affordances: " << e.what() << "\n";
    return std::nullopt;
  }
  return evidence;
}

}  // namespace lam::tools
