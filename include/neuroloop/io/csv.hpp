#pragma once
// CSV fields as RFC 4180 has them: a field holding a comma, a double quote or a line break is
// quoted, its quotes doubled. Every CSV writer goes through here, so a population, robot or
// signal name or an actor's line with a comma cannot shift the columns of a row.
#include <string>
#include <string_view>
#include <vector>

#include <fmt/format.h>

namespace neuroloop::io {

/// True when `field` must be quoted: it holds a comma, a double quote, CR or LF.
bool csv_needs_quotes(std::string_view field);

/// Appends `field` to `out` as one CSV field, quoted only when needed; allocates nothing while
/// `out` has room.
void append_csv_field(fmt::memory_buffer& out, std::string_view field);

/// `field` as one CSV field: for names a writer quotes once when it is built.
std::string csv_field(std::string_view field);

/// The rows of CSV text as the writers above produce it (quoted fields may hold commas, quotes
/// and line breaks); a last row without its line break is kept, an empty text has no rows.
std::vector<std::vector<std::string>> parse_csv(std::string_view text);

}  // namespace neuroloop::io
