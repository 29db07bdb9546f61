#include "lam/dsl/diagnostic.hpp"

#include <algorithm>

#include <fmt/format.h>

namespace lam::dsl {

std::string format(const Diagnostic& d) {
  const char* severity = d.severity == Diagnostic::Severity::error     ? "error"
                         : d.severity == Diagnostic::Severity::warning ? "warning"
                                                                       : "note";
  if (d.line <= 0) return fmt::format("{}: {}: {}\n", d.file, severity, d.message);  // the whole file
  std::string out = fmt::format("{}:{}:{}: {}: {}\n", d.file, d.line, d.column, severity, d.message);
  std::string shown, caret;
  int column = 1;
  for (std::size_t i = 0; i < d.source_line.size(); ++i) {
    const auto c = static_cast<unsigned char>(d.source_line[i]);
    const bool continuation = (c & 0xC0) == 0x80;
    shown += (c < 0x20 && c != '\t') || c == 0x7f ? ' ' : static_cast<char>(c);
    if (continuation) continue;
    if (column < d.column) caret += c == '\t' ? '\t' : ' ';
    ++column;
  }
  while (column < d.column) {  // a caret past the end of the line (e.g. at a missing token)
    caret += ' ';
    ++column;
  }
  out += shown + "\n" + caret + "^\n";
  return out;
}

std::size_t error_count(const std::vector<Diagnostic>& diagnostics) {
  return static_cast<std::size_t>(std::count_if(diagnostics.begin(), diagnostics.end(), [](const Diagnostic& d) {
    return d.severity == Diagnostic::Severity::error;
  }));
}

}  // namespace lam::dsl
