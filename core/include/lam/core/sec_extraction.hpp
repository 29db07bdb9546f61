#pragma once
// SEC extraction from a relation time series, and comparison with a definition.

#include <string>
#include <vector>

#include "lam/core/sec.hpp"

namespace lam {

/// Samples of the relations of fixed role pairs over time: samples[t][r] is row r at time t.
struct RelationSeries {
  std::vector<RolePair> pairs;
  std::vector<std::vector<Rel>> samples;
};

/// The SEC of a series: one column per change, repeated columns dropped (thesis 2.1.1.2).
SecMatrix extract_sec(const RelationSeries& series);

/// Differences between a definition and an observation. Don't-care cells match anything;
/// rows are matched by role pair, so the observation may list them in another order.
struct SecComparison {
  bool equal = false;
  std::vector<std::string> differences;  ///< sentences naming row and column
};

SecComparison compare_sec(const SecMatrix& defined, const SecMatrix& observed);

}  // namespace lam
