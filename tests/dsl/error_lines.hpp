#pragma once
// A load's errors as "LINE:COL: MESSAGE", for tests that pin where lowering reports a problem.

#include <string>
#include <vector>

#include "lam/dsl/load.hpp"

namespace lam::dsl {

inline std::vector<std::string> error_lines(const LoadResult& r) {
  std::vector<std::string> out;
  for (const Diagnostic& d : r.diagnostics)
    if (d.severity == Diagnostic::Severity::error) out.push_back(std::to_string(d.line) + ":" + std::to_string(d.column) + ": " + d.message);
  return out;
}

}  // namespace lam::dsl
