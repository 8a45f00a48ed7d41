#pragma once
// The colour filter of seed 001's visual pursuit: pixels within an HSV range form the target,
// whose centroid becomes a pixel position and, through a pinhole camera of known horizontal field
// of view, the angles at which the camera sees it.
//
// Pixel coordinates are those of pixel centres (pixel (0, 0) is centred at 0, 0), so the optical
// axis passes through cx = (w − 1)/2, cy = (h − 1)/2, and with f = (w/2) / tan(fov/2) (square
// pixels, so the same f serves both axes):
//   horizontal = atan((x − cx) / f)   positive to the right of the image centre
//   vertical   = atan((cy − y) / f)   positive above it
#include <cstddef>
#include <memory>
#include <optional>
#include <utility>

#include <opencv2/core.hpp>

#include "neuroloop/sense/sense_spec.hpp"

namespace neuroloop::sense {

struct blob_position {
    double x_px = 0, y_px = 0;                   ///< centroid, in pixels from the top-left pixel's centre
    double horizontal_rad = 0, vertical_rad = 0;  ///< camera angles of the centroid (see above)
    std::size_t pixels = 0;                      ///< pixels in the blob (or all matching pixels)
};

class colour_blob {
public:
    /// Checks the spec (core::input_error at spec.loc).
    explicit colour_blob(const colour_blob_spec& spec);
    ~colour_blob();
    colour_blob(colour_blob&&) noexcept;
    colour_blob& operator=(colour_blob&&) noexcept;

    /// The target in a BGR (or BGRA, or gray) frame, or nothing when fewer than spec.min_pixels
    /// pixels match. Allocation-free once warmed up, unless spec.largest_blob asks for OpenCV's
    /// connected components, which size their tables by the number of blobs.
    std::optional<blob_position> detect(const cv::Mat& frame);

    /// Pixels that matched the HSV range in the last frame (all of them, whichever blob won).
    std::size_t matching_pixels() const;
    /// The last frame's mask (CV_8U, 255 where the range matched); filled only in largest-blob mode.
    const cv::Mat& mask() const;
    /// Pinhole angles of a pixel position in a frame of `size` for this spec's field of view.
    std::pair<double, double> angles(double x_px, double y_px, cv::Size size) const;
    const colour_blob_spec& spec() const;

private:
    struct impl;
    std::unique_ptr<impl> impl_;
};

}  // namespace neuroloop::sense
