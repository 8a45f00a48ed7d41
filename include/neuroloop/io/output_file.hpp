#pragma once
// Output files that are complete or plainly not: written to <name>.part and renamed on close().
// A run that does not reach close() (a write error, an internal error, a kill) leaves the
// .part file with the whole rows it had, so nothing partial ever looks complete.
#include <cstdint>
#include <stdexcept>
#include <string>
#include <string_view>

#include <fmt/format.h>

#include "neuroloop/io/csv.hpp"

namespace neuroloop::io {

/// An output file could not be created, written or renamed; names the file and the system's reason.
class write_error : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

class output_file {
public:
    /// Creates `path`.part; refuses (write_error) if that name exists already, even as a dangling
    /// link, or if its folder is a link, so a planted link or an earlier file is never written
    /// through or over. The folder is opened once: creation and rename happen in that folder.
    explicit output_file(std::string path);
    ~output_file();  ///< writes out what is buffered and closes, but does not publish: close() does
    output_file(const output_file&) = delete;
    output_file& operator=(const output_file&) = delete;

    /// Appends formatted text to an in-memory block; nothing is written before end_row(), so the
    /// file only ever holds whole rows. No allocation and no stdio lock per row.
    template <class... Args>
    void print(fmt::format_string<Args...> f, Args&&... args) {
        fmt::format_to(std::back_inserter(buf_), f, std::forward<Args>(args)...);
    }
    /// Appends whole rows (or a whole file's content).
    void write(std::string_view s) {
        buf_.append(s.data(), s.data() + s.size());
        if (buf_.size() >= block) drain();
    }
    /// Appends text and unsigned integers without a format string: the spike rows of a busy
    /// network are the hottest output, and this is several times cheaper than print().
    void put(std::string_view s) { buf_.append(s.data(), s.data() + s.size()); }
    void put(char c) { buf_.push_back(c); }
    void put_uint(std::uint64_t v, int min_digits = 1) {
        char digits[20];
        int n = 0;
        do digits[n++] = static_cast<char>('0' + v % 10), v /= 10;
        while (v || n < min_digits);
        while (n) buf_.push_back(digits[--n]);
    }
    /// Appends one CSV field, quoted if it needs to be.
    void put_field(std::string_view s) { append_csv_field(buf_, s); }
    /// Ends a row: writes the block out when it is full.
    void end_row() {
        buf_.push_back('\n');
        if (buf_.size() >= block) drain();
    }
    /// Writes out the rows buffered so far; throws write_error.
    void flush() { drain(); }
    /// Writes the rest, closes and renames into place; throws write_error.
    void close();
    const std::string& path() const { return path_; }

private:
    static constexpr std::size_t block = 64 * 1024;  // small enough not to evict the brain's state from L2
    void drain();
    [[noreturn]] void fail(const char* what);
    std::string path_, part_, name_;
    int fd_ = -1, dir_fd_ = -1;
    long long size_ = 0;   ///< bytes written so far, all of them whole rows
    bool failed_ = false;  ///< a write failed: what follows in the buffer would not join up
    fmt::memory_buffer buf_;
};

/// Writes `content` to `path` through output_file.
void write_file(const std::string& path, std::string_view content);

}  // namespace neuroloop::io
