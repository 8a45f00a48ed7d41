#include "frame_convert.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include <opencv2/imgproc.hpp>

namespace neuroloop::sense::detail {

namespace {

// the factor that maps a sample of this depth to [0, 1]
double unit_scale(int depth) {
    switch (depth) {
    case CV_8U: return 1.0 / 255.0;
    case CV_16U: return 1.0 / 65535.0;
    default: return 1.0;
    }
}

int to_gray_code(int channels) { return channels == 4 ? cv::COLOR_BGRA2GRAY : cv::COLOR_BGR2GRAY; }

}  // namespace

void check_frame(const cv::Mat& frame, const char* who) {
    const int d = frame.depth(), c = frame.channels();
    if (frame.empty() || frame.dims != 2 || !(d == CV_8U || d == CV_16U || d == CV_32F) || !(c == 1 || c == 3 || c == 4))
        throw std::invalid_argument(std::string(who) + ": a frame must be a non-empty 2-D image of 1, 3 or 4 channels (gray, BGR, BGRA) with 8-bit, 16-bit or float samples");
}

void to_gray_float(const cv::Mat& frame, frame_scratch& scratch, cv::Mat& out) {
    const cv::Mat* gray = &frame;
    if (frame.channels() != 1) {
        cv::cvtColor(frame, scratch.a, to_gray_code(frame.channels()));
        gray = &scratch.a;
    }
    gray->convertTo(out, CV_32F, unit_scale(frame.depth()));
}

void to_gray_u8(const cv::Mat& frame, cv::Size size, frame_scratch& scratch, cv::Mat& out) {
    const cv::Mat* img = &frame;
    // depth first, so that the colour conversion and the resize run on bytes
    if (frame.depth() != CV_8U) {
        frame.convertTo(scratch.a, CV_8U, 255.0 * unit_scale(frame.depth()));
        img = &scratch.a;
    }
    if (img->channels() != 1) {
        cv::cvtColor(*img, scratch.b, to_gray_code(img->channels()));
        img = &scratch.b;
    }
    if (img->size() == size) {
        img->copyTo(out);
        return;
    }
    scratch.resampler.resample(*img, size, out);
}

void area_resampler::build(int from, int to, std::vector<int>& first, std::vector<tap>& taps) {
    first.clear();
    taps.clear();
    const double scale = static_cast<double>(from) / to;
    for (int d = 0; d < to; ++d) {
        first.push_back(static_cast<int>(taps.size()));
        const double a = d * scale, b = (d + 1) * scale;
        for (int s = static_cast<int>(std::floor(a)); s < std::min(from, static_cast<int>(std::ceil(b))); ++s) {
            const double overlap = std::min(b, s + 1.0) - std::max(a, static_cast<double>(s));
            if (overlap > 1e-9) taps.push_back({s, static_cast<float>(overlap / scale)});
        }
    }
    first.push_back(static_cast<int>(taps.size()));
}

void area_resampler::resample(const cv::Mat& src, cv::Size to, cv::Mat& dst) {
    if (src.size() != from_ || to != to_) {
        build(src.cols, to.width, x_first_, x_taps_);
        build(src.rows, to.height, y_first_, y_taps_);
        row_.assign(static_cast<std::size_t>(src.cols), 0.0f);
        from_ = src.size();
        to_ = to;
    }
    dst.create(to, CV_8U);
    float* row = row_.data();
    for (int y = 0; y < to.height; ++y) {
        // the output row's input rows, blended; then each output pixel from its input columns
        std::fill(row_.begin(), row_.end(), 0.0f);
        for (int k = y_first_[static_cast<std::size_t>(y)]; k < y_first_[static_cast<std::size_t>(y) + 1]; ++k) {
            const tap& t = y_taps_[static_cast<std::size_t>(k)];
            const std::uint8_t* s = src.ptr<std::uint8_t>(t.index);
            for (int x = 0; x < src.cols; ++x) row[x] += t.weight * static_cast<float>(s[x]);
        }
        std::uint8_t* d = dst.ptr<std::uint8_t>(y);
        for (int x = 0; x < to.width; ++x) {
            float v = 0;
            for (int k = x_first_[static_cast<std::size_t>(x)]; k < x_first_[static_cast<std::size_t>(x) + 1]; ++k)
                v += x_taps_[static_cast<std::size_t>(k)].weight * row[x_taps_[static_cast<std::size_t>(k)].index];
            d[x] = cv::saturate_cast<std::uint8_t>(v);
        }
    }
}

const cv::Mat& as_bgr_u8(const cv::Mat& frame, frame_scratch& scratch) {
    if (frame.depth() == CV_8U && frame.channels() == 3) return frame;
    const cv::Mat* img = &frame;
    if (frame.depth() != CV_8U) {
        frame.convertTo(scratch.a, CV_8U, 255.0 * unit_scale(frame.depth()));
        img = &scratch.a;
    }
    if (img->channels() == 3) return *img;
    cv::cvtColor(*img, scratch.b, img->channels() == 1 ? cv::COLOR_GRAY2BGR : cv::COLOR_BGRA2BGR);
    return scratch.b;
}

}  // namespace neuroloop::sense::detail
