// The step never allocates: every operator new is counted while the brain advances. Sanitizer
// builds replace the allocator themselves, so the count is taken in normal builds only.
#include <gtest/gtest.h>

#ifndef NEUROLOOP_SANITIZE_BUILD
#include <atomic>
#include <cstdlib>
#include <new>

#include "brain_fixture.hpp"
#include "test_network.hpp"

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
void operator delete(void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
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
#endif
