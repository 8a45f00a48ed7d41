// The colour filter: centroids of drawn disks, pinhole angles, hue ranges that wrap through red,
// the largest-blob mode, and frames without a target.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "neuroloop/sense/colour_blob.hpp"
#include "synthetic_frames.hpp"

using namespace neuroloop::sense;
using neuroloop::test::disk;

namespace {

const cv::Size frame_size{320, 240};
const cv::Scalar blue_screen{200, 60, 30}, green{40, 220, 40};

// the pinhole formula written out independently: f from the horizontal field of view
double pinhole(double offset_px, double width_px, double fov_deg) {
    const double f = (width_px / 2) / std::tan(fov_deg / 2 * std::numbers::pi / 180);
    return std::atan(offset_px / f);
}

}  // namespace

TEST(ColourBlob, a_green_disk_is_found_at_its_centre_with_its_pinhole_angles) {
    colour_blob_spec spec;  // green: hue 90..150°, 60° field of view
    colour_blob blob{spec};
    for (const cv::Point c : {cv::Point(200, 70), cv::Point(40, 200), cv::Point(160, 120)}) {
        const auto b = blob.detect(disk(frame_size, c, 15, green, blue_screen));
        ASSERT_TRUE(b.has_value());
        EXPECT_NEAR(b->x_px, c.x, 1.0);
        EXPECT_NEAR(b->y_px, c.y, 1.0);
        EXPECT_NEAR(b->horizontal_rad, pinhole(c.x - 159.5, 320, 60), 1e-3);
        EXPECT_NEAR(b->vertical_rad, pinhole(119.5 - c.y, 320, 60), 1e-3);
        EXPECT_NEAR(static_cast<double>(b->pixels), std::numbers::pi * 15 * 15, 0.1 * std::numbers::pi * 15 * 15);
        EXPECT_EQ(b->pixels, blob.matching_pixels());
    }
    // right of centre is a positive angle, above centre a positive elevation
    const auto b = blob.detect(disk(frame_size, {300, 20}, 10, green, blue_screen));
    ASSERT_TRUE(b);
    EXPECT_GT(b->horizontal_rad, 0.4);
    EXPECT_LT(b->horizontal_rad, 30 * std::numbers::pi / 180);
    EXPECT_GT(b->vertical_rad, 0.2);
}

TEST(ColourBlob, no_target_when_no_pixel_matches) {
    colour_blob blob{colour_blob_spec{}};
    EXPECT_FALSE(blob.detect(cv::Mat(frame_size, CV_8UC3, blue_screen)).has_value());
    EXPECT_EQ(blob.matching_pixels(), 0u);
    // a gray frame has no hue to match
    EXPECT_FALSE(blob.detect(cv::Mat(frame_size, CV_8UC1, cv::Scalar(128))).has_value());
    // too few pixels
    colour_blob_spec spec;
    spec.min_pixels = 1000;
    colour_blob strict{spec};
    EXPECT_FALSE(strict.detect(disk(frame_size, {100, 100}, 10, green, blue_screen)).has_value());
    EXPECT_GT(strict.matching_pixels(), 250u);
}

TEST(ColourBlob, a_hue_range_may_wrap_through_red) {
    colour_blob_spec spec;
    spec.hue_lo_deg = 340;
    spec.hue_hi_deg = 20;
    colour_blob blob{spec};
    const cv::Scalar red{0, 0, 255}, crimson{60, 0, 255} /* hue ≈ 346° */, orange{0, 200, 255} /* ≈ 47° */;
    EXPECT_TRUE(blob.detect(disk(frame_size, {60, 60}, 12, red, blue_screen)));
    EXPECT_TRUE(blob.detect(disk(frame_size, {60, 60}, 12, crimson, blue_screen)));
    EXPECT_FALSE(blob.detect(disk(frame_size, {60, 60}, 12, orange, blue_screen)));
    EXPECT_FALSE(blob.detect(disk(frame_size, {60, 60}, 12, green, blue_screen)));
}

TEST(ColourBlob, the_largest_blob_mode_ignores_smaller_ones) {
    cv::Mat f = disk(frame_size, {80, 120}, 25, green, blue_screen);
    cv::circle(f, {260, 60}, 8, green, cv::FILLED);
    colour_blob_spec spec;
    colour_blob all{spec};
    spec.largest_blob = true;
    colour_blob largest{spec};
    const auto a = all.detect(f), l = largest.detect(f);
    ASSERT_TRUE(a && l);
    EXPECT_NEAR(l->x_px, 80, 1.0);
    EXPECT_NEAR(l->y_px, 120, 1.0);
    EXPECT_GT(a->x_px, 85);  // the moment centroid is pulled toward the small disk
    EXPECT_LT(l->pixels, a->pixels);
    EXPECT_EQ(largest.matching_pixels(), a->pixels);
    EXPECT_EQ(largest.mask().size(), frame_size);
}

TEST(ColourBlob, a_bad_spec_names_its_key) {
    colour_blob_spec spec;
    spec.horizontal_fov_deg = 180;
    spec.loc = {"scenes/snake_pursuit.yaml", 40, 3};
    try {
        colour_blob blob{spec};
        FAIL() << "a 180° pinhole was accepted";
    } catch (const neuroloop::core::input_error& e) {
        EXPECT_NE(std::string(e.what()).find("scenes/snake_pursuit.yaml:40:3: colour_blob.horizontal_fov_deg"), std::string::npos) << e.what();
    }
}
