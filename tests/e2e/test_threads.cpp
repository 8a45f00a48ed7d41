// A closed loop with every thread the engine starts: brain partitions beside the world step, the
// GL thread rendering the cameras, the video encoder. Same scene and seed give the same files
// for 1 and 2 threads (the ThreadSanitizer build runs this too, and halts on a race).
#include <gtest/gtest.h>

#include "../test_util.hpp"

using namespace neuroloop::test;

TEST(threads, a_closed_loop_with_video_gives_the_same_outputs_for_1_and_2_threads) {
    temp_dir d;
    for (const char* threads : {"1", "2"}) {
        const auto r = run_neuroloop("run " + source("scenes/vnr_dog.yaml") + " --duration-s 1.5 --seed 5 --threads " + threads + " --out " + d / threads);
        ASSERT_EQ(r.status, 0) << r.output;
    }
    for (const char* file : {"spikes.csv", "events.csv", "traces.csv"}) {
        const std::string one = read_file(d / "1/" + file);
        EXPECT_GT(one.size(), 100u) << file;
        EXPECT_EQ(one, read_file(d / "2/" + file)) << file << " differs between 1 and 2 threads";
    }
}
