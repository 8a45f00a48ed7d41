#include "neuroloop/io/raster.hpp"
#include "neuroloop/io/output_file.hpp"

#include <algorithm>
#include <stdexcept>

#include <fmt/format.h>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

namespace neuroloop::io {

namespace {
const cv::Scalar palette[] = {{180, 90, 30}, {40, 40, 200}, {60, 150, 40}, {160, 40, 160}, {20, 140, 200}, {90, 90, 90}};
constexpr int margin_left = 90, margin_right = 20, margin_top = 30, strip = 120, margin_bottom = 45;
}  // namespace

raster::raster(std::vector<raster_group> groups, double duration_ms, int width, int height)
    : groups_(std::move(groups)), duration_ms_(std::max(duration_ms, 1e-9)), width_(width), height_(height) {
    for (const auto& g : groups_) n_neurons_ = std::max(n_neurons_, g.first + g.size);
    bins_.assign(static_cast<std::size_t>(width_) * static_cast<std::size_t>(height_), 0);
    per_column_.assign(static_cast<std::size_t>(width_), 0);
}

void raster::add(double t_ms, std::size_t neuron) {
    if (n_neurons_ == 0 || neuron >= n_neurons_) return;
    const auto col = static_cast<std::size_t>(std::clamp(t_ms / duration_ms_ * width_, 0.0, width_ - 1.0));
    // neuron 0 at the top
    const auto row = neuron * static_cast<std::size_t>(height_) / n_neurons_;
    ++bins_[col * static_cast<std::size_t>(height_) + row];
    ++per_column_[col];
}

void raster::write_png(const std::string& path, double end_ms) const {
    const int W = margin_left + width_ + margin_right, H = margin_top + height_ + 10 + strip + margin_bottom;
    cv::Mat img(H, W, CV_8UC3, cv::Scalar(255, 255, 255));
    const int used_cols = std::clamp(static_cast<int>(end_ms / duration_ms_ * width_ + 0.5), 1, width_);
    // rows of each group get the group's colour; darkness grows with the spike count of a bin
    for (std::size_t gi = 0; gi < groups_.size(); ++gi) {
        const auto& g = groups_[gi];
        const int r0 = static_cast<int>(g.first * height_ / std::max<std::size_t>(n_neurons_, 1));
        const int r1 = static_cast<int>((g.first + g.size) * height_ / std::max<std::size_t>(n_neurons_, 1));
        const cv::Scalar c = palette[gi % std::size(palette)];
        for (int r = r0; r < r1; ++r)
            for (int col = 0; col < used_cols; ++col) {
                const auto n = bins_[static_cast<std::size_t>(col) * height_ + r];
                if (!n) continue;
                const double a = std::min(1.0, 0.35 + 0.2 * n);
                auto& px = img.at<cv::Vec3b>(margin_top + r, margin_left + col);
                for (int k = 0; k < 3; ++k) px[k] = static_cast<uchar>(255 - a * (255 - c[k]));
            }
        cv::line(img, {margin_left, margin_top + r1}, {margin_left + width_, margin_top + r1}, {200, 200, 200});
        cv::putText(img, g.name, {8, margin_top + (r0 + r1) / 2 + 5}, cv::FONT_HERSHEY_SIMPLEX, 0.5, c, 1, cv::LINE_AA);
    }
    // population rate strip: spikes per column → Hz per neuron
    const double col_ms = duration_ms_ / width_;
    std::uint64_t peak = 1;
    for (int col = 0; col < used_cols; ++col) peak = std::max(peak, per_column_[static_cast<std::size_t>(col)]);
    const int y0 = margin_top + height_ + 10 + strip;
    for (int col = 0; col < used_cols; ++col) {
        const int h = static_cast<int>(static_cast<double>(per_column_[static_cast<std::size_t>(col)]) / static_cast<double>(peak) * (strip - 5));
        cv::line(img, {margin_left + col, y0}, {margin_left + col, y0 - h}, {80, 80, 80});
    }
    const double peak_hz = static_cast<double>(peak) / static_cast<double>(std::max<std::size_t>(n_neurons_, 1)) / (col_ms * 1e-3);
    cv::putText(img, fmt::format("{:.0f} Hz", peak_hz), {8, y0 - strip + 12}, cv::FONT_HERSHEY_SIMPLEX, 0.45, {60, 60, 60}, 1, cv::LINE_AA);
    cv::putText(img, "rate", {8, y0 - 5}, cv::FONT_HERSHEY_SIMPLEX, 0.45, {60, 60, 60}, 1, cv::LINE_AA);
    // time axis
    cv::rectangle(img, {margin_left, margin_top}, {margin_left + width_, margin_top + height_}, {0, 0, 0});
    for (int k = 0; k <= 10; ++k) {
        const int x = margin_left + k * width_ / 10;
        cv::line(img, {x, y0}, {x, y0 + 5}, {0, 0, 0});
        cv::putText(img, fmt::format("{:g}", duration_ms_ * k / 10), {x - 15, y0 + 20}, cv::FONT_HERSHEY_SIMPLEX, 0.4, {0, 0, 0}, 1, cv::LINE_AA);
    }
    cv::putText(img, "t [ms]", {margin_left + width_ / 2 - 20, y0 + 38}, cv::FONT_HERSHEY_SIMPLEX, 0.45, {0, 0, 0}, 1, cv::LINE_AA);
    cv::putText(img, "spike raster", {margin_left, 20}, cv::FONT_HERSHEY_SIMPLEX, 0.55, {0, 0, 0}, 1, cv::LINE_AA);
    std::vector<uchar> png;
    if (!cv::imencode(".png", img, png)) throw std::runtime_error("cannot encode " + path);
    std::string bytes(png.begin(), png.end());
    write_file(path, bytes);
}

}  // namespace neuroloop::io
