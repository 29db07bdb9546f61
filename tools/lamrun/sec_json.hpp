#pragma once
// A SEC as report.json writes it (docs/output.md): rows named "manipulator,main", values as letters.

#include <string>

#include <nlohmann/json.hpp>

#include "lam/core/sec.hpp"

namespace lam::tools {

inline nlohmann::json sec_json(const SecMatrix& sec) {
  nlohmann::json rows = nlohmann::json::array(), values = nlohmann::json::array();
  for (const SecRow& r : sec.rows()) {
    rows.push_back(std::string(role_name(r.pair.a)) + "," + std::string(role_name(r.pair.b)));
    nlohmann::json v = nlohmann::json::array();
    for (Rel x : r.values) v.push_back(std::string(1, to_char(x)));
    values.push_back(v);
  }
  return {{"rows", rows}, {"values", values}};
}

}  // namespace lam::tools
