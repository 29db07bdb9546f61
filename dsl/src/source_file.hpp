#pragma once
// One `.act` file's text with the line index used to turn positions into line:column.

#include <string>
#include <string_view>
#include <vector>

namespace lam::dsl {

using Iterator = const char*;

struct LineColumn {
  int line = 1;    ///< 1-based
  int column = 1;  ///< 1-based, in characters (UTF-8 continuation bytes do not count)
};

class SourceFile {
 public:
  SourceFile(std::string path, std::string text);
  SourceFile(const SourceFile&) = delete;  // iterators into text_ must stay valid
  SourceFile& operator=(const SourceFile&) = delete;

  const std::string& path() const { return path_; }
  Iterator begin() const { return text_.data(); }
  Iterator end() const { return text_.data() + text_.size(); }

  LineColumn position(Iterator it) const;
  /// The text of a 1-based line, without its line break.
  std::string_view line(int number) const;

 private:
  std::string path_;
  std::string text_;
  std::vector<std::size_t> line_starts_;
};

}  // namespace lam::dsl
