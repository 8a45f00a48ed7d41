#include <gtest/gtest.h>

#include <atomic>
#include <vector>

#include "neuroloop/core/thread_team.hpp"

using namespace neuroloop::core;

// every worker writes its slot in phase k, then after the barrier reads all slots of phase k:
// a broken barrier lets a reader see a slot still holding phase k-1
TEST(thread_team, barrier_separates_phases) {
    for (std::size_t n : {1u, 2u, 3u, 4u}) {
        thread_team team(n);
        std::vector<std::atomic<int>> slot(n);
        std::atomic<int> errors{0};
        const int phases = 2000;
        team.run([&](std::size_t w) {
            for (int k = 1; k <= phases; ++k) {
                slot[w].store(k, std::memory_order_relaxed);
                team.sync();
                for (std::size_t j = 0; j < n; ++j)
                    if (slot[j].load(std::memory_order_relaxed) < k) ++errors;
                team.sync();
            }
        });
        EXPECT_EQ(errors.load(), 0) << n << " workers";
    }
}

TEST(thread_team, run_returns_after_every_worker_finished) {
    thread_team team(3);
    for (int rep = 0; rep < 500; ++rep) {
        std::atomic<int> done{0};
        team.run([&](std::size_t) { done.fetch_add(1); });
        ASSERT_EQ(done.load(), 3);
    }
}
