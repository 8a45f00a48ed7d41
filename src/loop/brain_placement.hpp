#pragma once
// Where the brain advances while the world steps: on the loop's own thread, before the world, or
// on a thread of its own beside it. Beside it wins when the brain's work outweighs waking a
// thread (tens to hundreds of µs when the renderer and encoder hold the cores); a brain of a few
// hundred neurons is faster inline. Which is faster is measured, not guessed: every probe period
// the loop times a window of steps each way and keeps the faster. The results do not depend on
// it: the brain's partitions are the same either way.
#include <cstdint>

namespace neuroloop::loop {

class brain_placement {
public:
    static constexpr std::uint64_t window = 256, probe_period = 8192;  ///< in loop steps

    /// Whether step k advances the brain beside the world.
    bool beside(std::uint64_t k) const {
        const std::uint64_t phase = k % probe_period;
        if (phase < window) return false;
        if (phase < 2 * window) return true;
        return beside_;
    }
    /// The wall time that step k's brain and world took together.
    void note(std::uint64_t k, double seconds) {
        const std::uint64_t phase = k % probe_period;
        if (phase < window) inline_s_ += seconds;
        else if (phase < 2 * window) beside_s_ += seconds;
        if (phase + 1 != 2 * window) return;
        beside_ = beside_s_ < inline_s_;
        inline_s_ = beside_s_ = 0;
    }

private:
    bool beside_ = false;
    double inline_s_ = 0, beside_s_ = 0;
};

}  // namespace neuroloop::loop
