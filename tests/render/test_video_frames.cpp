// The video writer keeps every frame it accepts, in order, and counts the rest: each frame
// carries its number as big black and white blocks that survive H.264, the encoder is slowed
// down so a small push budget drops frames, and the decoded file must hold exactly the frames
// push() accepted. Sizes the encoder cannot take are refused before anything is written.
#include <gtest/gtest.h>
#include <sys/resource.h>

#include <csignal>
#include <filesystem>
#include <sstream>
#include <thread>
#include <vector>

#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>

#include "../test_util.hpp"
#include "frame_code.hpp"
#include "neuroloop/io/output_file.hpp"
#include "neuroloop/io/video_writer.hpp"

namespace neuroloop::test {

namespace {
// 12 bits in blocks of 64 x 64 pixels: frame numbers up to 4095
const frame_code code{{0, 0, 256, 192}, 4, 3};

cv::Mat numbered_frame(int k) { return code.frame({256, 192}, k); }

std::vector<int> decoded_numbers(const std::string& file) {
    cv::VideoCapture in(file, cv::CAP_FFMPEG);
    std::vector<int> numbers;
    cv::Mat f;
    while (in.isOpened() && in.read(f)) numbers.push_back(code.read(f));
    return numbers;
}
}  // namespace

TEST(VideoFrames, the_block_code_reads_back_what_it_wrote) {
    for (int k : {0, 1, 2, 1000, 4095}) EXPECT_EQ(code.read(numbered_frame(k)), k);
}

TEST(VideoFrames, a_slow_encoder_loses_no_accepted_frame_and_counts_every_dropped_one) {
    temp_dir d;
    constexpr int pushed = 240;
    std::vector<int> accepted;
    std::size_t frames = 0, dropped = 0, lost = 0;
    std::string file;
    {
        // 10 ms a frame behind a queue of 4, pushed as fast as they come with 1 ms to spare:
        // most frames are dropped, and those accepted wait in the queue while the next ones
        // are copied in
        io::video_writer w(d / "video", 256, 192, 25, {.queue_frames = 4, .encode_delay_ms = 10});
        cv::Mat frame;
        for (int k = 0; k < pushed; ++k) {
            frame = numbered_frame(k);
            if (w.push(frame, 1)) accepted.push_back(k);
        }
        w.close();
        frames = w.frames(), dropped = w.dropped(), lost = w.lost();
        file = w.path();
        EXPECT_EQ(w.codec(), "H.264");
        EXPECT_EQ(w.error(), "");
    }
    ASSERT_GT(accepted.size(), 10u);
    ASSERT_LT(accepted.size(), static_cast<std::size_t>(pushed) - 20) << "the encoder was not slow enough to drop frames";
    EXPECT_EQ(frames + dropped, static_cast<std::size_t>(pushed));
    EXPECT_EQ(frames, accepted.size());
    EXPECT_EQ(lost, 0u);
    const std::vector<int> decoded = decoded_numbers(file);
    // in the file exactly what was accepted, each once, in order: none overwritten in the queue
    EXPECT_EQ(decoded, accepted);
    for (std::size_t i = 1; i < decoded.size(); ++i) ASSERT_LT(decoded[i - 1], decoded[i]) << "at frame " << i;
}

TEST(VideoFrames, every_frame_is_kept_when_the_loop_waits_for_the_encoder) {
    temp_dir d;
    std::vector<int> expected;
    std::string file;
    {
        io::video_writer w(d / "video", 256, 192, 25, {.queue_frames = 2, .encode_delay_ms = 3});
        for (int k = 0; k < 60; ++k) {
            ASSERT_TRUE(w.push(numbered_frame(k), -1));
            expected.push_back(k);
        }
        w.close();
        EXPECT_EQ(w.frames(), 60u);
        EXPECT_EQ(w.dropped(), 0u);
        file = w.path();
    }
    EXPECT_EQ(decoded_numbers(file), expected);
}

TEST(VideoFrames, without_an_encoder_thread_each_push_encodes_its_frame_before_it_returns) {
    temp_dir d;
    std::vector<int> expected;
    std::string file;
    {
        const auto threads = [] { return std::distance(std::filesystem::directory_iterator("/proc/self/task"), {}); };
        const auto before = threads();
        io::video_writer w(d / "video", 256, 192, 25, {.queue_frames = 2, .encoder_thread = false});
        EXPECT_EQ(threads(), before) << "an encoder thread was started";
        for (int k = 0; k < 30; ++k) {
            const double spent = w.encode_seconds();
            ASSERT_TRUE(w.push(numbered_frame(k), 0));  // no wait: a push never finds the queue full
            expected.push_back(k);
            EXPECT_GT(w.encode_seconds(), spent) << "frame " << k << " was left for later";
        }
        w.close();
        EXPECT_EQ(w.dropped(), 0u);
        file = w.path();
    }
    EXPECT_EQ(decoded_numbers(file), expected);
}

namespace {
// threads of this process at a nice value of 10: field 19 of /proc/self/task/*/stat
int background_threads() {
    int n = 0;
    for (const auto& task : std::filesystem::directory_iterator("/proc/self/task")) {
        std::istringstream stat(read_file(task.path() / "stat"));
        std::string field;
        std::getline(stat, field, ')');  // the name may hold spaces: skip past it
        for (int k = 3; k <= 19 && stat >> field; ++k) {}
        n += field == "10";
    }
    return n;
}
}  // namespace

TEST(VideoFrames, the_encoder_thread_gives_way_to_the_step) {
    temp_dir d;
    const int before = background_threads();
    io::video_writer w(d / "video", 256, 192, 25);
    // the thread lowers its own priority as it starts: wait for it to have run
    ASSERT_TRUE(w.push(numbered_frame(0), -1));
    for (int k = 0; k < 100 && background_threads() == before; ++k) std::this_thread::sleep_for(std::chrono::milliseconds(5));
    EXPECT_EQ(background_threads(), before + 1);
    w.close();
}

TEST(VideoFrames, a_size_no_encoder_takes_is_refused_before_a_file_is_made) {
    temp_dir d;
    EXPECT_FALSE(io::video_writer::size_problem(640, 576));
    EXPECT_FALSE(io::video_writer::size_problem(8192, 4352));
    ASSERT_TRUE(io::video_writer::size_problem(8192, 8192));
    EXPECT_NE(io::video_writer::size_problem(8192, 8192)->find("8192 x 8192"), std::string::npos);
    EXPECT_TRUE(io::video_writer::size_problem(9000, 16));
    EXPECT_THROW(io::video_writer(d / "video", 8192, 8192, 25), std::runtime_error);
    EXPECT_TRUE(std::filesystem::is_empty(d.path));
}

TEST(VideoFrames, when_the_disk_fills_up_the_count_is_what_the_file_holds) {
    // a file size limit stands for a full disk: writes past 40 kB fail (EFBIG, with SIGXFSZ
    // ignored) after some fragments made it
    temp_dir d;
    std::vector<int> pushed;
    std::size_t frames = 0, lost = 0;
    std::string file, error;
    {
        rlimit old{};
        ::getrlimit(RLIMIT_FSIZE, &old);
        const auto old_handler = std::signal(SIGXFSZ, SIG_IGN);
        rlimit small = old;
        small.rlim_cur = 40000;
        ASSERT_EQ(::setrlimit(RLIMIT_FSIZE, &small), 0);
        io::video_writer w(d / "video", 256, 192, 25);
        // noise between the blocks, so that each second's fragment takes some kilobytes
        cv::Mat frame, noise(192, 256, CV_8UC3);
        for (int k = 0; k < 250; ++k) {
            cv::randu(noise, 0, 64);
            frame = numbered_frame(k) + noise;
            w.push(frame, -1);
            pushed.push_back(k);
        }
        w.close();
        ::setrlimit(RLIMIT_FSIZE, &old);
        std::signal(SIGXFSZ, old_handler);
        frames = w.frames(), lost = w.lost(), error = w.error(), file = w.path();
    }
    EXPECT_NE(error.find("writing the video"), std::string::npos) << error;
    EXPECT_EQ(file, d / "video.part.mp4");  // a failed output keeps its part name
    ASSERT_GT(frames, 0u);
    ASSERT_LT(frames, pushed.size());
    EXPECT_EQ(frames + lost, pushed.size());
    // the frames counted are the file's, from the first on
    const std::vector<int> decoded = decoded_numbers(file);
    EXPECT_EQ(decoded.size(), frames);
    EXPECT_EQ(decoded, std::vector<int>(pushed.begin(), pushed.begin() + static_cast<long>(decoded.size())));
}

TEST(VideoFrames, a_link_planted_at_the_part_name_is_refused_not_written_through) {
    temp_dir d;
    const std::string victim = d.file("victim.txt", "keep me\n");
    std::filesystem::create_symlink(victim, d / "video.part.mp4");
    EXPECT_THROW(io::video_writer(d / "video", 256, 192, 25), io::write_error);
    EXPECT_EQ(read_file(victim), "keep me\n");
}

}  // namespace neuroloop::test
