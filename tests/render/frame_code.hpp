#pragma once
// A frame's number drawn into it as a grid of big black and white blocks, one bit each: blocks
// of 32 pixels and more come through H.264 and Motion-JPEG unmistakably, so a decoded video
// says which frame each of its frames was.
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

namespace neuroloop::test {

struct frame_code {
    cv::Rect area;  ///< where the blocks are, bit 0 top left, row by row
    int cols = 4, rows = 3;

    cv::Rect block(int b) const {
        const int w = area.width / cols, h = area.height / rows;
        return {area.x + (b % cols) * w, area.y + (b / cols) * h, w, h};
    }
    /// Draws k's bits over `f` (CV_8UC3).
    void draw(cv::Mat& f, int k) const {
        for (int b = 0; b < cols * rows; ++b) cv::rectangle(f, block(b), cv::Scalar::all((k >> b) & 1 ? 255 : 0), cv::FILLED);
    }
    /// A black frame of `size` carrying k.
    cv::Mat frame(cv::Size size, int k) const {
        cv::Mat f(size, CV_8UC3, cv::Scalar::all(0));
        draw(f, k);
        return f;
    }
    /// The number `f` carries, read from the middle of each block.
    int read(const cv::Mat& f) const {
        int k = 0;
        for (int b = 0; b < cols * rows; ++b) {
            const cv::Rect r = block(b);
            if (cv::mean(f(cv::Rect(r.x + r.width / 4, r.y + r.height / 4, r.width / 2, r.height / 2)))[1] > 128) k |= 1 << b;
        }
        return k;
    }
};

}  // namespace neuroloop::test
