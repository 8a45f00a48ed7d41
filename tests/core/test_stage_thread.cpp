#include <gtest/gtest.h>

#include <chrono>
#include <stdexcept>
#include <thread>
#include <vector>

#include "neuroloop/core/stage_thread.hpp"

using namespace neuroloop::core;

// the job runs on the stage's own thread, the same one every time, and what it wrote is visible
// after finish(): a sum computed there over many hand-overs equals the one computed here
TEST(stage_thread, jobs_run_on_one_other_thread_and_their_results_are_visible_after_finish) {
    stage_thread stage;
    std::vector<std::thread::id> ran_on;
    long sum = 0;
    int k = 0;
    auto job = [&] {
        ran_on.push_back(std::this_thread::get_id());
        sum += k;
    };
    long expected = 0;
    for (k = 0; k < 2000; ++k) {
        stage.start(job);
        expected += k;
        stage.finish();
        ASSERT_EQ(sum, expected) << "after job " << k;
    }
    ASSERT_EQ(ran_on.size(), 2000u);
    for (const auto& id : ran_on) {
        EXPECT_EQ(id, ran_on.front());
        EXPECT_NE(id, std::this_thread::get_id());
    }
}

TEST(stage_thread, what_a_job_throws_is_rethrown_by_finish_and_the_thread_goes_on) {
    stage_thread stage;
    auto bad = [] { throw std::runtime_error("the world blew up"); };
    stage.start(bad);
    EXPECT_THROW(
        try { stage.finish(); } catch (const std::runtime_error& e) {
            EXPECT_STREQ(e.what(), "the world blew up");
            throw;
        },
        std::runtime_error);
    int ran = 0;
    auto good = [&] { ++ran; };
    stage.start(good);
    EXPECT_NO_THROW(stage.finish());
    EXPECT_EQ(ran, 1);
}

// started and never finished: the destructor waits for the job instead of leaving it running
TEST(stage_thread, destroying_a_stage_waits_for_its_job) {
    int ran = 0;
    {
        stage_thread stage;
        auto slow = [&] {
            std::this_thread::sleep_for(std::chrono::milliseconds(20));
            ++ran;
        };
        stage.start(slow);
    }
    EXPECT_EQ(ran, 1);
}
