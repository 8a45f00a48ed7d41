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

/// How the threads a step waits for are scheduled, as far as this process is allowed.
enum class promptness {
    realtime,     ///< SCHED_FIFO at the lowest real-time priority
    short_slice,  ///< SCHED_OTHER with a 0.1 ms slice (Linux 6.12+)
    plain,        ///< the kernel's defaults
};

/// For threads the step waits for soon after handing them work (the sensors' renderer, the
/// brain's stage thread): woken, they must get a core within microseconds, not after a busy
/// thread's slice, which is longer than the few loop steps a sensor frame has before it is due.
/// SCHED_FIFO where permitted (root, CAP_SYS_NICE or an rtprio limit): measured on Linux 6.18,
/// a woken SCHED_OTHER thread, even with the shortest slice, waited 0.8–2.4 ms for a core one
/// time in ten, behind the filmed renderer or the encoder whatever their nice value. The threads
/// block between jobs, the kernel throttles real-time threads to 95 % of a core, and threads
/// they start (Mesa's) do not inherit the policy. Elsewhere: short time slices (0.1 ms, an
/// earlier deadline under EEVDF). Returns what the thread got.
promptness run_this_thread_promptly();

/// What the last call of run_this_thread_promptly got, in words, for the bench and summary.json.
const char* prompt_threads_scheduling();

}  // namespace neuroloop::core
