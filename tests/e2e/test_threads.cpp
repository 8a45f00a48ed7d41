// Every seed scene, filmed, with every thread the engine starts: brain partitions, the world's
// physics thread, the GL thread rendering the cameras while the world moves, the video encoder.
// Same scene and seed give the same files for 1, 2 and 3 threads (the ThreadSanitizer build runs
// this too, and halts on a race). The trials are run through the library, as the CLI clamps
// --threads to the machine's hardware threads.
#include <gtest/gtest.h>

#include "../test_util.hpp"
#include "neuroloop/loop/trial.hpp"

using namespace neuroloop::test;

namespace {
void expect_same_outputs_for_1_2_and_3_threads(const std::string& scene, double duration_s) {
    temp_dir d;
    const auto spec = neuroloop::scenario::read_scenario(source("scenes/" + scene + ".yaml"));
    for (const std::size_t threads : {1u, 2u, 3u}) {
        neuroloop::loop::run_options o;
        o.out_dir = d / std::to_string(threads);
        o.duration_s = duration_s;
        o.seed = 5;
        o.threads = threads;
        ASSERT_EQ(neuroloop::loop::trial(spec, o).run().exit_code, 0);
    }
    // traces hold every joint angle and signal; a scene without a spiking brain has a header only
    EXPECT_GT(read_file(d / "1/traces.csv").size(), 10000u);
    for (const char* file : {"spikes.csv", "events.csv", "traces.csv"}) {
        const std::string one = read_file(d / "1/" + file);
        for (const char* threads : {"2", "3"})
            EXPECT_EQ(one, read_file(d / (std::string(threads) + "/") + file)) << scene << ": " << file << " differs between 1 and " << threads << " threads";
    }
}
}  // namespace

TEST(threads, vnr_dog_gives_the_same_outputs_for_1_2_and_3_threads) { expect_same_outputs_for_1_2_and_3_threads("vnr_dog", 1.5); }
TEST(threads, dog_motions_gives_the_same_outputs_for_1_2_and_3_threads) { expect_same_outputs_for_1_2_and_3_threads("dog_motions", 1.5); }
TEST(threads, snake_pursuit_gives_the_same_outputs_for_1_2_and_3_threads) { expect_same_outputs_for_1_2_and_3_threads("snake_pursuit", 1); }
TEST(threads, snake_headturn_gives_the_same_outputs_for_1_2_and_3_threads) { expect_same_outputs_for_1_2_and_3_threads("snake_headturn", 1); }
TEST(threads, snake_slither_gives_the_same_outputs_for_1_2_and_3_threads) { expect_same_outputs_for_1_2_and_3_threads("snake_slither", 1); }
TEST(threads, snake_pole_gives_the_same_outputs_for_1_2_and_3_threads) { expect_same_outputs_for_1_2_and_3_threads("snake_pole", 1); }
