#pragma once
// Output files that are complete or absent: written to <name>.part and renamed on close().
#include <cstdio>
#include <cstdint>
#include <string>
#include <string_view>

#include <fmt/format.h>

namespace neuroloop::io {

class output_file {
public:
    /// Opens `path`.part for writing; throws std::runtime_error if it cannot.
    explicit output_file(std::string path);
    ~output_file();  ///< closes (and so publishes) if close() was not called
    output_file(const output_file&) = delete;
    output_file& operator=(const output_file&) = delete;

    /// Appends formatted text to an in-memory block that is written out every 64 KiB: no
    /// allocation and no stdio lock per row.
    template <class... Args>
    void print(fmt::format_string<Args...> f, Args&&... args) {
        fmt::format_to(std::back_inserter(buf_), f, std::forward<Args>(args)...);
        if (buf_.size() >= block) drain();
    }
    void write(const std::string& s) {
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
    /// Ends a row: writes the block out when it is full.
    void end_row() {
        buf_.push_back('\n');
        if (buf_.size() >= block) drain();
    }
    void flush() {
        drain();
        std::fflush(file_);
    }
    /// Flushes, closes and renames into place.
    void close();
    const std::string& path() const { return path_; }

private:
    static constexpr std::size_t block = 64 * 1024;  // small enough not to evict the brain's state from L2
    void drain();
    std::string path_;
    std::FILE* file_ = nullptr;
    fmt::memory_buffer buf_;
};

/// Writes `content` to `path` through output_file.
void write_file(const std::string& path, const std::string& content);

}  // namespace neuroloop::io
