#include "neuroloop/sense/video_input.hpp"

#include <algorithm>
#include <cctype>

#include <fmt/format.h>
#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>
#include <opencv2/videoio/registry.hpp>
#include "neuroloop/core/input_file.hpp"

namespace neuroloop::sense {

namespace {

constexpr const char* expected_source = "a readable video file or a camera device number";

bool is_device_number(const std::string& s) {
    return !s.empty() && s.size() < 6 && std::all_of(s.begin(), s.end(), [](unsigned char c) { return std::isdigit(c) != 0; });
}

core::source_loc where(const video_spec& s) { return s.loc.file.empty() ? core::source_loc{s.source, 0, 0} : s.loc; }

}  // namespace

struct video_input::impl {
    video_spec spec;
    bool camera;
    cv::VideoCapture cap;
    cv::Mat raw, converted;
    cv::Size size;
    double fps = 0;
    long frames_in_file = 0;  ///< as the container declares it, 0 when unknown
    long read_count = 0, read_since_open = 0;
    long next = 0;  ///< the frame the next grab() gives, counted across loops: it is stamped next / fps

    explicit impl(const video_spec& s) : spec(s), camera(is_device_number(s.source)) {
        if (s.width < 0 || s.height < 0 || (s.width == 0) != (s.height == 0))
            throw core::input_error(where(s), fmt::format("video '{}': size {} x {}", s.source, s.width, s.height), "both sizes positive, or both 0 for the source's own");
        if (s.source.empty()) throw core::input_error(where(s), "video: no source given", expected_source);
        if (!camera) core::require_regular_file(s.source, where(s), "video source");
        open();
        fps = camera ? 0 : std::max(0.0, cap.get(cv::CAP_PROP_FPS));
        frames_in_file = camera ? 0 : std::max(0L, static_cast<long>(cap.get(cv::CAP_PROP_FRAME_COUNT)));
        size = s.width > 0 ? cv::Size(s.width, s.height)
                           : cv::Size(static_cast<int>(cap.get(cv::CAP_PROP_FRAME_WIDTH)), static_cast<int>(cap.get(cv::CAP_PROP_FRAME_HEIGHT)));
    }

    void open() {
        // files through FFmpeg when OpenCV has it: the same decoder everywhere, and no other
        // backend tried (and complaining) on a file that is not a video
        const int api = cv::videoio_registry::hasBackend(cv::CAP_FFMPEG) ? cv::CAP_FFMPEG : cv::CAP_ANY;
        if (camera ? cap.open(std::stoi(spec.source)) : cap.open(spec.source, api)) {
            // a device holds only its newest frame: a reader at its own rate sees the present
            if (camera) cap.set(cv::CAP_PROP_BUFFERSIZE, 1);
            read_since_open = 0;
            return;
        }
        throw core::input_error(where(spec), fmt::format("video source '{}' cannot be opened", spec.source), expected_source);
    }

    /// Moves on to the next frame without converting its pixels.
    bool grab() {
        // a grab past the end would lose the last frame's pixels, which stay on show
        if (!spec.loop && frames_in_file > 0 && read_since_open >= frames_in_file) return false;
        if (!cap.grab()) {
            // at the end of a looping file start again, unless it gave nothing at all
            if (camera || !spec.loop || read_since_open == 0) return false;
            cap.set(cv::CAP_PROP_POS_FRAMES, 0);
            if (!cap.grab()) {
                cap.release();
                open();  // a backend that cannot seek
                if (!cap.grab()) return false;
            }
            read_since_open = 0;
        }
        ++read_since_open;
        ++next;
        return true;
    }

    /// The grabbed frame, BGR at the requested size, into `frame`.
    bool deliver(cv::Mat& frame) {
        if (!cap.retrieve(raw) || raw.empty()) return false;
        if (size.width <= 0) size = raw.size();  // a container that did not declare its size
        const cv::Mat* bgr = &raw;
        if (raw.channels() != 3) {
            cv::cvtColor(raw, converted, raw.channels() == 1 ? cv::COLOR_GRAY2BGR : cv::COLOR_BGRA2BGR);
            bgr = &converted;
        }
        if (bgr->size() == size) {
            bgr->copyTo(frame);
        } else {
            const bool shrinking = bgr->cols >= size.width && bgr->rows >= size.height;
            cv::resize(*bgr, frame, size, 0, 0, shrinking ? cv::INTER_AREA : cv::INTER_LINEAR);
        }
        ++read_count;
        return true;
    }
};

video_input::video_input(const video_spec& spec) : impl_(std::make_unique<impl>(spec)) {}
video_input::~video_input() = default;
video_input::video_input(video_input&&) noexcept = default;
video_input& video_input::operator=(video_input&&) noexcept = default;

bool video_input::read(cv::Mat& frame) { return impl_->grab() && impl_->deliver(frame); }

bool video_input::read_at(double t_s, cv::Mat& frame) {
    auto& m = *impl_;
    if (m.camera || m.fps <= 0) return read(frame);
    // frames passed over are only grabbed: nobody sees them, so their pixels are not converted
    bool moved = false;
    while (static_cast<double>(m.next) / m.fps <= t_s + 1e-9 && m.grab()) moved = true;
    return moved && m.deliver(frame);
}

cv::Size video_input::frame_size() const { return impl_->size; }
double video_input::fps() const { return impl_->camera ? std::max(0.0, impl_->cap.get(cv::CAP_PROP_FPS)) : impl_->fps; }
int video_input::frame_count() const { return static_cast<int>(impl_->frames_in_file); }
long video_input::frames_read() const { return impl_->read_count; }
bool video_input::is_camera() const { return impl_->camera; }
const video_spec& video_input::spec() const { return impl_->spec; }

}  // namespace neuroloop::sense
