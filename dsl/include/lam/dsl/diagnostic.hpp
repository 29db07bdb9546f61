#pragma once
// Diagnostics of `.act` files in the contract format (docs/dsl.md):
//   PATH:LINE:COL: error: MESSAGE
//   the source line
//   a caret under the column

#include <string>
#include <vector>

namespace lam::dsl {

struct Diagnostic {
  enum class Severity { error, warning, note };
  Severity severity = Severity::error;
  std::string file;
  int line = 0;    ///< 1-based; 0 when the problem is about the file as a whole
  int column = 0;  ///< 1-based
  std::string message;
  std::string source_line;  ///< the text of `line`, empty when not known
};

/// The diagnostic in the contract format, ending in a newline. Control characters in the source
/// line are shown as spaces so the caret stays aligned; tabs are kept.
std::string format(const Diagnostic& diagnostic);

/// The number of errors (not warnings or notes).
std::size_t error_count(const std::vector<Diagnostic>& diagnostics);

}  // namespace lam::dsl
