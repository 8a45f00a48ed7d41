#include "neuroloop/sense/colour_blob.hpp"

#include <array>
#include <cmath>
#include <numbers>
#include <tuple>

#include <fmt/format.h>
#include <opencv2/imgproc.hpp>

#include "frame_convert.hpp"

namespace neuroloop::sense {

namespace {

const colour_blob_spec& checked(const colour_blob_spec& s) {
    const auto bad = [&](const char* key, double got, const char* expected) {
        throw core::input_error(s.loc, fmt::format("colour_blob.{}: got {}", key, got), expected);
    };
    if (!(s.hue_lo_deg >= 0 && s.hue_lo_deg <= 360)) bad("hue_lo_deg", s.hue_lo_deg, "a hue from 0 to 360 degrees");
    if (!(s.hue_hi_deg >= 0 && s.hue_hi_deg <= 360)) bad("hue_hi_deg", s.hue_hi_deg, "a hue from 0 to 360 degrees");
    if (!(s.saturation_lo >= 0 && s.saturation_lo <= 1)) bad("saturation_lo", s.saturation_lo, "a saturation from 0 to 1");
    if (!(s.value_lo >= 0 && s.value_lo <= 1)) bad("value_lo", s.value_lo, "a value from 0 to 1");
    if (!(s.horizontal_fov_deg > 0 && s.horizontal_fov_deg < 180)) bad("horizontal_fov_deg", s.horizontal_fov_deg, "a field of view between 0 and 180 degrees");
    if (s.min_pixels < 1) bad("min_pixels", s.min_pixels, "at least 1 pixel");
    return s;
}

}  // namespace

struct colour_blob::impl {
    colour_blob_spec spec;
    std::array<std::uint8_t, 256> hue_ok{};  ///< by OpenCV's 8-bit hue (degrees / 2)
    std::uint8_t s_min = 0, v_min = 0;
    detail::frame_scratch scratch;
    cv::Mat hsv, mask, labels, stats, centroids;
    std::size_t matching = 0;

    explicit impl(const colour_blob_spec& s) : spec(checked(s)) {
        // a table by hue makes the wrap-around through 0° (hue_lo > hue_hi) free
        const bool wraps = s.hue_lo_deg > s.hue_hi_deg;
        for (int h = 0; h < 180; ++h) {
            const double deg = 2.0 * h;
            const bool in = wraps ? (deg >= s.hue_lo_deg || deg <= s.hue_hi_deg) : (deg >= s.hue_lo_deg && deg <= s.hue_hi_deg);
            hue_ok[static_cast<std::size_t>(h)] = in ? 1 : 0;
        }
        s_min = static_cast<std::uint8_t>(std::ceil(s.saturation_lo * 255 - 1e-9));
        v_min = static_cast<std::uint8_t>(std::ceil(s.value_lo * 255 - 1e-9));
    }

    std::uint8_t match(const std::uint8_t* p) const { return hue_ok[p[0]] & (p[1] >= s_min) & (p[2] >= v_min); }

    // centroid of every matching pixel: sums taken row by row, without a mask image
    std::optional<std::array<double, 3>> all_pixels() {
        double sx = 0, sy = 0;
        matching = 0;
        for (int y = 0; y < hsv.rows; ++y) {
            const std::uint8_t* p = hsv.ptr<std::uint8_t>(y);
            std::uint64_t n = 0, x_sum = 0;
            for (int x = 0; x < hsv.cols; ++x) {
                const std::uint64_t m = match(p + 3 * x);
                n += m;
                x_sum += m * static_cast<std::uint64_t>(x);
            }
            matching += n;
            sx += static_cast<double>(x_sum);
            sy += static_cast<double>(n) * y;
        }
        if (matching < static_cast<std::size_t>(spec.min_pixels)) return std::nullopt;
        const double n = static_cast<double>(matching);
        return std::array<double, 3>{sx / n, sy / n, n};
    }

    // centroid of the largest 8-connected blob
    std::optional<std::array<double, 3>> largest_blob() {
        mask.create(hsv.size(), CV_8U);
        matching = 0;
        for (int y = 0; y < hsv.rows; ++y) {
            const std::uint8_t* p = hsv.ptr<std::uint8_t>(y);
            std::uint8_t* m = mask.ptr<std::uint8_t>(y);
            for (int x = 0; x < hsv.cols; ++x) {
                m[x] = static_cast<std::uint8_t>(match(p + 3 * x) * 255);
                matching += m[x] != 0;
            }
        }
        if (matching < static_cast<std::size_t>(spec.min_pixels)) return std::nullopt;
        const int n = cv::connectedComponentsWithStats(mask, labels, stats, centroids, 8, CV_32S);
        int best = 0;
        for (int i = 1; i < n; ++i)
            if (best == 0 || stats.at<int>(i, cv::CC_STAT_AREA) > stats.at<int>(best, cv::CC_STAT_AREA)) best = i;
        const int area = best > 0 ? stats.at<int>(best, cv::CC_STAT_AREA) : 0;
        if (area < spec.min_pixels) return std::nullopt;
        return std::array<double, 3>{centroids.at<double>(best, 0), centroids.at<double>(best, 1), static_cast<double>(area)};
    }
};

colour_blob::colour_blob(const colour_blob_spec& spec) : impl_(std::make_unique<impl>(spec)) {}
colour_blob::~colour_blob() = default;
colour_blob::colour_blob(colour_blob&&) noexcept = default;
colour_blob& colour_blob::operator=(colour_blob&&) noexcept = default;

std::optional<blob_position> colour_blob::detect(const cv::Mat& frame) {
    auto& m = *impl_;
    detail::check_frame(frame, "colour_blob");
    cv::cvtColor(detail::as_bgr_u8(frame, m.scratch), m.hsv, cv::COLOR_BGR2HSV);
    const auto found = m.spec.largest_blob ? m.largest_blob() : m.all_pixels();
    if (!found) return std::nullopt;
    blob_position b;
    b.x_px = (*found)[0];
    b.y_px = (*found)[1];
    b.pixels = static_cast<std::size_t>((*found)[2]);
    std::tie(b.horizontal_rad, b.vertical_rad) = angles(b.x_px, b.y_px, frame.size());
    return b;
}

std::pair<double, double> colour_blob::angles(double x_px, double y_px, cv::Size size) const {
    const double f = 0.5 * size.width / std::tan(0.5 * impl_->spec.horizontal_fov_deg * std::numbers::pi / 180);
    const double cx = 0.5 * (size.width - 1), cy = 0.5 * (size.height - 1);
    return {std::atan((x_px - cx) / f), std::atan((cy - y_px) / f)};
}

std::size_t colour_blob::matching_pixels() const { return impl_->matching; }
const cv::Mat& colour_blob::mask() const { return impl_->mask; }
const colour_blob_spec& colour_blob::spec() const { return impl_->spec; }

}  // namespace neuroloop::sense
