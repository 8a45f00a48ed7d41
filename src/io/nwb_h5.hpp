#pragma once
// A thin layer over the HDF5 C library for the run's exports: files published by rename like
// output_file, groups, 1-D datasets and attributes, each call checked and turned into write_error.
#include <hdf5.h>

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

namespace neuroloop::io::h5 {

/// An HDF5 handle closed with its own close function.
class handle {
public:
    handle() = default;
    explicit handle(hid_t id, herr_t (*close)(hid_t));
    handle(handle&& o) noexcept : id_(o.id_), close_(o.close_) { o.id_ = -1; }
    handle& operator=(handle&& o) noexcept {
        std::swap(id_, o.id_), std::swap(close_, o.close_);
        return *this;
    }
    ~handle();
    hid_t get() const { return id_; }

private:
    hid_t id_ = -1;
    herr_t (*close_)(hid_t) = nullptr;
};

/// An HDF5 file written to `path`.part and renamed into place by publish(); a file that is
/// never published is removed, so a half-written HDF5 file is never left looking complete.
class file {
public:
    explicit file(std::string path);
    ~file();
    file(const file&) = delete;
    file& operator=(const file&) = delete;
    hid_t root() const { return h_.get(); }
    void publish();

private:
    std::string path_, part_;
    handle h_;
    bool published_ = false;
};

handle group(hid_t loc, const std::string& name);
/// A fresh random (version 4) UUID, NWB's object_id.
std::string uuid();

void write(hid_t loc, const std::string& name, const std::vector<double>& v);
void write(hid_t loc, const std::string& name, const std::vector<std::int64_t>& v);
void write(hid_t loc, const std::string& name, const std::vector<std::uint64_t>& v);
void write(hid_t loc, const std::string& name, const std::vector<std::string>& v);
void write(hid_t loc, const std::string& name, const std::string& text);  ///< a scalar string
/// Opens a dataset that write() made, to give it attributes.
handle dataset(hid_t loc, const std::string& name);

void attr(hid_t obj, const std::string& name, const std::string& text);
void attr(hid_t obj, const std::string& name, const std::vector<std::string>& texts);
void attr_f32(hid_t obj, const std::string& name, float v);
void attr_f64(hid_t obj, const std::string& name, double v);
void attr_i32(hid_t obj, const std::string& name, std::int32_t v);
void attr_u32(hid_t obj, const std::string& name, const std::vector<std::uint32_t>& v);
/// An object reference to `target_path` in the same file (VectorIndex's `target`).
void attr_ref(hid_t obj, const std::string& name, const std::string& target_path);

}  // namespace neuroloop::io::h5
