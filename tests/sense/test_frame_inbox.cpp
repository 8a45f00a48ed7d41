// A browser's frames come off the network: whatever the bytes, a frame is taken only when it is a
// JPEG of the camera's own size, and everything else is dropped and counted by its reason. The
// fuzzed frames run under the sanitizers in CI.
#include <gtest/gtest.h>

#include <random>
#include <string>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "neuroloop/sense/frame_inbox.hpp"

namespace neuroloop::sense {

namespace {
std::string jpeg_of(const cv::Mat& img, int quality = 85, bool progressive = false) {
    std::vector<uchar> buf;
    cv::imencode(".jpg", img, buf, {cv::IMWRITE_JPEG_QUALITY, quality, cv::IMWRITE_JPEG_PROGRESSIVE, progressive ? 1 : 0});
    return {buf.begin(), buf.end()};
}

cv::Mat bar_frame(cv::Size size, int x) {
    cv::Mat img(size, CV_8UC3, cv::Scalar(20, 20, 20));
    cv::rectangle(img, cv::Rect(x, 0, 12, size.height), cv::Scalar(240, 240, 240), cv::FILLED);
    return img;
}
}  // namespace

TEST(frame_inbox, hands_the_newest_frame_to_the_camera_once) {
    frame_inbox inbox({160, 160});
    cv::Mat out(160, 160, CV_8UC3, cv::Scalar(0, 0, 0));
    EXPECT_FALSE(inbox.read_at(0, out));
    ASSERT_EQ(inbox.post(jpeg_of(bar_frame({160, 160}, 10)), 0.5), frame_inbox::verdict::accepted);
    ASSERT_EQ(inbox.post(jpeg_of(bar_frame({160, 160}, 100)), 0.6), frame_inbox::verdict::accepted);
    ASSERT_TRUE(inbox.read_at(0.1, out));
    // the newer frame, its pixels as sent (JPEG's loss aside): the bar at x = 100..111
    ASSERT_EQ(out.size(), cv::Size(160, 160));
    EXPECT_GT(out.at<cv::Vec3b>(80, 105)[0], 200);
    EXPECT_LT(out.at<cv::Vec3b>(80, 15)[0], 60);
    EXPECT_DOUBLE_EQ(inbox.media_time_read(), 0.6);
    EXPECT_FALSE(inbox.read_at(0.2, out)) << "a frame is read once";
    const auto c = inbox.totals();
    EXPECT_EQ(c.accepted, 2u);
    EXPECT_EQ(c.read, 1u);
    EXPECT_EQ(c.replaced, 1u);
    EXPECT_EQ(c.dropped(), 0u);
}

TEST(frame_inbox, drops_and_counts_what_is_not_a_frame_of_its_size) {
    frame_inbox inbox({160, 160});
    const std::string good = jpeg_of(bar_frame({160, 160}, 60));
    EXPECT_EQ(inbox.post(std::string(frame_inbox::max_bytes + 1, '\xff'), 0), frame_inbox::verdict::too_large);
    EXPECT_EQ(inbox.post("not a picture", 0), frame_inbox::verdict::not_jpeg);
    EXPECT_EQ(inbox.post(jpeg_of(bar_frame({320, 240}, 60)), 0), frame_inbox::verdict::wrong_size);
    // a header that declares the camera's size over a body cut short
    EXPECT_EQ(inbox.post(good.substr(0, good.size() / 3), 0), frame_inbox::verdict::undecodable);
    // progressive JPEGs are taken too
    EXPECT_EQ(inbox.post(jpeg_of(bar_frame({160, 160}, 60), 85, true), 0), frame_inbox::verdict::accepted);
    // a tiny file that declares 60000 x 60000 pixels is refused before any is allocated
    std::string bomb = jpeg_of(bar_frame({16, 16}, 2));
    const auto sof = bomb.find("\xff\xc0");
    ASSERT_NE(sof, std::string::npos);
    bomb[sof + 5] = '\xea', bomb[sof + 6] = '\x60', bomb[sof + 7] = '\xea', bomb[sof + 8] = '\x60';
    EXPECT_EQ(inbox.post(bomb, 0), frame_inbox::verdict::wrong_size);
    const auto c = inbox.totals();
    EXPECT_EQ(c.too_large, 1u);
    EXPECT_EQ(c.not_jpeg, 1u);
    EXPECT_EQ(c.wrong_size, 2u);
    EXPECT_EQ(c.undecodable, 1u);
    EXPECT_EQ(c.accepted, 1u);
}

TEST(frame_inbox, survives_a_thousand_fuzzed_frames) {
    // truncated JPEGs, bytes flipped in valid ones, random bytes behind a JPEG's first marker,
    // and plain random bytes: none may crash or be taken as a frame unless it decodes whole
    frame_inbox inbox({160, 160});
    const std::string good = jpeg_of(bar_frame({160, 160}, 70));
    std::mt19937 rng(1234);
    std::uint64_t taken = 0;
    for (int i = 0; i < 1000; ++i) {
        std::string f;
        switch (i % 4) {
            case 0: f = good.substr(0, std::uniform_int_distribution<std::size_t>(0, good.size() - 1)(rng)); break;
            case 1:
                f = good;
                for (int k = 0; k < 8; ++k) f[std::uniform_int_distribution<std::size_t>(2, f.size() - 1)(rng)] = static_cast<char>(rng());
                break;
            case 2:
                f = "\xff\xd8";
                for (int k = 0; k < 600; ++k) f += static_cast<char>(rng());
                break;
            default:
                for (int k = 0, n = static_cast<int>(rng() % 5000); k < n; ++k) f += static_cast<char>(rng());
        }
        if (inbox.post(f, i) == frame_inbox::verdict::accepted) ++taken;
    }
    const auto c = inbox.totals();
    EXPECT_EQ(c.accepted + c.dropped(), 1000u);
    EXPECT_EQ(c.accepted, taken);
    // a cut file, random bytes and most flipped bytes are corrupt data; a flip that keeps the
    // data valid (a quantisation value, a coefficient) decodes to a damaged picture, of its size
    EXPECT_LT(c.accepted, 100u);
    EXPECT_GE(c.undecodable + c.not_jpeg, 900u);
}

}  // namespace neuroloop::sense
