#pragma once
// Errors that leave the engine: bad input (exit 2) and numerical failure (exit 3).
#include <stdexcept>
#include <string>

namespace neuroloop::core {

/// Where a value was written: file, 1-based line and column (0 when unknown).
struct source_loc {
    std::string file;
    int line = 0;
    int col = 0;

    /// "file:line:col", or just "file" when the position is unknown.
    std::string str() const;
};

/// Bad input: printed like a compiler diagnostic, `file:line:col: path: what (expected ...)`.
class input_error : public std::runtime_error {
public:
    input_error(source_loc loc, std::string what, std::string expected = {});
    const source_loc& loc() const { return loc_; }

private:
    source_loc loc_;
};

/// A state variable became NaN or diverged; names the element and the simulated time.
class numerical_error : public std::runtime_error {
public:
    numerical_error(const std::string& element, double t_ms, const std::string& what);
};

/// Exit codes of the run-directory contract: 130 after SIGINT (Ctrl-C), 143 after SIGTERM.
enum exit_code : int { exit_ok = 0, exit_bad_input = 2, exit_numerical = 3, exit_interrupted = 130, exit_terminated = 143 };

/// A value as echoed in a message: whole up to `max_chars` bytes, else its start and "…"
/// (cut on a UTF-8 character boundary), so a 100 kB name does not flood the terminal.
std::string echo(const std::string& value, std::size_t max_chars = 80);

}  // namespace neuroloop::core
