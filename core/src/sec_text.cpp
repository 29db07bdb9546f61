#include "lam/core/sec_text.hpp"

#include <algorithm>

namespace lam {

std::string sec_rows_text(const SecMatrix& sec, std::string_view indent) {
  std::size_t width = 0;
  for (const SecRow& row : sec.rows()) width = std::max(width, to_string(row.pair).size());
  std::string out;
  for (const SecRow& row : sec.rows()) {
    const std::string pair = to_string(row.pair);
    out += std::string(indent) + pair + std::string(width - pair.size(), ' ') + " :";
    for (Rel v : row.values) {
      out += ' ';
      out += to_char(v);
    }
    out += '\n';
  }
  return out;
}

}  // namespace lam
