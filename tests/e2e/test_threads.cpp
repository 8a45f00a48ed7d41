// Every seed scene, filmed, with every thread the engine starts: brain partitions, the world's
// physics thread, the GL thread rendering the cameras while the world moves, the video encoder.
// Same scene and seed give the same files for 1, 2 and 3 threads (the ThreadSanitizer build runs
// this too, and halts on a race).
#include <gtest/gtest.h>

#include "../test_util.hpp"

using namespace neuroloop::test;

namespace {
void expect_same_outputs_for_1_2_and_3_threads(const std::string& scene, const std::string& duration_s) {
    temp_dir d;
    for (const char* threads : {"1", "2", "3"}) {
        const auto r = run_neuroloop("run " + source("scenes/" + scene + ".yaml") + " --duration-s " + duration_s + " --seed 5 --threads " + threads +
                                     " --out " + d / threads);
        ASSERT_EQ(r.status, 0) << r.output;
    }
    for (const char* file : {"spikes.csv", "events.csv", "traces.csv"}) {
        const std::string one = read_file(d / "1/" + file);
        EXPECT_GT(one.size(), 100u) << file;
        for (const char* threads : {"2", "3"})
            EXPECT_EQ(one, read_file(d / (std::string(threads) + "/") + file)) << scene << ": " << file << " differs between 1 and " << threads << " threads";
    }
}
}  // namespace

TEST(threads, vnr_dog_gives_the_same_outputs_for_1_2_and_3_threads) { expect_same_outputs_for_1_2_and_3_threads("vnr_dog", "1.5"); }
TEST(threads, dog_motions_gives_the_same_outputs_for_1_2_and_3_threads) { expect_same_outputs_for_1_2_and_3_threads("dog_motions", "1.5"); }
TEST(threads, snake_pursuit_gives_the_same_outputs_for_1_2_and_3_threads) { expect_same_outputs_for_1_2_and_3_threads("snake_pursuit", "1"); }
TEST(threads, snake_headturn_gives_the_same_outputs_for_1_2_and_3_threads) { expect_same_outputs_for_1_2_and_3_threads("snake_headturn", "1"); }
TEST(threads, snake_slither_gives_the_same_outputs_for_1_2_and_3_threads) { expect_same_outputs_for_1_2_and_3_threads("snake_slither", "1"); }
TEST(threads, snake_pole_gives_the_same_outputs_for_1_2_and_3_threads) { expect_same_outputs_for_1_2_and_3_threads("snake_pole", "1"); }
