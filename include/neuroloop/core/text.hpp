#pragma once
// Checks on text read from input files, before it becomes a name in outputs.
#include <cstddef>
#include <optional>
#include <string_view>

namespace neuroloop::core {

/// The offset of the first byte that is not part of well-formed UTF-8 (overlong forms,
/// surrogates and code points past U+10FFFF count as malformed), or nothing if all is well.
std::optional<std::size_t> first_invalid_utf8(std::string_view text);

/// True for a name that is safe as one file or directory name on any system: 1 to 100 of
/// A–Z a–z 0–9 _ - ., not starting with a dot.
bool is_plain_name(std::string_view name);

}  // namespace neuroloop::core
