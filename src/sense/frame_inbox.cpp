#include "neuroloop/sense/frame_inbox.hpp"

#include <chrono>
#include <cmath>
#include <csetjmp>
#include <cstdio>

#include <jpeglib.h>
#include <opencv2/imgproc.hpp>

namespace neuroloop::sense {

namespace {

// libjpeg reports corrupt data as a warning and decodes on, filling in grey, and prints it on
// stderr; from the network both are wrong: any warning ends the decoding here, and nothing is printed
struct strict_errors : jpeg_error_mgr {
    std::jmp_buf jump;
};
[[noreturn]] void stop_decoding(j_common_ptr c) { std::longjmp(static_cast<strict_errors*>(c->err)->jump, 1); }
void on_message(j_common_ptr c, int level) {
    if (level < 0) stop_decoding(c);
}
void silent(j_common_ptr) {}

/// Decodes a JPEG of exactly `size` into BGR `out`; its header is read before a pixel is allocated.
frame_inbox::verdict decode(std::string_view bytes, cv::Size size, cv::Mat& out) {
    jpeg_decompress_struct d{};
    strict_errors err{};
    d.err = jpeg_std_error(&err);
    err.error_exit = stop_decoding, err.emit_message = on_message, err.output_message = silent;
    // nothing below may own memory that the jump would skip freeing: `out` lives in the caller
    if (setjmp(err.jump)) {
        jpeg_destroy_decompress(&d);
        return frame_inbox::verdict::undecodable;
    }
    jpeg_create_decompress(&d);
    jpeg_mem_src(&d, reinterpret_cast<const unsigned char*>(bytes.data()), static_cast<unsigned long>(bytes.size()));
    if (jpeg_read_header(&d, TRUE) != JPEG_HEADER_OK) {
        jpeg_destroy_decompress(&d);
        return frame_inbox::verdict::undecodable;
    }
    // a small file may declare a huge frame: its size is checked first
    if (d.image_width != static_cast<unsigned>(size.width) || d.image_height != static_cast<unsigned>(size.height)) {
        jpeg_destroy_decompress(&d);
        return frame_inbox::verdict::wrong_size;
    }
    d.out_color_space = JCS_EXT_BGR;
    jpeg_start_decompress(&d);
    out.create(size, CV_8UC3);
    while (d.output_scanline < d.output_height) {
        JSAMPROW row = out.ptr(static_cast<int>(d.output_scanline));
        jpeg_read_scanlines(&d, &row, 1);
    }
    jpeg_finish_decompress(&d);
    jpeg_destroy_decompress(&d);
    return frame_inbox::verdict::accepted;
}

}  // namespace

frame_inbox::verdict frame_inbox::post(std::string_view jpeg, double media_time_s, double captured_unix_ms) {
    cv::Mat frame;
    verdict v = verdict::too_large;
    if (jpeg.size() <= max_bytes) v = jpeg.size() < 3 || jpeg[0] != '\xff' || jpeg[1] != '\xd8' ? verdict::not_jpeg : decode(jpeg, size_, frame);
    std::lock_guard lk(m_);
    switch (v) {
        case verdict::too_large: ++counts_.too_large; return v;
        case verdict::not_jpeg: ++counts_.not_jpeg; return v;
        case verdict::wrong_size: ++counts_.wrong_size; return v;
        case verdict::undecodable: ++counts_.undecodable; return v;
        case verdict::accepted: break;
    }
    if (fresh_) ++counts_.replaced;
    cv::swap(newest_, frame);
    fresh_ = true, newest_media_s_ = media_time_s, newest_captured_ms_ = captured_unix_ms;
    waiting_.store(true, std::memory_order_release);
    ++counts_.accepted;
    return v;
}

void frame_inbox::post_rgb(const unsigned char* rgb, double media_time_s) {
    const cv::Mat in(size_, CV_8UC3, const_cast<unsigned char*>(rgb));
    std::lock_guard lk(m_);
    if (fresh_) ++counts_.replaced;
    cv::cvtColor(in, newest_, cv::COLOR_RGB2BGR);
    fresh_ = true, newest_media_s_ = media_time_s, newest_captured_ms_ = 0;
    waiting_.store(true, std::memory_order_release);
    ++counts_.accepted;
}

bool frame_inbox::read_at(double, cv::Mat& frame) {
    std::lock_guard lk(m_);
    if (!fresh_) return false;
    // the loop's buffer goes to the inbox, which the next post replaces: no copy, no allocation here
    cv::swap(newest_, frame);
    fresh_ = false;
    waiting_.store(false, std::memory_order_release);
    ++counts_.read;
    media_time_read_ = newest_media_s_;
    const double now_ms = std::chrono::duration<double, std::milli>(std::chrono::system_clock::now().time_since_epoch()).count();
    age_at_read_ms_ = newest_captured_ms_ > 0 ? now_ms - newest_captured_ms_ : std::nan("");
    return true;
}

void frame_inbox::note_too_large() {
    std::lock_guard lk(m_);
    ++counts_.too_large;
}

frame_inbox::counts frame_inbox::totals() const {
    std::lock_guard lk(m_);
    return counts_;
}

}  // namespace neuroloop::sense
