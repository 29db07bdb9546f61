#pragma once
// The touching relation between two objects (thesis 2.1.1.2).

#include <cstdint>
#include <optional>

namespace lam {

/// N: not touching, T: touching, A: absent (no information, e.g. an object is not visible),
/// Any: don't care ('*'), which only appears in definitions, never in observations.
enum class Rel : std::uint8_t { N, T, A, Any };

/// The letter of a relation as written in `.act` files and tables: 'N', 'T', 'A' or '*'.
char to_char(Rel rel);

/// The relation a letter stands for, or nothing when the letter is not one of N, T, A, '*'.
std::optional<Rel> rel_from_char(char c);

/// True when an observed relation satisfies a defined one: equal, or the definition is don't-care.
constexpr bool matches(Rel defined, Rel observed) {
  return defined == Rel::Any || defined == observed;
}

/// True when two defined relations can describe the same object pair (equal or either is '*').
constexpr bool agrees(Rel a, Rel b) { return a == Rel::Any || b == Rel::Any || a == b; }

}  // namespace lam
