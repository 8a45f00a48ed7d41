// The step never allocates: every operator new is counted while the brain advances and while a
// whole trial runs. Sanitizer builds replace the allocator themselves, so this runs in normal builds.
#include <gtest/gtest.h>

#ifndef NEUROLOOP_SANITIZE_BUILD
#include <atomic>
#include <cstdlib>
#include <new>

#include "../brain/brain_fixture.hpp"
#include "neuroloop/loop/trial.hpp"
#include "../brain/test_network.hpp"

using neuroloop::test::brain_run;

namespace {
std::atomic<bool> counting{false};
std::atomic<long> allocations{0};
}  // namespace

void* operator new(std::size_t n) {
    if (counting.load(std::memory_order_relaxed)) allocations.fetch_add(1, std::memory_order_relaxed);
    if (void* p = std::malloc(n ? n : 1)) return p;
    throw std::bad_alloc();
}
void* operator new[](std::size_t n) { return operator new(n); }
void operator delete(void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }
void* operator new(std::size_t n, std::align_val_t a) {
    if (counting.load(std::memory_order_relaxed)) allocations.fetch_add(1, std::memory_order_relaxed);
    const std::size_t al = static_cast<std::size_t>(a);
    if (void* p = std::aligned_alloc(al, (n + al - 1) / al * al)) return p;
    throw std::bad_alloc();
}
void operator delete(void* p, std::align_val_t) noexcept { std::free(p); }
void operator delete(void* p, std::size_t, std::align_val_t) noexcept { std::free(p); }

TEST(allocation, the_brain_step_allocates_nothing) {
    auto m = brain_run::build(neuroloop::test::network, 1);
    neuroloop::core::thread_team team(2);
    neuroloop::brain::brain_state s(m, 2, 10);
    neuroloop::brain::advance(m, s, team, 10);  // warm-up
    allocations = 0;
    counting = true;
    for (int k = 0; k < 100; ++k) neuroloop::brain::advance(m, s, team, 10);
    counting = false;
    EXPECT_EQ(allocations.load(), 0);
    std::uint64_t events = 0;
    for (const auto& p : s.partitions) events += p.events;
    EXPECT_GT(events, 0u);
}

// The whole loop step — brain, world, transfer functions, recording — allocates nothing: a
// trial twice as long makes no more allocations, up to a few for output of different length.
TEST(allocation, the_loop_step_allocates_nothing) {
    using neuroloop::loop::trial;
    const auto spec = neuroloop::scenario::read_scenario(neuroloop::test::source("scenes/closed_loop_demo.yaml"));
    neuroloop::test::temp_dir d;
    long counted[3];
    for (int k = 0; k < 3; ++k) {  // the first run warms up one-time initialisation
        neuroloop::loop::run_options o;
        o.out_dir = d / std::string(1, static_cast<char>('a' + k));
        o.duration_s = k < 2 ? 0.5 : 1.0;  // 500, 500 and 1000 loop steps
        o.threads = 2;
        allocations = 0;
        counting = true;
        EXPECT_EQ(trial(spec, o).run().exit_code, 0);
        counting = false;
        counted[k] = allocations.load();
    }
    EXPECT_GT(counted[1], 0);  // the counter sees the trial's set-up
    EXPECT_LE(counted[2] - counted[1], 20) << "500 more steps allocated " << counted[2] - counted[1] << " times";
}
#endif
