#include "error_handler.hpp"

#include <cctype>

#include <fmt/format.h>

#include "lam/core/did_you_mean.hpp"
#include "lam/core/units.hpp"

namespace lam::dsl {

ErrorHandler::ErrorHandler(const SourceFile& file, std::vector<Diagnostic>& out)
    : file_(file), out_(out), positions_(file.begin(), file.end()) {}

Iterator ErrorHandler::skip_blank(Iterator it) const {
  while (it != file_.end() && (*it == ' ' || *it == '\t' || *it == '\r' || *it == '\n')) ++it;
  return it;
}

void ErrorHandler::report(Diagnostic::Severity severity, Iterator where, std::string message) {
  if (severity == Diagnostic::Severity::error) {
    if (errors_ == kMaxErrorsPerFile) return;
    ++errors_;
  }
  const LineColumn lc = file_.position(where);
  out_.push_back({severity, file_.path(), lc.line, lc.column, std::move(message),
                  std::string(file_.line(lc.line))});
  if (errors_ == kMaxErrorsPerFile && severity == Diagnostic::Severity::error)
    out_.push_back({Diagnostic::Severity::note, file_.path(), lc.line, lc.column,
                    fmt::format("too many errors; stopping after {}", kMaxErrorsPerFile), {}});
}

void ErrorHandler::error(Iterator where, std::string message) {
  report(Diagnostic::Severity::error, where, std::move(message));
}
void ErrorHandler::warning(Iterator where, std::string message) {
  report(Diagnostic::Severity::warning, where, std::move(message));
}
void ErrorHandler::note(Iterator where, std::string message) {
  report(Diagnostic::Severity::note, where, std::move(message));
}

namespace {
std::string describe_token(Iterator it, Iterator end) {
  if (it == end) return "the end of the file";
  if (*it == '\n' || *it == '\r') return "the end of the line";
  const auto c = static_cast<unsigned char>(*it);
  if (c < 0x20 || c == 0x7f) return fmt::format("the control character 0x{:02x}", c);
  std::string token;
  auto word = [](char ch) {
    return (ch >= 'a' && ch <= 'z') || (ch >= 'A' && ch <= 'Z') || (ch >= '0' && ch <= '9') || ch == '_' ||
           ch == '.';
  };
  if (word(*it)) {
    while (it != end && word(*it) && token.size() < 24) token += *it++;
  } else if (c >= 0x80) {
    // One UTF-8 sequence (or one stray byte), as it is.
    token += *it++;
    while (it != end && (static_cast<unsigned char>(*it) & 0xC0) == 0x80 && token.size() < 4) token += *it++;
  } else {
    token += *it;
  }
  return "'" + token + "'";
}
}  // namespace

void ErrorHandler::expected(Iterator where, std::string_view what) {
  // Blanks are skipped, line ends are not: "found the end of the line" is where the problem is.
  while (where != file_.end() && (*where == ' ' || *where == '\t')) ++where;
  std::string message = fmt::format("expected {}, found {}", what, describe_token(where, file_.end()));
  // A word right after a number is most likely a misspelt unit.
  Iterator before = where;
  while (before != file_.begin() && (before[-1] == ' ' || before[-1] == '\t')) --before;
  const bool after_number = before != file_.begin() && ((before[-1] >= '0' && before[-1] <= '9') || before[-1] == ')');
  if (after_number && where != file_.end() && std::isalpha(static_cast<unsigned char>(*where))) {
    std::string word;
    for (Iterator p = where; p != file_.end() && (std::isalnum(static_cast<unsigned char>(*p)) || *p == '/') && word.size() < 16; ++p)
      word += *p;
    std::vector<std::string> units;
    for (const Unit& u : all_units()) units.emplace_back(u.symbol);
    if (auto match = closest_match(word, units))
      message += fmt::format("; '{}' is not a unit (did you mean '{}'?)", word, *match);
  }
  error(where, std::move(message));
}

Iterator ErrorHandler::resync(Iterator item_start, Iterator where, bool top_level) const {
  const Iterator end = file_.end();
  int depth = 0;
  bool in_string = false;
  for (Iterator p = item_start; p != end; ++p) {
    const char c = *p;
    if (in_string) {
      if (c == '\\' && p + 1 != end && p[1] != '\n') ++p;
      else if (c == '"' || c == '\n') in_string = false;
      if (c != '\n') continue;
    }
    if (c == '"') {
      in_string = true;
    } else if (c == '#' || (c == '/' && p + 1 != end && p[1] == '/')) {
      while (p + 1 != end && p[1] != '\n') ++p;
    } else if (c == '(' || c == '{' || c == '[') {
      ++depth;
    } else if (c == ')' || c == '}' || c == ']') {
      if (depth > 0) {
        --depth;
      } else if (!top_level && p >= where) {
        return p;  // the bracket that closes the enclosing block belongs to it
      }
    } else if ((c == '\n' || c == ';') && depth == 0 && p >= where) {
      return p + 1;
    }
  }
  return end;
}

}  // namespace lam::dsl
