#pragma once
// What the kernel is told about each of a trial's threads. On two shared cores the step's
// critical path (the world on the loop's thread) and the threads it waits for must not sit
// behind work that can wait in a queue; these are hints, and where the kernel cannot take one the
// thread keeps its defaults.

namespace neuroloop::core {

/// Names the calling thread as `top -H`, `perf` and /proc show it (at most 15 characters).
void name_this_thread(const char* name);

/// Lowers the calling thread's priority (nice +10): for threads whose work waits in a queue (the
/// video encoder, the renderer of frames only filmed), so that on shared cores the threads a step
/// waits for get the core first. Not SCHED_IDLE: beside another busy process that would starve
/// the encoder and, through its full queue, the loop.
void run_this_thread_in_background();

/// How a thread the step waits for is scheduled, as far as this process is allowed.
enum class promptness {
    realtime,     ///< SCHED_FIFO at the lowest real-time priority
    short_slice,  ///< SCHED_OTHER with a 0.1 ms slice (Linux 6.12+)
    plain,        ///< the kernel's defaults
};

/// For the sensors' renderer, whose frames a step waits for a few steps after handing them over:
/// woken, it must get a core within microseconds, not after a busy thread's slice, which is
/// longer than the few loop steps a sensor frame has before it is due. SCHED_FIFO where
/// permitted (root, CAP_SYS_NICE or an rtprio limit): measured on Linux 6.18, a woken
/// SCHED_OTHER thread, even with the shortest slice, waited 0.8–2.4 ms for a core one time in
/// ten, behind the filmed renderer or the encoder whatever their nice value. The thread blocks
/// between jobs, the kernel throttles real-time threads to 95 % of a core, and threads it starts
/// (Mesa's) do not inherit the policy. Elsewhere: short slices (run_this_thread_with_short_slices).
/// Returns what the thread got.
promptness run_this_thread_promptly();

/// Short time slices (0.1 ms; under EEVDF, Linux 6.12+, a shorter slice is an earlier deadline,
/// so the thread preempts background work when woken; older kernels ignore it): for the brain's
/// stage thread. Not SCHED_FIFO: a woken real-time thread goes back to the core it last ran on
/// and preempts whatever runs there, often the loop's own thread, so a hand-over every step
/// cost more than the brain itself (vnr_dog unfilmed: 0.077 s of hand-overs for a 0.033 s brain).
promptness run_this_thread_with_short_slices();

/// Back to the kernel's defaults (SCHED_OTHER, nice 0): for a thread run promptly only for a while.
void run_this_thread_plainly();

/// What the last call of run_this_thread_promptly got, in words, for the bench.
const char* prompt_threads_scheduling();

}  // namespace neuroloop::core
