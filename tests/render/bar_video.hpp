#pragma once
// A generated actor for live-input tests: a video of bright bars on a dark ground that move
// sideways (vertical bars), up and down (horizontal bars) or keep still, segment by segment; grey
// on dark, a moderate contrast that leaves the Gabor probabilities short of saturation.
#include <string>
#include <vector>

#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>

namespace neuroloop::test {

enum class bars { vertical, horizontal, still };

/// Writes `path` (MJPG) at `fps`, 160 x 160, `frames` frames of each segment in turn; false if
/// no writer opens.
inline bool write_bar_video(const std::string& path, double fps, const std::vector<std::pair<bars, int>>& segments) {
    cv::VideoWriter w(path, cv::VideoWriter::fourcc('M', 'J', 'P', 'G'), fps, {160, 160});
    if (!w.isOpened()) return false;
    int k = 0;
    for (const auto& [kind, frames] : segments)
        for (int i = 0; i < frames; ++i, ++k) {
            cv::Mat f(160, 160, CV_8UC3, cv::Scalar(40, 40, 40));
            for (int b = 0; b < 4; ++b) {
                const int at = 10 + 40 * b + (kind == bars::still ? 0 : 6 * (k % 5));
                if (kind == bars::horizontal)
                    cv::rectangle(f, {0, at}, {159, at + 10}, {120, 120, 120}, cv::FILLED);
                else
                    cv::rectangle(f, {at, 0}, {at + 10, 159}, {120, 120, 120}, cv::FILLED);
            }
            w.write(f);
        }
    return true;
}

}  // namespace neuroloop::test
