#include "neuroloop/core/input_file.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

#include <fmt/format.h>

namespace neuroloop::core {

namespace {

std::string kind_of(mode_t mode) {
    if (S_ISDIR(mode)) return "is a directory";
    if (S_ISFIFO(mode)) return "is a FIFO";
    if (S_ISCHR(mode) || S_ISBLK(mode)) return "is a device";
    if (S_ISSOCK(mode)) return "is a socket";
    return "is not a regular file";
}

[[noreturn]] void refuse(const std::string& path, const source_loc& loc, const std::string& what, const std::string& why) {
    throw input_error(loc, fmt::format("{} '{}' {}", what, echo(path), why), "a readable regular file");
}

}  // namespace

void require_regular_file(const std::string& path, const source_loc& loc, const std::string& what, std::uintmax_t max_bytes) {
    if (path.empty()) refuse(path, loc, what, "is an empty path");
    struct stat st {};
    if (::stat(path.c_str(), &st) != 0) {
        const int e = errno;
        if (e == ENOENT) refuse(path, loc, what, "not found");
        if (e == ENAMETOOLONG) refuse(path, loc, what, fmt::format("has a name too long for the system ({} characters)", path.size()));
        refuse(path, loc, what, fmt::format("cannot be read: {}", std::strerror(e)));
    }
    if (!S_ISREG(st.st_mode)) refuse(path, loc, what, kind_of(st.st_mode));
    if (static_cast<std::uintmax_t>(st.st_size) > max_bytes)
        throw input_error(loc, fmt::format("{} '{}' has {} bytes, more than any input of its kind", what, echo(path), st.st_size),
                          fmt::format("at most {} MiB", max_bytes >> 20));
}

std::string read_input_file(const std::string& path, const source_loc& loc, const std::string& what, std::uintmax_t max_bytes) {
    require_regular_file(path, loc, what, max_bytes);
    // O_NONBLOCK: should the path have become a FIFO since the stat, open() still returns
    const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC | O_NONBLOCK);
    if (fd < 0) refuse(path, loc, what, fmt::format("cannot be opened: {}", std::strerror(errno)));
    std::string text;
    char buf[65536];
    for (;;) {
        const ssize_t n = ::read(fd, buf, sizeof buf);
        if (n < 0 && errno == EINTR) continue;
        if (n <= 0) {
            const int e = errno;
            ::close(fd);
            if (n < 0) refuse(path, loc, what, fmt::format("cannot be read: {}", std::strerror(e)));
            return text;
        }
        text.append(buf, static_cast<std::size_t>(n));
        if (text.size() > max_bytes) {
            ::close(fd);
            refuse(path, loc, what, fmt::format("holds more than {} MiB", max_bytes >> 20));
        }
    }
}

}  // namespace neuroloop::core
