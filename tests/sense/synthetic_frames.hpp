#pragma once
// Frames drawn with OpenCV for the sense tests: bars, edges, disks.
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

namespace neuroloop::test {

/// A white vertical bar (columns x .. x+width-1, rows top .. bottom-1) on black.
inline cv::Mat vertical_bar(cv::Size size, int x, int width, int top, int bottom, int value = 255) {
    cv::Mat img(size, CV_8UC1, cv::Scalar(0));
    cv::rectangle(img, cv::Point(x, top), cv::Point(x + width - 1, bottom - 1), cv::Scalar(value), cv::FILLED);
    return img;
}

/// A filled disk of `bgr` colour on a `background` BGR frame.
inline cv::Mat disk(cv::Size size, cv::Point centre, int radius, cv::Scalar bgr, cv::Scalar background = {0, 0, 0}) {
    cv::Mat img(size, CV_8UC3, background);
    cv::circle(img, centre, radius, bgr, cv::FILLED, cv::LINE_8);
    return img;
}

}  // namespace neuroloop::test
