#include "neuroloop/core/error.hpp"

#include <fmt/format.h>

namespace neuroloop::core {

std::string source_loc::str() const {
    if (line <= 0) return file.empty() ? std::string("<input>") : file;
    return fmt::format("{}:{}:{}", file, line, col);
}

namespace {
std::string compose(const source_loc& loc, const std::string& what, const std::string& expected) {
    if (expected.empty()) return fmt::format("{}: {}", loc.str(), what);
    return fmt::format("{}: {} (expected {})", loc.str(), what, expected);
}
}  // namespace

input_error::input_error(source_loc loc, std::string what, std::string expected)
    : std::runtime_error(compose(loc, what, expected)), loc_(std::move(loc)) {}

numerical_error::numerical_error(const std::string& element, double t_ms, const std::string& what)
    : std::runtime_error(fmt::format("numerical failure in {} at t = {:.3f} ms: {}", element, t_ms, what)) {}

}  // namespace neuroloop::core
