#include "neuroloop/core/thread_roles.hpp"

#include <pthread.h>
#include <sched.h>
#include <sys/resource.h>
#include <sys/syscall.h>
#include <unistd.h>

#include <atomic>
#include <cstdint>

namespace neuroloop::core {

namespace {
// the kernel's struct sched_attr (include/uapi/linux/sched/types.h), which glibc does not declare
// beside <sched.h> without clashing with it
struct sched_attributes {
    std::uint32_t size = sizeof(sched_attributes), policy = SCHED_OTHER;
    std::uint64_t flags = 0;
    std::int32_t nice = 0;
    std::uint32_t priority = 0;
    std::uint64_t runtime_ns = 0, deadline_ns = 0, period_ns = 0;
    std::uint32_t util_min = 0, util_max = 0;
};
constexpr std::uint64_t prompt_slice_ns = 100'000;  // the shortest slice the kernel grants
constexpr std::uint64_t reset_on_fork = 0x01;  // SCHED_FLAG_RESET_ON_FORK: threads it starts get SCHED_OTHER
std::atomic<promptness> last_promptness{promptness::plain};
}  // namespace

void name_this_thread(const char* name) { (void)pthread_setname_np(pthread_self(), name); }

void run_this_thread_in_background() {
    // Linux gives each thread its own nice value
    (void)setpriority(PRIO_PROCESS, static_cast<id_t>(gettid()), 10);
}

promptness run_this_thread_with_short_slices() {
    sched_attributes a;
    a.nice = getpriority(PRIO_PROCESS, static_cast<id_t>(gettid()));
    a.runtime_ns = prompt_slice_ns;
    return syscall(SYS_sched_setattr, 0, &a, 0) == 0 ? promptness::short_slice : promptness::plain;
}

promptness run_this_thread_promptly() {
    sched_attributes a;
    a.policy = SCHED_FIFO;
    a.priority = 1;
    a.flags = reset_on_fork;
    const promptness got = syscall(SYS_sched_setattr, 0, &a, 0) == 0 ? promptness::realtime : run_this_thread_with_short_slices();
    last_promptness.store(got, std::memory_order_relaxed);
    return got;
}

void run_this_thread_plainly() {
    sched_attributes a;
    (void)syscall(SYS_sched_setattr, 0, &a, 0);
}

const char* prompt_threads_scheduling() {
    switch (last_promptness.load(std::memory_order_relaxed)) {
        case promptness::realtime: return "SCHED_FIFO 1";
        case promptness::short_slice: return "SCHED_OTHER, 0.1 ms slices (Linux 6.12+)";
        case promptness::plain: break;
    }
    return "SCHED_OTHER";
}

}  // namespace neuroloop::core
