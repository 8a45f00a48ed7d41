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

namespace {
struct attributes {
    std::uint32_t size, policy;
    std::uint64_t flags;
    std::int32_t nice;
    std::uint32_t priority;
    std::uint64_t runtime, deadline, period;
    std::uint32_t util_min, util_max;
};
// the kernel's own record of a thread's scheduling: sched_getattr, as `chrt -p` reads it
attributes attributes_of(pid_t tid) {
    attributes a{};
    if (syscall(SYS_sched_getattr, tid, &a, sizeof a, 0) != 0) ADD_FAILURE() << "sched_getattr failed";
    return a;
}
}  // namespace

// what this process may do decides whether a thread can run real-time (root without
// CAP_SYS_NICE, in a container, may not): asked on a thread of the test's own
bool realtime_permitted() {
    bool permitted = false;
    std::thread([&] {
        sched_param p{};
        p.sched_priority = 1;
        permitted = sched_setscheduler(0, SCHED_FIFO, &p) == 0;
    }).join();
    return permitted;
}

// the sensors' renderer runs promptly: real-time where permitted, else with short slices
TEST(thread_roles, a_prompt_thread_runs_realtime_where_permitted_and_its_children_do_not) {
    pid_t tid = 0;
    int child_policy = -1;
    promptness got{};
    std::thread([&] {
        got = run_this_thread_promptly();
        tid = static_cast<pid_t>(gettid());
        // a thread it starts (Mesa starts some in a renderer) must not inherit real-time priority
        std::thread([&] { child_policy = sched_getscheduler(0); }).join();
        const attributes a = attributes_of(tid);
        if (realtime_permitted()) {
            EXPECT_EQ(got, promptness::realtime);
            EXPECT_EQ(a.policy, static_cast<std::uint32_t>(SCHED_FIFO));
            EXPECT_EQ(a.priority, 1u);  // the lowest: never above a user's own real-time threads
            EXPECT_EQ(std::string(prompt_threads_scheduling()), "SCHED_FIFO 1");
        } else {
            EXPECT_EQ(got, promptness::short_slice);
            EXPECT_EQ(a.policy, static_cast<std::uint32_t>(SCHED_OTHER));
            EXPECT_NE(std::string(prompt_threads_scheduling()).find("0.1 ms"), std::string::npos);
        }
    }).join();
    EXPECT_EQ(child_policy, SCHED_OTHER);
}

// the brain's stage thread asks for short slices only: woken real-time it would preempt the
// loop's own thread on the core it last ran on
TEST(thread_roles, the_stage_thread_runs_with_short_slices_and_not_realtime) {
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
    const attributes a = attributes_of(tid);
    EXPECT_EQ(a.policy, static_cast<std::uint32_t>(SCHED_OTHER));
    EXPECT_EQ(nice, 0);  // prompt, not raised above the loop's own thread
    if (kernel_at_least(6, 12)) EXPECT_EQ(a.runtime, 100'000u);
}
