#pragma once
// How far a paced run's loop steps end behind the wall clock: each step's lag (0 when it ended
// in time and waited) in bins of 0.05 ms up to 100 ms and one bin beyond, so that a run of any
// length keeps its distribution in fixed memory and the step never allocates. Percentiles are
// read off the bins: exact to a bin's width, and the maximum exactly.
#include <array>
#include <cstdint>

namespace neuroloop::loop {

class realtime_lag {
public:
    static constexpr double bin_ms = 0.05;
    static constexpr std::size_t bins = 2000;  ///< the last one holds every lag of 100 ms or more
    /// The bound a paced step keeps to: beyond it the run is behind, says so once, and films less.
    static constexpr double bound_ms = 5;

    void add(double lag_ms);
    std::uint64_t steps() const { return steps_; }
    double max_ms() const { return max_ms_; }
    /// The lag that a fraction q (0..1) of the steps stayed at or under: the upper edge of its bin.
    double quantile_ms(double q) const;
    /// Steps whose lag reached `ms` (a multiple of bin_ms; from 100 ms on, those of 100 ms or more).
    std::uint64_t over(double ms) const;

private:
    std::array<std::uint32_t, bins> count_{};
    std::uint64_t steps_ = 0;
    double max_ms_ = 0;
};

}  // namespace neuroloop::loop
