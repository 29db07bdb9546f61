#pragma once
// The semantic event chain (SEC) matrix of an action (thesis 2.1.1.2–2.1.1.3).

#include <string>
#include <vector>

#include "lam/core/rel.hpp"
#include "lam/core/role.hpp"

namespace lam {

/// A row's type, derived from its values (thesis 2.1.1.3).
enum class RowType {
  variable,   ///< the relation changes during the action
  constant,   ///< one value throughout (don't-care cells aside): a precondition that must hold
  dont_care,  ///< every cell is '*'
  absent,     ///< every cell is A: no object, no information
};

std::string_view row_type_name(RowType type);

struct SecRow {
  RolePair pair;
  std::vector<Rel> values;

  RowType type() const;
};

/// One row per role pair, one column per state. Rows are kept in the order they were written.
/// The matrix itself does not insist on equal row lengths: validate_action() reports that.
class SecMatrix {
 public:
  SecMatrix() = default;
  explicit SecMatrix(std::vector<SecRow> rows) : rows_(std::move(rows)) {}

  const std::vector<SecRow>& rows() const { return rows_; }
  /// The number of columns (states): the length of the first row, 0 when there is no row.
  std::size_t columns() const { return rows_.empty() ? 0 : rows_.front().values.size(); }
  /// Column `c` (0-based) as one value per row; rows too short for it give Rel::A.
  std::vector<Rel> column(std::size_t c) const;
  /// The index of the row for this pair (in either order), or -1.
  int find(const RolePair& pair) const;

 private:
  std::vector<SecRow> rows_;
};

/// True when every observed cell satisfies the defined one (don't-cares match anything).
/// Matrices of different shapes never match.
bool sec_matches(const SecMatrix& defined, const SecMatrix& observed);

/// The rows as lines of letters, "manipulator, main : N T T T N", for messages and tests.
std::string to_string(const SecMatrix& sec);

}  // namespace lam
