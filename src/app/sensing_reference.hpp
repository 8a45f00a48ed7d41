#pragma once
// Bare references for the sensing benchmarks (`neuroloop bench` and bench/bench_sense.cpp): the
// plainest versions of what the sense module does, against which its cost is quoted.
#include <array>
#include <cmath>
#include <cstdint>
#include <vector>

#include <opencv2/imgproc.hpp>

#include "neuroloop/sense/dvs_emulator.hpp"

namespace neuroloop::sensing_reference {

// 128×128 gray: a bright bar 30 px wide (200 on 20) sweeping 1 px a frame, or a still scene
inline std::vector<cv::Mat> dvs_frames(bool moving) {
    std::vector<cv::Mat> frames;
    for (int k = 0; k < 128; ++k) {
        const int x = moving ? 10 + (k < 64 ? k : 127 - k) : 40;
        cv::Mat f(128, 128, CV_8UC1, cv::Scalar(20));
        cv::rectangle(f, cv::Point(x, 30), cv::Point(x + 29, 99), cv::Scalar(200), cv::FILLED);
        frames.push_back(f);
    }
    return frames;
}

// The reference: the plainest per-pixel DVS, one threshold for all pixels, at most one event a
// pixel a frame stamped with the frame time, the reference reset to the new log intensity; no
// interpolation, mismatch, refractory period or noise.
struct bare_dvs {
    std::array<float, 256> lut{};
    std::vector<float> ref;
    float c = 0.2f;
    explicit bare_dvs(const cv::Mat& first) : ref(first.total()) {
        for (int v = 0; v < 256; ++v) lut[static_cast<std::size_t>(v)] = static_cast<float>(std::log(v / 255.0 + 0.01));
        for (std::size_t i = 0; i < ref.size(); ++i) ref[i] = lut[first.data[i]];
    }
    void process(const cv::Mat& f, std::int64_t t, std::vector<sense::dvs_event>& out) {
        for (int y = 0; y < f.rows; ++y) {
            const std::uint8_t* g = f.ptr<std::uint8_t>(y);
            float* r = ref.data() + static_cast<std::size_t>(y) * static_cast<std::size_t>(f.cols);
            for (int x = 0; x < f.cols; ++x) {
                const float l = lut[g[x]], d = l - r[x];
                if (d >= c || d <= -c) {
                    out.push_back({static_cast<std::uint16_t>(x), static_cast<std::uint16_t>(y), t, static_cast<std::int8_t>(d > 0 ? 1 : -1)});
                    r[x] = l;
                }
            }
        }
    }
};

}  // namespace neuroloop::sensing_reference
