#pragma once
// Pieces of the DVS emulator that do not touch pixels: Poisson counts, sorting a frame's events
// by time without allocating, and the sliding window of event counts behind α_L and α_R.
#include <cstdint>
#include <span>
#include <vector>

#include "neuroloop/core/rng.hpp"
#include "neuroloop/core/ticks.hpp"
#include "neuroloop/sense/dvs_emulator.hpp"

namespace neuroloop::sense::detail {

/// A Poisson(λ) count by Knuth's product of uniforms, taken in pieces of λ ≤ 16 so that e^−λ
/// stays far from underflow; O(λ) draws, no more than the events themselves cost.
std::uint64_t poisson(core::rng_stream& rng, double lambda);

/// Sorts events stably by time, all of them within [t0, t0 + span]: a counting sort on at most
/// 65 536 time buckets, then an insertion pass that only has work when buckets are wider than
/// 1 µs. The buffers grow to the largest frame seen and are then reused.
class event_sorter {
public:
    void sort(std::span<dvs_event> events, core::tick t0, core::tick span);

private:
    std::vector<std::uint32_t> start_;
    std::vector<dvs_event> tmp_;
};

/// Left/right event counts and the sum of event columns of the frames within a window, in a ring
/// of fixed capacity.
class ratio_window {
public:
    ratio_window(core::tick window_us, int capacity, int width);
    /// Adds a frame at t with its counts and forgets the frames the window has left behind.
    void add(core::tick t, std::uint64_t n_left, std::uint64_t n_right, std::uint64_t sum_x, std::uint64_t sum_x2);
    dvs_ratios ratios() const;
    void clear();

private:
    struct frame {
        core::tick t;
        std::uint64_t n_left, n_right, sum_x, sum_x2;
    };
    void drop_oldest();
    core::tick window_us_;
    int width_;
    std::vector<frame> ring_;
    std::size_t head_ = 0, size_ = 0;
    std::uint64_t n_left_ = 0, n_right_ = 0, sum_x_ = 0, sum_x2_ = 0;
};

}  // namespace neuroloop::sense::detail
