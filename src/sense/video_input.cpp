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
    cv::Mat raw;
    cv::Size size;
    long read_count = 0, read_since_open = 0;

    explicit impl(const video_spec& s) : spec(s), camera(is_device_number(s.source)) {
        if (s.width < 0 || s.height < 0 || (s.width == 0) != (s.height == 0))
            throw core::input_error(where(s), fmt::format("video '{}': size {} x {}", s.source, s.width, s.height), "both sizes positive, or both 0 for the source's own");
        if (s.source.empty()) throw core::input_error(where(s), "video: no source given", expected_source);
        if (!camera) core::require_regular_file(s.source, where(s), "video source");
        open();
        size = s.width > 0 ? cv::Size(s.width, s.height)
                           : cv::Size(static_cast<int>(cap.get(cv::CAP_PROP_FRAME_WIDTH)), static_cast<int>(cap.get(cv::CAP_PROP_FRAME_HEIGHT)));
    }

    void open() {
        // files through FFmpeg when OpenCV has it: the same decoder everywhere, and no other
        // backend tried (and complaining) on a file that is not a video
        const int api = cv::videoio_registry::hasBackend(cv::CAP_FFMPEG) ? cv::CAP_FFMPEG : cv::CAP_ANY;
        if (camera ? cap.open(std::stoi(spec.source)) : cap.open(spec.source, api)) {
            read_since_open = 0;
            return;
        }
        throw core::input_error(where(spec), fmt::format("video source '{}' cannot be opened", spec.source), expected_source);
    }

    bool next_raw() {
        if (cap.read(raw) && !raw.empty()) {
            ++read_since_open;
            return true;
        }
        // at the end of a looping file start again, unless it gave nothing at all
        if (camera || !spec.loop || read_since_open == 0) return false;
        cap.set(cv::CAP_PROP_POS_FRAMES, 0);
        if (!cap.read(raw) || raw.empty()) {
            cap.release();
            open();  // a backend that cannot seek
            if (!cap.read(raw) || raw.empty()) return false;
        }
        read_since_open = 1;
        return true;
    }
};

video_input::video_input(const video_spec& spec) : impl_(std::make_unique<impl>(spec)) {}
video_input::~video_input() = default;
video_input::video_input(video_input&&) noexcept = default;
video_input& video_input::operator=(video_input&&) noexcept = default;

bool video_input::read(cv::Mat& frame) {
    auto& m = *impl_;
    if (!m.next_raw()) return false;
    if (m.size.width <= 0) m.size = m.raw.size();  // a container that did not declare its size
    const cv::Mat* bgr = &m.raw;
    cv::Mat converted;
    if (m.raw.channels() != 3) {
        cv::cvtColor(m.raw, converted, m.raw.channels() == 1 ? cv::COLOR_GRAY2BGR : cv::COLOR_BGRA2BGR);
        bgr = &converted;
    }
    if (bgr->size() == m.size) {
        bgr->copyTo(frame);
    } else {
        const bool shrinking = bgr->cols >= m.size.width && bgr->rows >= m.size.height;
        cv::resize(*bgr, frame, m.size, 0, 0, shrinking ? cv::INTER_AREA : cv::INTER_LINEAR);
    }
    ++m.read_count;
    return true;
}

cv::Size video_input::frame_size() const { return impl_->size; }
double video_input::fps() const { return std::max(0.0, impl_->cap.get(cv::CAP_PROP_FPS)); }
int video_input::frame_count() const { return impl_->camera ? 0 : std::max(0, static_cast<int>(impl_->cap.get(cv::CAP_PROP_FRAME_COUNT))); }
long video_input::frames_read() const { return impl_->read_count; }
bool video_input::is_camera() const { return impl_->camera; }
const video_spec& video_input::spec() const { return impl_->spec; }

}  // namespace neuroloop::sense
