// External video: a file written with OpenCV's MJPG writer is read back frame by frame, resized
// and looped, and played by its timestamps at any reading rate; a source that cannot be opened
// is a clear input error.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>

#include <fmt/format.h>
#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>

#include "../render/frame_code.hpp"
#include "../test_util.hpp"
#include "neuroloop/sense/video_input.hpp"

using namespace neuroloop::sense;

namespace {

// twelve 64×48 frames, frame k a disk at x = 8 + 4k on gray k·16
std::string write_clip(const neuroloop::test::temp_dir& dir) {
    const std::string path = dir / "clip.avi";
    cv::VideoWriter out(path, cv::VideoWriter::fourcc('M', 'J', 'P', 'G'), 25.0, cv::Size(64, 48));
    if (!out.isOpened()) return {};
    for (int k = 0; k < 12; ++k) {
        cv::Mat f(48, 64, CV_8UC3, cv::Scalar::all(k * 16));
        cv::circle(f, {8 + 4 * k, 24}, 6, cv::Scalar(255, 255, 255), cv::FILLED);
        out.write(f);
    }
    return path;
}

// frame k of `frames` carries k in eight blocks of 40 x 40 pixels
const neuroloop::test::frame_code numbers{{0, 0, 160, 80}, 4, 2};

std::string write_numbered_clip(const neuroloop::test::temp_dir& dir, double fps, int frames) {
    const std::string path = dir / fmt::format("numbered_{}fps.avi", fps);
    cv::VideoWriter out(path, cv::VideoWriter::fourcc('M', 'J', 'P', 'G'), fps, cv::Size(160, 80));
    if (!out.isOpened()) return {};
    for (int k = 0; k < frames; ++k) out.write(numbers.frame({160, 80}, k));
    return path;
}

video_spec source(const std::string& path) {
    video_spec s;
    s.source = path;
    return s;
}

}  // namespace

TEST(VideoInput, a_written_clip_reads_back_frame_by_frame) {
    neuroloop::test::temp_dir dir;
    const std::string path = write_clip(dir);
    ASSERT_FALSE(path.empty()) << "OpenCV could not write MJPG";
    video_input in{source(path)};
    EXPECT_FALSE(in.is_camera());
    EXPECT_EQ(in.frame_size(), cv::Size(64, 48));
    EXPECT_EQ(in.frame_count(), 12);
    EXPECT_NEAR(in.fps(), 25.0, 1e-6);
    cv::Mat f;
    int n = 0;
    while (in.read(f)) {
        EXPECT_EQ(f.size(), cv::Size(64, 48));
        EXPECT_EQ(f.type(), CV_8UC3);
        EXPECT_NEAR(f.at<cv::Vec3b>(4, 60)[1], n * 16, 8) << "frame " << n;  // the background, after JPEG
        EXPECT_GT(f.at<cv::Vec3b>(24, 8 + 4 * n)[1], 200) << "frame " << n;   // the disk
        ++n;
    }
    EXPECT_EQ(n, 12);
    EXPECT_EQ(in.frames_read(), 12);
}

TEST(VideoInput, frames_are_resized_and_a_looping_file_starts_again) {
    neuroloop::test::temp_dir dir;
    const std::string path = write_clip(dir);
    ASSERT_FALSE(path.empty());
    video_spec spec = source(path);
    spec.width = 32;
    spec.height = 24;
    spec.loop = true;
    video_input in{spec};
    cv::Mat f;
    for (int k = 0; k < 30; ++k) {
        ASSERT_TRUE(in.read(f)) << "frame " << k;
        EXPECT_EQ(f.size(), cv::Size(32, 24));
        if (k == 12) {
            EXPECT_NEAR(f.at<cv::Vec3b>(2, 30)[1], 0, 8);  // frame 0 again
        }
    }
    EXPECT_EQ(in.frames_read(), 30);
}

TEST(VideoInput, a_missing_or_unreadable_source_is_an_input_error) {
    neuroloop::test::temp_dir dir;
    const std::string missing = dir / "nowhere.avi";
    try {
        video_input in{source(missing)};
        FAIL() << "a missing file was opened";
    } catch (const neuroloop::core::input_error& e) {
        const std::string what = e.what();
        EXPECT_NE(what.find(missing), std::string::npos) << what;
        EXPECT_NE(what.find("(expected "), std::string::npos) << what;
    }
    const std::string text = dir.file("notes.avi", "this is not a video\n");
    video_spec spec = source(text);
    spec.loc = {"scenes/dog.yaml", 8, 11};
    try {
        video_input in{spec};
        FAIL() << "a text file was opened as video";
    } catch (const neuroloop::core::input_error& e) {
        const std::string what = e.what();
        EXPECT_NE(what.find("scenes/dog.yaml:8:11"), std::string::npos) << what;
        EXPECT_NE(what.find(text), std::string::npos) << what;
    }
    EXPECT_THROW(video_input(video_spec{}), neuroloop::core::input_error);  // no source at all
}

TEST(VideoInput, a_file_keeps_its_own_timing_at_any_reading_rate) {
    neuroloop::test::temp_dir dir;
    for (const double fps : {10.0, 25.0, 30.0}) {
        const int frames = static_cast<int>(fps * 3);  // three seconds
        const std::string path = write_numbered_clip(dir, fps, frames);
        ASSERT_FALSE(path.empty());
        for (const double reader_hz : {10.0, 60.0}) {
            video_input in{source(path)};
            ASSERT_NEAR(in.fps(), fps, 1e-6);
            cv::Mat f;
            long fresh = 0, distinct = 0;
            int last = -1;
            // the reader's frame j at j / reader_hz sees the file's latest frame stamped at or before it
            for (int j = 0; j < static_cast<int>(reader_hz * 4); ++j) {
                const double t = j / reader_hz;
                fresh += in.read_at(t, f);
                const int expected = std::min(frames - 1, static_cast<int>(std::floor(t * fps + 1e-9)));
                ASSERT_EQ(numbers.read(f), expected) << fps << " fps read at " << reader_hz << " Hz, t = " << t << " s";
                distinct += expected != last;
                last = expected;
            }
            // each frame seen is delivered once, and one no one saw is skipped, not converted
            EXPECT_EQ(fresh, distinct) << fps << " fps read at " << reader_hz << " Hz";
            EXPECT_EQ(in.frames_read(), distinct);
        }
    }
}
