#pragma once
// Output files that are complete or absent: written to <name>.part and renamed on close().
#include <cstdio>
#include <string>

#include <fmt/format.h>

namespace neuroloop::io {

class output_file {
public:
    /// Opens `path`.part for writing; throws std::runtime_error if it cannot.
    explicit output_file(std::string path);
    ~output_file();  ///< closes (and so publishes) if close() was not called
    output_file(const output_file&) = delete;
    output_file& operator=(const output_file&) = delete;

    /// Appends formatted text. Short lines format on the stack: no allocation per row.
    template <class... Args>
    void print(fmt::format_string<Args...> f, Args&&... args) {
        fmt::memory_buffer buf;
        fmt::format_to(std::back_inserter(buf), f, std::forward<Args>(args)...);
        std::fwrite(buf.data(), 1, buf.size(), file_);
    }
    void write(const std::string& s) { std::fwrite(s.data(), 1, s.size(), file_); }
    void flush() { std::fflush(file_); }
    /// Flushes, closes and renames into place.
    void close();
    const std::string& path() const { return path_; }

private:
    std::string path_;
    std::FILE* file_ = nullptr;
};

/// Writes `content` to `path` through output_file.
void write_file(const std::string& path, const std::string& content);

}  // namespace neuroloop::io
