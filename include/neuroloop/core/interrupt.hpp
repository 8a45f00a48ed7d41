#pragma once
// The signal that asked the process to stop (SIGINT or SIGTERM), set by the command line's
// handler and polled where work can last long: the brain build's connection loops, `check`'s
// loop over scenes, the trial's step loop (through run_options::interrupt).
#include <atomic>
#include <stdexcept>

namespace neuroloop::core {

/// 0 while no stop was asked for, else the signal's number.
std::atomic<int>& pending_signal();

/// Thrown by long builds when a stop was asked for; the command line exits 130 or 143.
class interrupted_error : public std::runtime_error {
public:
    interrupted_error() : std::runtime_error("interrupted") {}
};

/// A cheap check for loops: throws interrupted_error once a stop was asked for.
inline void throw_if_interrupted() {
    if (pending_signal().load(std::memory_order_relaxed) != 0) throw interrupted_error();
}

}  // namespace neuroloop::core
