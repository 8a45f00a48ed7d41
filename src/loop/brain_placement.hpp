#pragma once
// Where the brain advances while the world steps: on the loop's own thread, before the world, or
// on a thread of its own beside it. Beside wins when the brain's work outweighs handing it over
// (a wake-up, tens of µs when the renderers and encoder hold the cores, and the wait for it); a
// brain of a few hundred neurons is faster inline. Which is faster is measured, not guessed:
// every probe period the loop tries a window of steps each way and keeps the cheaper, comparing
// only what the brain cost the loop's thread (its time inline; handing over and waiting for it
// beside), not the world's time, whose contacts vary from window to window more than that. The
// conditions change over a run (the filmed frames start, a robot falls into contact), so it
// probes again every 1024 steps. Steps that start while the sensors' renderer is still drawing
// are placed apart from the others: it holds the other core then (a 160x160 frame with its Gabor
// filtering, 2 ms: ten of vnr_dog's steps), so the brain beside waits for it there, while on the
// steps between it has that core to itself. The results do not depend on any of it: the brain's
// partitions are the same either way.
#include <cstdint>

namespace neuroloop::loop {

class brain_placement {
public:
    static constexpr std::uint64_t window = 64, probe_period = 1024;  ///< in steps of one kind

    /// Whether this step advances the brain beside the world; `drawing`: the sensors' renderer
    /// is still drawing as it starts.
    bool beside(bool drawing) const { return kinds_[drawing].beside(); }
    /// The wall time this step's brain took the loop's thread: advancing it, or starting and
    /// waiting for it.
    void note(bool drawing, double seconds) { kinds_[drawing].note(seconds); }

private:
    /// The placement of one kind of step, probed over the steps of that kind.
    struct placement {
        std::uint64_t steps = 0;
        bool beside_ = false;
        double inline_s = 0, beside_s = 0;

        bool beside() const {
            const std::uint64_t phase = steps % probe_period;
            if (phase < window) return false;
            if (phase < 2 * window) return true;
            return beside_;
        }
        void note(double seconds) {
            const std::uint64_t phase = steps++ % probe_period;
            if (phase < window) inline_s += seconds;
            else if (phase < 2 * window) beside_s += seconds;
            if (phase + 1 != 2 * window) return;
            beside_ = beside_s < inline_s;
            inline_s = beside_s = 0;
        }
    };
    placement kinds_[2];
};

}  // namespace neuroloop::loop
