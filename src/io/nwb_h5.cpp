#include "nwb_h5.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <random>

#include <fmt/format.h>

#include "neuroloop/io/output_file.hpp"

namespace neuroloop::io::h5 {

namespace {
// HDF5 prints its own error stack to stderr by default; a write_error says it once instead
hid_t check(hid_t id, const std::string& what) {
    if (id < 0) throw write_error(fmt::format("HDF5: cannot {}", what));
    return id;
}

void check(herr_t status, const std::string& what) {
    if (status < 0) throw write_error(fmt::format("HDF5: cannot {}", what));
}

handle utf8_string_type() {
    handle t(check(H5Tcopy(H5T_C_S1), "copy the string type"), H5Tclose);
    check(H5Tset_size(t.get(), H5T_VARIABLE), "make a string type");
    check(H5Tset_cset(t.get(), H5T_CSET_UTF8), "make a string type");
    return t;
}

handle space_of(std::size_t n) {
    const hsize_t dims[1] = {n};
    return handle(check(H5Screate_simple(1, dims, nullptr), "make a dataspace"), H5Sclose);
}

handle scalar_space() { return handle(check(H5Screate(H5S_SCALAR), "make a dataspace"), H5Sclose); }

// the file type is little-endian whatever the machine, as h5py and NWB tools expect
void write_array(hid_t loc, const std::string& name, hid_t file_type, hid_t mem_type, std::size_t n, const void* data) {
    const auto space = space_of(n);
    handle d(check(H5Dcreate2(loc, name.c_str(), file_type, space.get(), H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), "create dataset " + name),
             H5Dclose);
    if (n) check(H5Dwrite(d.get(), mem_type, H5S_ALL, H5S_ALL, H5P_DEFAULT, data), "write dataset " + name);
}

void write_attr(hid_t obj, const std::string& name, hid_t type, hid_t space, const void* data) {
    handle a(check(H5Acreate2(obj, name.c_str(), type, space, H5P_DEFAULT, H5P_DEFAULT), "create attribute " + name), H5Aclose);
    check(H5Awrite(a.get(), type, data), "write attribute " + name);
}

std::vector<const char*> c_strings(const std::vector<std::string>& v) {
    std::vector<const char*> p;
    p.reserve(v.size());
    for (const auto& s : v) p.push_back(s.c_str());
    return p;
}
}  // namespace

handle::handle(hid_t id, herr_t (*close)(hid_t)) : id_(id), close_(close) {}

handle::~handle() {
    if (id_ >= 0) close_(id_);
}

file::file(std::string path) : path_(std::move(path)), part_(path_ + ".part") {
    H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
    // created by open(O_EXCL) first, as output_file does, so a planted file or link is refused
    const int fd = ::open(part_.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_NOFOLLOW | O_CLOEXEC, 0666);
    if (fd < 0) {
        const int e = errno;
        throw write_error(e == EEXIST ? fmt::format("cannot create {}: it exists already (a file or link this run did not write)", part_)
                                      : fmt::format("cannot create {}: {}", part_, std::strerror(e)));
    }
    ::close(fd);
    const hid_t f = H5Fcreate(part_.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT);
    if (f < 0) {
        std::remove(part_.c_str());
        throw write_error(fmt::format("HDF5: cannot create {}", part_));
    }
    h_ = handle(f, H5Fclose);
}

file::~file() {
    if (!published_) {
        h_ = handle();
        std::remove(part_.c_str());
    }
}

void file::publish() {
    check(H5Fflush(h_.get(), H5F_SCOPE_GLOBAL), "write " + part_);
    h_ = handle();
    if (std::rename(part_.c_str(), path_.c_str()) != 0)
        throw write_error(fmt::format("cannot rename {} to {}: {}", part_, path_, std::strerror(errno)));
    published_ = true;
}

handle group(hid_t loc, const std::string& name) {
    return handle(check(H5Gcreate2(loc, name.c_str(), H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), "create group " + name), H5Gclose);
}

handle dataset(hid_t loc, const std::string& name) {
    return handle(check(H5Dopen2(loc, name.c_str(), H5P_DEFAULT), "open dataset " + name), H5Dclose);
}

std::string uuid() {
    static thread_local std::mt19937_64 rng{std::random_device{}()};
    const std::uint64_t hi = (rng() & ~0xF000ULL) | 0x4000ULL;                       // version 4
    const std::uint64_t lo = (rng() & 0x3FFFFFFFFFFFFFFFULL) | 0x8000000000000000ULL;  // variant 1
    return fmt::format("{:08x}-{:04x}-{:04x}-{:04x}-{:012x}", hi >> 32, (hi >> 16) & 0xFFFF, hi & 0xFFFF, lo >> 48,
                       lo & 0xFFFFFFFFFFFFULL);
}

void write(hid_t loc, const std::string& name, const std::vector<double>& v) {
    write_array(loc, name, H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, v.size(), v.data());
}

void write(hid_t loc, const std::string& name, const std::vector<std::int64_t>& v) {
    write_array(loc, name, H5T_STD_I64LE, H5T_NATIVE_INT64, v.size(), v.data());
}

void write(hid_t loc, const std::string& name, const std::vector<std::uint64_t>& v) {
    write_array(loc, name, H5T_STD_U64LE, H5T_NATIVE_UINT64, v.size(), v.data());
}

void write(hid_t loc, const std::string& name, const std::vector<std::string>& v) {
    const auto t = utf8_string_type();
    const auto p = c_strings(v);
    write_array(loc, name, t.get(), t.get(), p.size(), p.data());
}

void write(hid_t loc, const std::string& name, const std::string& text) {
    const auto t = utf8_string_type();
    const auto space = scalar_space();
    handle d(check(H5Dcreate2(loc, name.c_str(), t.get(), space.get(), H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), "create dataset " + name),
             H5Dclose);
    const char* p = text.c_str();
    check(H5Dwrite(d.get(), t.get(), H5S_ALL, H5S_ALL, H5P_DEFAULT, &p), "write dataset " + name);
}

void attr(hid_t obj, const std::string& name, const std::string& text) {
    const auto t = utf8_string_type();
    const char* p = text.c_str();
    write_attr(obj, name, t.get(), scalar_space().get(), &p);
}

void attr(hid_t obj, const std::string& name, const std::vector<std::string>& texts) {
    const auto t = utf8_string_type();
    const auto p = c_strings(texts);
    write_attr(obj, name, t.get(), space_of(p.size()).get(), p.data());
}

void attr_f32(hid_t obj, const std::string& name, float v) { write_attr(obj, name, H5T_NATIVE_FLOAT, scalar_space().get(), &v); }

void attr_f64(hid_t obj, const std::string& name, double v) { write_attr(obj, name, H5T_NATIVE_DOUBLE, scalar_space().get(), &v); }

void attr_i32(hid_t obj, const std::string& name, std::int32_t v) { write_attr(obj, name, H5T_NATIVE_INT32, scalar_space().get(), &v); }

void attr_u32(hid_t obj, const std::string& name, const std::vector<std::uint32_t>& v) {
    write_attr(obj, name, H5T_NATIVE_UINT32, space_of(v.size()).get(), v.data());
}

void attr_ref(hid_t obj, const std::string& name, const std::string& target_path) {
    hobj_ref_t ref;
    check(H5Rcreate(&ref, obj, target_path.c_str(), H5R_OBJECT, -1), "refer to " + target_path);
    write_attr(obj, name, H5T_STD_REF_OBJ, scalar_space().get(), &ref);
}

}  // namespace neuroloop::io::h5
