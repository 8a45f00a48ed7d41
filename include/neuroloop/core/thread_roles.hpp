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

/// Asks for short time slices (0.1 ms; Linux 6.12+ schedules by earliest eligible deadline, and
/// a shorter slice is an earlier deadline): for threads the step waits for soon after handing
/// them work (the sensors' renderer, the brain's stage thread). Woken, such a thread preempts a
/// background thread at once instead of waiting out that thread's slice, about 1.5 ms, which is
/// longer than the few loop steps a sensor frame has before it is due.
void run_this_thread_promptly();

}  // namespace neuroloop::core
