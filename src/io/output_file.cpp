#include "neuroloop/io/output_file.hpp"

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <stdexcept>

namespace neuroloop::io {

output_file::output_file(std::string path) : path_(std::move(path)) {
    file_ = std::fopen((path_ + ".part").c_str(), "wb");
    if (!file_) throw std::runtime_error("cannot write " + path_ + ": " + std::strerror(errno));
    buf_.reserve(block + 4096);
}

void output_file::drain() {
    std::fwrite(buf_.data(), 1, buf_.size(), file_);
    buf_.clear();
}

output_file::~output_file() {
    try {
        close();
    } catch (...) {
    }
}

void output_file::close() {
    if (!file_) return;
    drain();
    const bool ok = std::fclose(file_) == 0;
    file_ = nullptr;
    if (!ok) throw std::runtime_error("cannot write " + path_ + ": " + std::strerror(errno));
    std::filesystem::rename(path_ + ".part", path_);
}

void write_file(const std::string& path, const std::string& content) {
    output_file f(path);
    f.write(content);
    f.close();
}

}  // namespace neuroloop::io
