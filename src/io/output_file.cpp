#include "neuroloop/io/output_file.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>

namespace neuroloop::io {

output_file::output_file(std::string path) : path_(std::move(path)), part_(path_ + ".part") {
    // the folder is opened once, not through a link (a planted `inputs` link would send the file
    // elsewhere), and the file is created and renamed relative to it
    const std::filesystem::path p(path_);
    const std::string folder = p.has_parent_path() ? p.parent_path().string() : std::string(".");
    name_ = p.filename().string();
    dir_fd_ = ::open(folder.c_str(), O_RDONLY | O_DIRECTORY | O_NOFOLLOW | O_CLOEXEC);
    if (dir_fd_ < 0) {
        const int e = errno;
        throw write_error(e == ELOOP || e == ENOTDIR ? fmt::format("cannot create {}: {} is a link or not a folder (one this run did not make)", part_, folder)
                                                     : fmt::format("cannot create {}: {}: {}", part_, folder, std::strerror(e)));
    }
    // O_EXCL with O_CREAT never follows a link at the name (POSIX), O_NOFOLLOW says so twice
    fd_ = ::openat(dir_fd_, (name_ + ".part").c_str(), O_WRONLY | O_CREAT | O_EXCL | O_NOFOLLOW | O_CLOEXEC, 0666);
    if (fd_ < 0) {
        const int e = errno;
        ::close(dir_fd_);
        throw write_error(e == EEXIST ? fmt::format("cannot create {}: it exists already (a file or link this run did not write)", part_)
                                      : fmt::format("cannot create {}: {}", part_, std::strerror(e)));
    }
    buf_.reserve(block + 4096);
}

void output_file::fail(const char* what) {
    failed_ = true;
    throw write_error(fmt::format("cannot {} {}: {}", what, part_, std::strerror(errno)));
}

void output_file::drain() {
    if (failed_) return buf_.clear();
    const char* p = buf_.data();
    std::size_t left = buf_.size();
    const auto whole_rows = static_cast<off_t>(size_);
    while (left) {
        const ssize_t n = ::write(fd_, p, left);
        if (n < 0 && errno == EINTR) continue;
        if (n <= 0) {
            // a short write ended inside a row: cut back to the rows before this block
            const int e = errno;
            buf_.clear();
            [[maybe_unused]] const int cut = ::ftruncate(fd_, whole_rows);  // best effort: the error is e
            errno = e;
            fail("write");
        }
        p += n, left -= static_cast<std::size_t>(n), size_ += n;
    }
    buf_.clear();
}

output_file::~output_file() {
    if (fd_ >= 0) {
        try {
            drain();  // a failed run keeps every whole row it had, still under the .part name
        } catch (...) {
        }
        ::close(fd_);
    }
    if (dir_fd_ >= 0) ::close(dir_fd_);
}

void output_file::close() {
    if (fd_ < 0) return;
    drain();
    if (failed_) throw write_error(fmt::format("{} is incomplete: an earlier write failed", part_));
    const int fd = fd_;
    fd_ = -1;
    if (::close(fd) != 0) fail("write");
    if (::renameat(dir_fd_, (name_ + ".part").c_str(), dir_fd_, name_.c_str()) != 0)
        throw write_error(fmt::format("cannot rename {} to {}: {}", part_, path_, std::strerror(errno)));
}

void write_file(const std::string& path, std::string_view content) {
    output_file f(path);
    f.write(content);
    f.close();
}

}  // namespace neuroloop::io
