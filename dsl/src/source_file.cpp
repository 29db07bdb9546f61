#include "source_file.hpp"

#include <algorithm>

namespace lam::dsl {

SourceFile::SourceFile(std::string path, std::string text)
    : path_(std::move(path)), text_(std::move(text)) {
  line_starts_.push_back(0);
  for (std::size_t i = 0; i < text_.size(); ++i) {
    // "\r\n", "\n" and a lone "\r" each end a line, as X3's eol does.
    if (text_[i] == '\n' || (text_[i] == '\r' && (i + 1 == text_.size() || text_[i + 1] != '\n')))
      line_starts_.push_back(i + 1);
  }
}

LineColumn SourceFile::position(Iterator it) const {
  const std::size_t offset = static_cast<std::size_t>(std::clamp(it, begin(), end()) - begin());
  const auto next = std::upper_bound(line_starts_.begin(), line_starts_.end(), offset);
  const std::size_t index = static_cast<std::size_t>(next - line_starts_.begin()) - 1;
  int column = 1;
  for (std::size_t i = line_starts_[index]; i < offset; ++i) {
    if ((static_cast<unsigned char>(text_[i]) & 0xC0) != 0x80) ++column;
  }
  return {static_cast<int>(index) + 1, column};
}

std::string_view SourceFile::line(int number) const {
  if (number < 1 || static_cast<std::size_t>(number) > line_starts_.size()) return {};
  const std::size_t start = line_starts_[number - 1];
  std::size_t stop = start;
  while (stop < text_.size() && text_[stop] != '\n' && text_[stop] != '\r') ++stop;
  return std::string_view(text_).substr(start, stop - start);
}

}  // namespace lam::dsl
