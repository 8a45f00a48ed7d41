#pragma once
// One frame of the trial video in the style of seed 000's Fig. 4: the observer's view, the
// robot's eye inset in a corner clear of the robot, the time, behaviour and actor action as labels, and a
// scrolling spike-raster strip along the bottom.
#include <cmath>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <opencv2/core/mat.hpp>

#include "neuroloop/io/raster.hpp"

namespace neuroloop::io {

/// The last window_ms of spikes as a picture: each spike is plotted as it comes into a ring of
/// pixel columns, one per window_ms / width of time, so that drawing a frame copies columns
/// rather than reading back every spike of the window (a quarter of a million in the snakes'
/// NEF brains). The ring holds two windows, as a frame is filmed a little before the newest
/// spikes, which must not overwrite its oldest columns.
class raster_strip {
public:
    raster_strip(std::vector<raster_group> groups, double window_ms, cv::Size size);
    /// Spikes come in time order; one older than the ring's columns is left out.
    void add(double t_ms, std::size_t neuron);
    /// Draws the window ending at now_ms into `area`, a region of the frame of the strip's size:
    /// the column of now_ms at its right edge.
    void draw(cv::Mat& area, double now_ms) const;
    /// The column of `area` where a spike at t_ms shows in the window ending at now_ms, if any.
    std::optional<int> column(double t_ms, double now_ms) const;

private:
    std::int64_t bin(double t_ms) const { return static_cast<std::int64_t>(std::floor(t_ms / column_ms_)); }
    /// The ring column that holds time bin b.
    int ring_column(std::int64_t b) const { return static_cast<int>(((b % ring_.cols) + ring_.cols) % ring_.cols); }
    std::vector<raster_group> groups_;
    std::size_t n_neurons_ = 0;
    cv::Size size_;
    double column_ms_;
    cv::Mat ring_;                     ///< size.height × 2·size.width: ring column c holds time bin bins_[c]
    std::vector<std::int64_t> bins_;  ///< −1: none yet
};

struct frame_labels {
    double t_s = 0;
    std::string behaviour, action;
};

/// The robot-eye inset over the observer's view: a quarter of its height, 8 px from a corner.
struct frame_inset {
    const cv::Mat* image = nullptr;
    std::string label = "robot eye";
    int corner = 0;  ///< 0 lower left, 1 lower right, 2 upper right, 3 upper left
};

/// Where an inset of `inset`'s size goes in the corner of an observer view of `observer`'s size.
cv::Rect inset_rect(cv::Size observer, cv::Size inset, int corner);
/// The corner for the inset that keeps it off `avoid` (where the robot is in the observer's
/// view): `previous` while it stays clear, so the inset does not jump about, else the corner
/// that overlaps it least and, of those, the farthest from it.
int inset_corner(cv::Size observer, cv::Size inset, const std::optional<cv::Rect2d>& avoid, int previous);

/// Composes the frame into `out` (the observer's size plus the strip's height, when a strip is given).
void compose_frame(const cv::Mat& observer, const frame_inset& inset, const frame_labels& labels, const raster_strip* strip, cv::Mat& out);

/// The height of the raster strip below the observer's view.
inline constexpr int strip_height_px = 96;

}  // namespace neuroloop::io
