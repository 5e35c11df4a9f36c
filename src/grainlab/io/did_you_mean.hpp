#pragma once
// "Did you mean" suggestions for misspelt keys and names, by edit distance.
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace grainlab::io {

// Edit distance (insertions, deletions, substitutions, swaps of adjacent characters),
// case-sensitive.
std::size_t edit_distance(std::string_view a, std::string_view b);

// The closest candidate when it is close enough to be a plausible typo (distance at most
// max(1, |word| / 3), or one is a case-insensitive match of the other).
std::optional<std::string> closest_match(std::string_view word,
                                         const std::vector<std::string>& candidates);

}  // namespace grainlab::io
