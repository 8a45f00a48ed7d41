#pragma once
// Waiting for another thread: spin briefly, then block in the kernel (std::atomic::wait, a futex).
// Spinning alone wins only while every thread has a core of its own; here the cores are shared
// with the physics thread, llvmpipe and the video encoder, and a spinning waiter takes the core
// from the very thread it waits for.
#include <atomic>

namespace neuroloop::core {

/// Spin-wait hint: the waiting thread yields the core's execution units to a sibling hardware
/// thread instead of competing with it.
inline void cpu_relax() {
#if defined(__x86_64__) || defined(__i386__)
    __builtin_ia32_pause();
#endif
}

/// About 10–40 µs of spinning: longer than a wake-up through the kernel costs, shorter than a
/// time slice taken from the thread being waited for.
inline constexpr int spins_before_blocking = 256;

/// Returns once `a` no longer holds `old`, spinning `spins` times before blocking: a thread
/// waiting for a result about to come spins; a thread waiting idle for its next job blocks at
/// once, leaving the core to the threads that are working. The writer must call notify_all()
/// (or notify_one()) after changing it; both cost no system call while nobody is blocked.
template <class T>
T wait_while_equal(const std::atomic<T>& a, T old, int spins = spins_before_blocking) {
    for (int k = 0; k < spins; ++k) {
        const T now = a.load(std::memory_order_acquire);
        if (now != old) return now;
        cpu_relax();
    }
    for (;;) {
        a.wait(old, std::memory_order_acquire);
        const T now = a.load(std::memory_order_acquire);
        if (now != old) return now;
    }
}

}  // namespace neuroloop::core
