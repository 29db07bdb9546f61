#include "lam/core/rel.hpp"

namespace lam {

char to_char(Rel rel) {
  switch (rel) {
    case Rel::N: return 'N';
    case Rel::T: return 'T';
    case Rel::A: return 'A';
    case Rel::Any: return '*';
  }
  return '?';
}

std::optional<Rel> rel_from_char(char c) {
  switch (c) {
    case 'N': return Rel::N;
    case 'T': return Rel::T;
    case 'A': return Rel::A;
    case '*': return Rel::Any;
    default: return std::nullopt;
  }
}

}  // namespace lam
