#include "neuroloop/io/csv.hpp"

#include <iterator>

namespace neuroloop::io {

bool csv_needs_quotes(std::string_view field) { return field.find_first_of(",\"\r\n") != std::string_view::npos; }

void append_csv_field(fmt::memory_buffer& out, std::string_view field) {
    if (!csv_needs_quotes(field)) {
        out.append(field.data(), field.data() + field.size());
        return;
    }
    out.push_back('"');
    for (char c : field) {
        if (c == '"') out.push_back('"');
        out.push_back(c);
    }
    out.push_back('"');
}

std::string csv_field(std::string_view field) {
    fmt::memory_buffer b;
    append_csv_field(b, field);
    return fmt::to_string(b);
}

}  // namespace neuroloop::io
