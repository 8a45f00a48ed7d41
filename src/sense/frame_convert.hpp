#pragma once
// Bringing a camera frame of any size, depth and channel count to the one format a sensor model
// works in, into buffers the caller keeps, so nothing is allocated once their sizes are settled.
#include <vector>

#include <opencv2/core.hpp>

namespace neuroloop::sense::detail {

/// Resampling of 8-bit gray images by area coverage: each output pixel is the mean of the input
/// area it covers, partly covered pixels weighted by their share (OpenCV's INTER_AREA when
/// shrinking, a box-weighted blend when enlarging). Unlike cv::resize at a non-integer ratio it
/// allocates nothing once its tables are built for a pair of sizes.
class area_resampler {
public:
    void resample(const cv::Mat& src, cv::Size to, cv::Mat& dst);

private:
    struct tap {
        int index;
        float weight;
    };
    static void build(int from, int to, std::vector<int>& first, std::vector<tap>& taps);
    cv::Size from_{}, to_{};
    std::vector<int> x_first_, y_first_;  ///< per output column / row: its first tap; one more at the end
    std::vector<tap> x_taps_, y_taps_;
    std::vector<float> row_;              ///< one input-wide row: the weighted sum of input rows
};

/// Intermediate images of a conversion, kept by the caller between frames.
struct frame_scratch {
    cv::Mat a, b;
    area_resampler resampler;
};

/// Gray CV_32F in [0, 1] at the frame's size (8-bit frames are scaled by 1/255, 16-bit by
/// 1/65535, float ones taken as they are).
void to_gray_float(const cv::Mat& frame, frame_scratch& scratch, cv::Mat& out);

/// Gray CV_8U at `size`, resampled by area coverage (float frames are taken to be in [0, 1]).
void to_gray_u8(const cv::Mat& frame, cv::Size size, frame_scratch& scratch, cv::Mat& out);

/// The frame as BGR CV_8U: itself when it already is, else converted into the scratch (gray
/// frames are repeated into the three channels).
const cv::Mat& as_bgr_u8(const cv::Mat& frame, frame_scratch& scratch);

/// Throws std::invalid_argument unless the frame is non-empty with 1, 3 (BGR) or 4 (BGRA)
/// channels of 8-bit, 16-bit or float samples.
void check_frame(const cv::Mat& frame, const char* who);

}  // namespace neuroloop::sense::detail
