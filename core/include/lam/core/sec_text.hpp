#pragma once
// A SEC as the `.act` language writes it (docs/dsl.md): one row a line, the role pairs padded to
// one width so that the columns line up. Used by every writer of actions (the learner, the
// compiler).

#include <string>
#include <string_view>

#include "lam/core/sec.hpp"

namespace lam {

/// The rows of a `sec { … }` block, each line starting with `indent`:
/// "    manipulator, main  : N T T T N".
std::string sec_rows_text(const SecMatrix& sec, std::string_view indent);

}  // namespace lam
