#pragma once
// Reports problems at positions in a source file, remembers where AST nodes came from, and finds
// where to resume after a syntax error so that one file can report many independent errors.

#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

#include <boost/spirit/home/x3/support/ast/position_tagged.hpp>

#include "lam/dsl/diagnostic.hpp"
#include "source_file.hpp"

namespace lam::dsl {

namespace x3 = boost::spirit::x3;

/// Errors beyond this many in one file are not reported (noise would flood the terminal).
inline constexpr std::size_t kMaxErrorsPerFile = 50;

class ErrorHandler {
 public:
  ErrorHandler(const SourceFile& file, std::vector<Diagnostic>& out);

  template <typename Node>
  void tag(Node& node, Iterator first, Iterator last) {
    positions_.annotate(node, first, last);
  }
  /// Where a node starts, leading whitespace skipped.
  template <typename Node>
  Iterator where(const Node& node) const {
    return skip_blank(positions_.position_of(node).begin());
  }

  void error(Iterator where, std::string message);
  void warning(Iterator where, std::string message);
  void note(Iterator where, std::string message);
  /// "expected WHAT, found TOKEN"
  void expected(Iterator where, std::string_view what);

  /// Where to resume after an error at `where` inside the item that starts at `item_start`:
  /// after the end of the item's line (brackets and strings taken into account), or before the
  /// bracket that closes the enclosing block.
  Iterator resync(Iterator item_start, Iterator where, bool top_level = false) const;

  /// Where the items being parsed begin, innermost last (X3 gives an error handler only the
  /// position it stopped at, but resynchronising needs the item's start).
  void push_start(Iterator it) { starts_.push_back(it); }
  void pop_start() {
    if (!starts_.empty()) starts_.pop_back();
  }
  Iterator innermost_start(Iterator fallback) const { return starts_.empty() ? fallback : starts_.back(); }
  void clear_starts() { starts_.clear(); }

  std::size_t errors() const { return errors_; }
  bool too_many() const { return errors_ >= kMaxErrorsPerFile; }
  const SourceFile& file() const { return file_; }

 private:
  void report(Diagnostic::Severity severity, Iterator where, std::string message);
  Iterator skip_blank(Iterator it) const;

  const SourceFile& file_;
  std::vector<Diagnostic>& out_;
  x3::position_cache<std::vector<Iterator>> positions_;
  std::size_t errors_ = 0;
  std::vector<Iterator> starts_;
};

/// Tags of the data the grammar finds in its parse context.
struct error_handler_tag;
struct depth_tag;

}  // namespace lam::dsl
