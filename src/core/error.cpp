#include "neuroloop/core/error.hpp"

#include <fmt/format.h>

namespace neuroloop::core {

std::string source_loc::str() const {
    // a path is echoed like any value: a 5000-character name must not hide the message
    if (line <= 0) return file.empty() ? std::string("<input>") : echo(file, 240);
    return fmt::format("{}:{}:{}", echo(file, 240), line, col);
}

std::string echo(const std::string& value, std::size_t max_chars) {
    if (value.size() <= max_chars) return value;
    std::size_t cut = max_chars;
    while (cut > 0 && (static_cast<unsigned char>(value[cut]) & 0xC0) == 0x80) --cut;  // not inside a character
    return value.substr(0, cut) + "…";
}

namespace {
// the last guard against a message flooding the terminal: a name nobody echoed short (a 100 kB
// population name) still ends the message at a readable length
constexpr std::size_t max_part_chars = 600;

std::string compose(const source_loc& loc, const std::string& what, const std::string& expected) {
    if (expected.empty()) return fmt::format("{}: {}", loc.str(), echo(what, max_part_chars));
    return fmt::format("{}: {} (expected {})", loc.str(), echo(what, max_part_chars), echo(expected, max_part_chars));
}
}  // namespace

input_error::input_error(source_loc loc, std::string what, std::string expected)
    : std::runtime_error(compose(loc, what, expected)), loc_(std::move(loc)) {}

numerical_error::numerical_error(const std::string& element, double t_ms, const std::string& what)
    : std::runtime_error(fmt::format("numerical failure in {} at t = {:.3f} ms: {}", element, t_ms, what)) {}

}  // namespace neuroloop::core
