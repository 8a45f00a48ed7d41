#include "neuroloop/core/thread_team.hpp"

#include <sched.h>

#include "neuroloop/core/thread_roles.hpp"
#include "neuroloop/core/wait.hpp"

namespace neuroloop::core {

std::size_t usable_cores() {
    cpu_set_t set;
    CPU_ZERO(&set);
    if (sched_getaffinity(0, sizeof set, &set) == 0 && CPU_COUNT(&set) > 0) return static_cast<std::size_t>(CPU_COUNT(&set));
    return std::max(1u, std::thread::hardware_concurrency());
}

void spin_barrier::arrive_and_wait() {
    const unsigned phase = phase_.load(std::memory_order_acquire);
    if (waiting_.fetch_add(1, std::memory_order_acq_rel) + 1 == n_) {
        waiting_.store(0, std::memory_order_relaxed);
        phase_.store(phase + 1, std::memory_order_release);
        phase_.notify_all();
        return;
    }
    wait_while_equal(phase_, phase);
}

thread_team::thread_team(std::size_t n) : n_(n == 0 ? 1 : n), barrier_(n_) {
    threads_.reserve(n_ - 1);
    for (std::size_t i = 1; i < n_; ++i) threads_.emplace_back([this, i] {
        name_this_thread("nl-team");
        worker_main(i);
    });
}

thread_team::~thread_team() {
    stop_.store(true, std::memory_order_release);
    generation_.fetch_add(1, std::memory_order_acq_rel);
    generation_.notify_all();
    for (auto& t : threads_) t.join();
}

void thread_team::run_erased(void* job, call_fn call) {
    if (n_ == 1) {
        call(job, 0);
        return;
    }
    job_ = job;
    call_ = call;
    done_.store(0, std::memory_order_relaxed);
    generation_.fetch_add(1, std::memory_order_acq_rel);
    generation_.notify_all();
    call(job, 0);
    for (std::size_t done = done_.load(std::memory_order_acquire); done != n_ - 1;) done = wait_while_equal(done_, done);
    job_ = nullptr;
}

void thread_team::worker_main(std::size_t index) {
    unsigned seen = 0;
    for (;;) {
        seen = wait_while_equal(generation_, seen);
        if (stop_.load(std::memory_order_acquire)) return;
        call_(job_, index);
        done_.fetch_add(1, std::memory_order_acq_rel);
        done_.notify_one();
    }
}

}  // namespace neuroloop::core
