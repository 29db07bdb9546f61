#include "lam/core/sec.hpp"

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

std::string to_string(const SecMatrix& sec) {
  std::string out;
  for (const SecRow& row : sec.rows()) {
    out += to_string(row.pair) + " :";
    for (Rel v : row.values) {
      out += ' ';
      out += to_char(v);
    }
    out += '\n';
  }
  return out;
}

}  // namespace lam
