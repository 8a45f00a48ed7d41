#pragma once
// One frame of the trial video in the style of seed 000's Fig. 4: the observer's view, the
// robot's eye inset in the lower left, the time, behaviour and actor action as labels, and a
// scrolling spike-raster strip along the bottom.
#include <cstdint>
#include <string>
#include <vector>

#include <opencv2/core/mat.hpp>

#include "neuroloop/io/raster.hpp"

namespace neuroloop::io {

/// The last window_ms of spikes, kept in a ring of fixed capacity (the oldest are overwritten).
class raster_strip {
public:
    raster_strip(std::vector<raster_group> groups, double window_ms, std::size_t capacity = 1 << 18);
    void add(double t_ms, std::size_t neuron);
    /// Draws the window ending at now_ms into `area` (a region of the frame).
    void draw(cv::Mat& area, double now_ms) const;

private:
    std::vector<raster_group> groups_;
    std::size_t n_neurons_ = 0;
    double window_ms_;
    std::vector<std::pair<float, std::uint32_t>> ring_;
    std::size_t next_ = 0, filled_ = 0;
};

struct frame_labels {
    double t_s = 0;
    std::string behaviour, action;
};

/// Composes the frame into `out` (the observer's size plus the strip's height, when a strip is given).
void compose_frame(const cv::Mat& observer, const cv::Mat* inset, const frame_labels& labels, const raster_strip* strip, cv::Mat& out);

/// The height of the raster strip below the observer's view.
inline constexpr int strip_height_px = 96;

}  // namespace neuroloop::io
