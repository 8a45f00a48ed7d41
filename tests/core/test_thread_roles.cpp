#include <gtest/gtest.h>

#include <sched.h>
#include <sys/resource.h>
#include <sys/syscall.h>
#include <sys/utsname.h>
#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <fstream>
#include <string>
#include <thread>

#include "neuroloop/core/stage_thread.hpp"
#include "neuroloop/core/thread_roles.hpp"

using namespace neuroloop::core;

namespace {
std::string comm_of(pid_t tid) {
    std::ifstream f("/proc/self/task/" + std::to_string(tid) + "/comm");
    std::string name;
    std::getline(f, name);
    return name;
}

// the kernel's own record of a thread's slice: sched_getattr, as `chrt -p` reads it
std::uint64_t slice_ns_of(pid_t tid) {
    struct {
        std::uint32_t size, policy;
        std::uint64_t flags;
        std::int32_t nice;
        std::uint32_t priority;
        std::uint64_t runtime, deadline, period;
        std::uint32_t util_min, util_max;
    } a{};
    if (syscall(SYS_sched_getattr, tid, &a, sizeof a, 0) != 0) return 0;
    return a.runtime;
}

bool kernel_at_least(int major, int minor) {
    utsname u{};
    uname(&u);
    int ma = 0, mi = 0;
    std::sscanf(u.release, "%d.%d", &ma, &mi);
    return ma > major || (ma == major && mi >= minor);
}
}  // namespace

TEST(thread_roles, a_named_thread_shows_its_name_to_the_kernel) {
    std::string seen;
    std::thread t([&] {
        name_this_thread("nl-test-name");
        seen = comm_of(static_cast<pid_t>(gettid()));
    });
    t.join();
    EXPECT_EQ(seen, "nl-test-name");
}

TEST(thread_roles, a_background_thread_is_niced_and_keeps_the_default_policy) {
    int nice = 0, policy = -1;
    std::thread t([&] {
        run_this_thread_in_background();
        nice = getpriority(PRIO_PROCESS, static_cast<id_t>(gettid()));
        policy = sched_getscheduler(0);
    });
    t.join();
    EXPECT_EQ(nice, 10);
    EXPECT_EQ(policy, SCHED_OTHER);  // not SCHED_IDLE, which another busy process could starve
}

// the brain's stage thread asks for short slices, so that woken it preempts background work
TEST(thread_roles, the_stage_thread_runs_with_short_slices_where_the_kernel_grants_them) {
    if (!kernel_at_least(6, 12)) GTEST_SKIP() << "custom slices for SCHED_OTHER came with Linux 6.12";
    stage_thread stage;
    pid_t tid = 0;
    int nice = -1;
    auto job = [&] {
        tid = static_cast<pid_t>(gettid());
        nice = getpriority(PRIO_PROCESS, static_cast<id_t>(tid));
    };
    stage.start(job);
    stage.finish();
    EXPECT_NE(tid, static_cast<pid_t>(gettid()));
    EXPECT_EQ(comm_of(tid), "nl-stage");
    EXPECT_EQ(slice_ns_of(tid), 100'000u);
    EXPECT_EQ(nice, 0);  // prompt, not raised above the loop's own thread
}
