#include "lam/core/sec_extraction.hpp"

#include <fmt/format.h>

namespace lam {

SecMatrix extract_sec(const RelationSeries& series) {
  std::vector<std::vector<Rel>> columns;
  for (const auto& sample : series.samples) {
    if (columns.empty() || columns.back() != sample) columns.push_back(sample);
  }
  std::vector<SecRow> rows;
  for (std::size_t r = 0; r < series.pairs.size(); ++r) {
    SecRow row{series.pairs[r], {}};
    for (const auto& c : columns) row.values.push_back(r < c.size() ? c[r] : Rel::A);
    rows.push_back(std::move(row));
  }
  return SecMatrix(std::move(rows));
}

SecComparison compare_sec(const SecMatrix& defined, const SecMatrix& observed) {
  SecComparison out;
  if (defined.columns() != observed.columns())
    out.differences.push_back(fmt::format("the definition has {} columns, the observation {}",
                                          defined.columns(), observed.columns()));
  for (const SecRow& d : defined.rows()) {
    const int o = observed.find(d.pair);
    if (o < 0) {
      if (d.type() != RowType::dont_care)
        out.differences.push_back(fmt::format("row '{}' was not observed", to_string(d.pair)));
      continue;
    }
    const auto& ov = observed.rows()[o].values;
    for (std::size_t c = 0; c < d.values.size() && c < ov.size(); ++c) {
      if (!matches(d.values[c], ov[c])) {
        out.differences.push_back(fmt::format("row '{}', column {}: expected {}, observed {}",
                                              to_string(d.pair), c + 1, to_char(d.values[c]),
                                              to_char(ov[c])));
      }
    }
  }
  out.equal = out.differences.empty();
  return out;
}

}  // namespace lam
