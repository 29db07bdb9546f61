#include "lam/core/sec.hpp"
#include "lam/core/sec_text.hpp"

#include <algorithm>

namespace lam {

std::string_view row_type_name(RowType type) {
  switch (type) {
    case RowType::variable: return "variable";
    case RowType::constant: return "constant";
    case RowType::dont_care: return "don't-care";
    case RowType::absent: return "absent";
  }
  return "?";
}

RowType SecRow::type() const {
  auto all = [&](Rel r) { return std::all_of(values.begin(), values.end(), [r](Rel v) { return v == r; }); };
  if (all(Rel::Any)) return RowType::dont_care;
  if (all(Rel::A)) return RowType::absent;
  // Constant: every cell that matters holds the same value.
  std::optional<Rel> seen;
  for (Rel v : values) {
    if (v == Rel::Any) continue;
    if (seen && *seen != v) return RowType::variable;
    seen = v;
  }
  return RowType::constant;
}

std::vector<Rel> SecMatrix::column(std::size_t c) const {
  std::vector<Rel> out;
  out.reserve(rows_.size());
  for (const SecRow& row : rows_) out.push_back(c < row.values.size() ? row.values[c] : Rel::A);
  return out;
}

int SecMatrix::find(const RolePair& pair) const {
  for (std::size_t i = 0; i < rows_.size(); ++i) {
    if (rows_[i].pair.same_as(pair)) return static_cast<int>(i);
  }
  return -1;
}

bool sec_matches(const SecMatrix& defined, const SecMatrix& observed) {
  if (defined.rows().size() != observed.rows().size() || defined.columns() != observed.columns())
    return false;
  for (std::size_t r = 0; r < defined.rows().size(); ++r) {
    const auto& d = defined.rows()[r].values;
    const auto& o = observed.rows()[r].values;
    if (d.size() != o.size()) return false;
    for (std::size_t c = 0; c < d.size(); ++c) {
      if (!matches(d[c], o[c])) return false;
    }
  }
  return true;
}

namespace {

/// The rows a line each; `pad`: the pairs padded to the longest one's width.
std::string rows_text(const SecMatrix& sec, std::string_view indent, bool pad) {
  std::size_t width = 0;
  if (pad)
    for (const SecRow& row : sec.rows()) width = std::max(width, to_string(row.pair).size());
  std::string out;
  for (const SecRow& row : sec.rows()) {
    const std::string pair = to_string(row.pair);
    out += std::string(indent) + pair + std::string(width > pair.size() ? width - pair.size() : 0, ' ') + " :";
    for (Rel v : row.values) {
      out += ' ';
      out += to_char(v);
    }
    out += '\n';
  }
  return out;
}

}  // namespace

std::string to_string(const SecMatrix& sec) { return rows_text(sec, "", false); }

std::string sec_rows_text(const SecMatrix& sec, std::string_view indent) { return rows_text(sec, indent, true); }

}  // namespace lam
