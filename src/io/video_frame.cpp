#include "neuroloop/io/video_frame.hpp"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>
#include <opencv2/imgproc.hpp>

namespace neuroloop::io {

namespace {
const cv::Scalar palette[] = {{80, 200, 255}, {255, 160, 80}, {120, 255, 120}, {220, 120, 255}, {90, 90, 255}, {255, 255, 120}};

void label(cv::Mat& img, const std::string& text, cv::Point at, double scale) {
    // a dark outline keeps the text readable on any background
    cv::putText(img, text, at, cv::FONT_HERSHEY_SIMPLEX, scale, {0, 0, 0}, 4, cv::LINE_AA);
    cv::putText(img, text, at, cv::FONT_HERSHEY_SIMPLEX, scale, {255, 255, 255}, 1, cv::LINE_AA);
}
}  // namespace

raster_strip::raster_strip(std::vector<raster_group> groups, double window_ms, std::size_t capacity)
    : groups_(std::move(groups)), window_ms_(window_ms), ring_(capacity) {
    for (const auto& g : groups_) n_neurons_ = std::max(n_neurons_, g.first + g.size);
}

void raster_strip::add(double t_ms, std::size_t neuron) {
    ring_[next_] = {static_cast<float>(t_ms), static_cast<std::uint32_t>(neuron)};
    next_ = (next_ + 1) % ring_.size();
    filled_ = std::min(filled_ + 1, ring_.size());
}

void raster_strip::draw(cv::Mat& area, double now_ms) const {
    area.setTo(cv::Scalar(20, 20, 20));
    if (n_neurons_ == 0) return;
    const double start = now_ms - window_ms_;
    for (std::size_t i = 0; i < filled_; ++i) {
        const auto [t, n] = ring_[i];
        if (t <= start || t > now_ms) continue;
        const int x = std::min(area.cols - 1, static_cast<int>((t - start) / window_ms_ * area.cols));
        const int y = std::min(area.rows - 1, static_cast<int>(static_cast<double>(n) / static_cast<double>(n_neurons_) * area.rows));
        std::size_t g = 0;
        while (g + 1 < groups_.size() && n >= groups_[g + 1].first) ++g;
        const cv::Scalar& c = palette[g % std::size(palette)];
        area.at<cv::Vec3b>(y, x) = cv::Vec3b(static_cast<uchar>(c[0]), static_cast<uchar>(c[1]), static_cast<uchar>(c[2]));
    }
    for (std::size_t g = 0; g < groups_.size(); ++g) {
        const int y = static_cast<int>(static_cast<double>(groups_[g].first) / static_cast<double>(n_neurons_) * area.rows);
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
