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

std::vector<std::vector<std::string>> parse_csv(std::string_view text) {
    std::vector<std::vector<std::string>> rows;
    std::vector<std::string> row;
    std::string field;
    bool quoted = false, in_row = false;
    for (std::size_t i = 0; i < text.size(); ++i) {
        const char c = text[i];
        in_row = true;
        if (quoted) {
            if (c != '"') field += c;
            else if (i + 1 < text.size() && text[i + 1] == '"') field += '"', ++i;
            else quoted = false;
        } else if (c == '"') {
            quoted = true;
        } else if (c == ',') {
            row.push_back(std::move(field));
            field.clear();
        } else if (c == '\n' || c == '\r') {
            if (c == '\r' && i + 1 < text.size() && text[i + 1] == '\n') ++i;
            row.push_back(std::move(field));
            field.clear();
            rows.push_back(std::move(row));
            row.clear();
            in_row = false;
        } else {
            field += c;
        }
    }
    if (in_row) {
        row.push_back(std::move(field));
        rows.push_back(std::move(row));
    }
    return rows;
}

}  // namespace neuroloop::io
