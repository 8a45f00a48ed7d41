#pragma once
// Where the brain advances while the world steps: on the loop's own thread, before the world, or
// on a thread of its own beside it. Beside wins when the brain's work outweighs handing it over
// (a wake-up, tens of µs when the renderers and encoder hold the cores, and the wait for it); a
// brain of a few hundred neurons is faster inline. Which is faster is measured, not guessed:
// every probe period the loop tries a window of steps each way and keeps the cheaper, comparing
// only what the brain cost the loop's thread (its time inline; handing over and waiting for it
// beside), not the world's time, whose contacts vary from window to window more than that. The
// conditions change over a run (the filmed frames start, a robot falls into contact), so it
// probes again every 1024 steps. The results do not depend on it: the brain's partitions are
// the same either way.
#include <cstdint>

namespace neuroloop::loop {

class brain_placement {
public:
    static constexpr std::uint64_t window = 64, probe_period = 1024;  ///< in loop steps

    /// Whether step k advances the brain beside the world.
    bool beside(std::uint64_t k) const {
        const std::uint64_t phase = k % probe_period;
        if (phase < window) return false;
        if (phase < 2 * window) return true;
        return beside_;
    }
    /// The wall time step k's brain took the loop's thread: advancing it, or starting and
    /// waiting for it.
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
