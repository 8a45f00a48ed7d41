#pragma once
// "did you mean" for misspelt names.
#include <string>
#include <string_view>
#include <vector>

namespace neuroloop::core {

/// The candidate closest to `word` by edit distance, or "" when none is plausibly meant.
std::string closest_match(std::string_view word, const std::vector<std::string>& candidates);

/// ", did you mean 'x'?" or "".
std::string did_you_mean(std::string_view word, const std::vector<std::string>& candidates);

/// "'a', 'b' or 'c'" for an (expected ...) clause.
std::string one_of(const std::vector<std::string>& candidates);

}  // namespace neuroloop::core
