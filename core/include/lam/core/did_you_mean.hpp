#pragma once
// Suggestions for misspelt names.

#include <optional>
#include <span>
#include <string>
#include <string_view>

namespace lam {

/// Edit distance (insertions, deletions, substitutions, adjacent swaps).
std::size_t edit_distance(std::string_view a, std::string_view b);

/// The candidate closest to `name` when it is close enough to be a likely typo.
std::optional<std::string> closest_match(std::string_view name,
                                         std::span<const std::string> candidates);

/// " (did you mean 'x'?)" or "" — ready to append to a message.
std::string did_you_mean(std::string_view name, std::span<const std::string> candidates);

}  // namespace lam
