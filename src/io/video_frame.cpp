#include "neuroloop/io/video_frame.hpp"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include "neuroloop/core/assert.hpp"

namespace neuroloop::io {

namespace {
const cv::Vec3b strip_background(20, 20, 20);
const cv::Scalar palette[] = {{80, 200, 255}, {255, 160, 80}, {120, 255, 120}, {220, 120, 255}, {90, 90, 255}, {255, 255, 120}};

void label(cv::Mat& img, const std::string& text, cv::Point at, double scale) {
    // a dark outline keeps the text readable on any background
    cv::putText(img, text, at, cv::FONT_HERSHEY_SIMPLEX, scale, {0, 0, 0}, 4, cv::LINE_AA);
    cv::putText(img, text, at, cv::FONT_HERSHEY_SIMPLEX, scale, {255, 255, 255}, 1, cv::LINE_AA);
}
}  // namespace

raster_strip::raster_strip(std::vector<raster_group> groups, double window_ms, cv::Size size)
    : groups_(std::move(groups)),
      size_(size),
      column_ms_(window_ms / std::max(1, size.width)),
      ring_(size.height, 2 * size.width, CV_8UC3, cv::Scalar(strip_background)),
      bins_(static_cast<std::size_t>(2 * size.width), -1) {
    for (const auto& g : groups_) n_neurons_ = std::max(n_neurons_, g.first + g.size);
}

void raster_strip::add(double t_ms, std::size_t neuron) {
    if (n_neurons_ == 0 || ring_.empty()) return;
    const std::int64_t b = bin(t_ms);
    const int c = ring_column(b);
    auto& held = bins_[static_cast<std::size_t>(c)];
    if (b < held) return;
    if (b > held) ring_.col(c).setTo(cv::Scalar(strip_background)), held = b;
    const int y = static_cast<int>(std::min(neuron, n_neurons_ - 1) * static_cast<std::size_t>(ring_.rows) / n_neurons_);
    std::size_t g = 0;
    while (g + 1 < groups_.size() && neuron >= groups_[g + 1].first) ++g;
    const cv::Scalar& colour = palette[g % std::size(palette)];
    ring_.at<cv::Vec3b>(y, c) = cv::Vec3b(static_cast<uchar>(colour[0]), static_cast<uchar>(colour[1]), static_cast<uchar>(colour[2]));
}

std::optional<int> raster_strip::column(double t_ms, double now_ms) const {
    const std::int64_t back = bin(now_ms) - bin(t_ms);
    if (back < 0 || back >= size_.width) return std::nullopt;
    return size_.width - 1 - static_cast<int>(back);
}

void raster_strip::draw(cv::Mat& area, double now_ms) const {
    NEUROLOOP_ASSERT(area.size() == size_);
    area.setTo(cv::Scalar(strip_background));
    if (n_neurons_ == 0) return;
    const std::int64_t now = bin(now_ms);
    for (int x = 0; x < area.cols; ++x) {
        const std::int64_t b = now - (area.cols - 1 - x);
        const int c = ring_column(b);
        if (bins_[static_cast<std::size_t>(c)] == b) ring_.col(c).copyTo(area.col(x));
    }
    for (std::size_t g = 0; g < groups_.size(); ++g) {
        const int y = static_cast<int>(groups_[g].first * static_cast<std::size_t>(area.rows) / n_neurons_);
        if (g) cv::line(area, {0, y}, {area.cols - 1, y}, {70, 70, 70});
        cv::putText(area, groups_[g].name, {4, y + 12}, cv::FONT_HERSHEY_SIMPLEX, 0.35, palette[g % std::size(palette)], 1, cv::LINE_AA);
    }
}

cv::Rect inset_rect(cv::Size observer, cv::Size inset, int corner) {
    const int h = observer.height / 4, w = std::min(observer.width - 16, std::max(1, h * inset.width / std::max(1, inset.height)));
    const int x = corner == 1 || corner == 2 ? observer.width - w - 8 : 8, y = corner < 2 ? observer.height - h - 8 : 8;
    return {x, y, w, h};
}

int inset_corner(cv::Size observer, cv::Size inset, const std::optional<cv::Rect2d>& avoid, int previous) {
    if (!avoid) return previous;
    const auto overlap = [&](int c) { return (cv::Rect2d(inset_rect(observer, inset, c)) & *avoid).area(); };
    if (overlap(previous) <= 0) return previous;
    const cv::Point2d centre(avoid->x + avoid->width / 2, avoid->y + avoid->height / 2);
    const auto distance = [&](int c) {
        const auto r = inset_rect(observer, inset, c);
        return std::hypot(r.x + r.width / 2.0 - centre.x, r.y + r.height / 2.0 - centre.y);
    };
    int best = previous;
    for (int c = 0; c < 4; ++c)
        if (overlap(c) < overlap(best) || (overlap(c) == overlap(best) && distance(c) > distance(best))) best = c;
    return best;
}

void compose_frame(const cv::Mat& observer, const frame_inset& inset, const frame_labels& labels, const raster_strip* strip, cv::Mat& out) {
    const int strip_h = strip ? strip_height_px : 0;
    out.create(observer.rows + strip_h, observer.cols, CV_8UC3);
    observer.copyTo(out(cv::Rect(0, 0, observer.cols, observer.rows)));
    if (inset.image && !inset.image->empty()) {
        const cv::Rect r = inset_rect(observer.size(), inset.image->size(), inset.corner);
        cv::Mat roi = out(r);
        cv::resize(*inset.image, roi, r.size(), 0, 0, cv::INTER_NEAREST);
        cv::rectangle(out, r, {255, 255, 255}, 2);
        label(out, inset.label, {r.x + 4, r.y + 16}, 0.45);
    }
    label(out, fmt::format("t = {:.2f} s", labels.t_s), {10, 24}, 0.6);
    if (!labels.behaviour.empty()) label(out, "robot: " + labels.behaviour, {10, 48}, 0.6);
    if (!labels.action.empty()) label(out, "actor: " + labels.action, {10, 72}, 0.6);
    if (strip) {
        cv::Mat area = out(cv::Rect(0, observer.rows, observer.cols, strip_h));
        strip->draw(area, labels.t_s * 1000);
    }
}

}  // namespace neuroloop::io
