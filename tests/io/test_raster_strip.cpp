// The video's raster strip draws the spikes of its window where their time and neuron put them,
// in their group's colour, and nothing else: not those before the window, not those recorded
// after the frame's time, and the window's oldest columns survive the spikes that come after it.
#include <gtest/gtest.h>

#include <opencv2/core.hpp>

#include "neuroloop/io/video_frame.hpp"

namespace neuroloop::io {
namespace {

constexpr int cols = 400, rows = 100;
constexpr double window_ms = 1000;  // 2.5 ms a column
const cv::Vec3b background(20, 20, 20);

cv::Mat drawn(const raster_strip& strip, double now) {
    cv::Mat area(rows, cols, CV_8UC3, cv::Scalar(0, 0, 0));
    strip.draw(area, now);
    return area;
}

}  // namespace

TEST(RasterStrip, a_spike_shows_where_its_time_and_neuron_put_it_only_within_the_window) {
    raster_strip strip({{"exc", 0, 50}, {"inh", 50, 50}}, window_ms, {cols, rows});
    strip.add(100, 30);   // before the window
    strip.add(1500, 30);  // in it: exc
    strip.add(1900, 80);  // in it: inh
    strip.add(2100, 40);  // after the frame's time
    ASSERT_EQ(strip.column(1500, 2000), cols / 2 - 1);  // half a window back from the right edge
    ASSERT_EQ(strip.column(2000, 2000), cols - 1);
    EXPECT_FALSE(strip.column(100, 2000));
    EXPECT_FALSE(strip.column(2100, 2000));
    const cv::Mat a = drawn(strip, 2000);
    const cv::Vec3b exc = a.at<cv::Vec3b>(30, *strip.column(1500, 2000)), inh = a.at<cv::Vec3b>(80, *strip.column(1900, 2000));
    EXPECT_NE(exc, background);
    EXPECT_NE(inh, background);
    EXPECT_NE(exc, inh);  // each group its colour
    // spikes are the only pixels off the background, but for the group labels and their divider
    int others = 0;
    for (int r = 0; r < rows; ++r)
        for (int c = 60; c < cols; ++c)
            if (a.at<cv::Vec3b>(r, c) != background && r != rows / 2) ++others;
    EXPECT_EQ(others, 2);
}

TEST(RasterStrip, the_window_scrolls_and_keeps_its_oldest_columns_beside_newer_spikes) {
    const auto neuron = [](int k) { return static_cast<std::size_t>(k * 7 % 100); };
    for (const double now : {1200.0, 2500.0}) {
        // the frame is filmed before the spikes up to most of a window later came (a filmed
        // frame is drawn while the loop moves on): those must not show, nor overwrite its own
        raster_strip strip({{"all", 0, 100}}, window_ms, {cols, rows});
        for (int k = 0; 40.0 * k <= now + 0.9 * window_ms; ++k) strip.add(40.0 * k, neuron(k));  // one column each
        const cv::Mat a = drawn(strip, now);
        for (int k = 0; 40.0 * k <= now + 0.9 * window_ms; ++k) {
            const auto c = strip.column(40.0 * k, now);
            const bool inside = 40.0 * k <= now && 40.0 * k > now - window_ms;
            ASSERT_EQ(c.has_value(), inside) << "spike " << k << " at " << now;
            if (c && *c >= 60) EXPECT_NE(a.at<cv::Vec3b>(static_cast<int>(neuron(k)), *c), background) << "spike " << k << " at " << now;
        }
    }
}

}  // namespace neuroloop::io
