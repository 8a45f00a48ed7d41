#include "av_output.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdint>

#include <fmt/format.h>

#include "neuroloop/io/output_file.hpp"

namespace neuroloop::io {

namespace {
int write_bytes(void* fd, std::uint8_t* bytes, int n) {
    for (int done = 0; done < n;) {
        const ssize_t w = ::write(*static_cast<int*>(fd), bytes + done, static_cast<std::size_t>(n - done));
        if (w < 0 && errno == EINTR) continue;
        if (w < 0) return AVERROR(errno);
        done += static_cast<int>(w);
    }
    return n;
}

std::int64_t seek_bytes(void* fd, std::int64_t offset, int whence) {
    if (whence == AVSEEK_SIZE) {
        struct stat st {};
        return ::fstat(*static_cast<int*>(fd), &st) == 0 ? st.st_size : AVERROR(errno);
    }
    const off_t at = ::lseek(*static_cast<int*>(fd), offset, whence & ~AVSEEK_FORCE);
    return at < 0 ? AVERROR(errno) : at;
}
}  // namespace

int av_output::open(AVFormatContext* out, const std::string& path) {
    // O_EXCL with O_CREAT never follows a link at the name
    fd_ = ::open(path.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_NOFOLLOW | O_CLOEXEC, 0666);
    if (fd_ < 0) {
        if (errno == EEXIST) throw write_error(fmt::format("cannot create {}: it exists already (a file or link this run did not write)", path));
        return AVERROR(errno);
    }
    constexpr int buffer_bytes = 1 << 16;
    auto* buffer = static_cast<std::uint8_t*>(av_malloc(buffer_bytes));
    bytes_ = buffer ? avio_alloc_context(buffer, buffer_bytes, 1, &fd_, nullptr, write_bytes, seek_bytes) : nullptr;
    if (!bytes_) {
        av_free(buffer);
        return AVERROR(ENOMEM);
    }
    out->pb = bytes_;
    return 0;
}

bool av_output::close() {
    if (!bytes_) {
        if (fd_ >= 0) ::close(fd_), fd_ = -1;
        return true;
    }
    avio_flush(bytes_);
    bool ok = bytes_->error >= 0;
    av_freep(&bytes_->buffer);
    avio_context_free(&bytes_);
    ok = ::close(fd_) == 0 && ok;
    fd_ = -1;
    return ok;
}

}  // namespace neuroloop::io
