#include "neuroloop/core/thread_team.hpp"

namespace neuroloop::core {

namespace {
// a spin-wait hint: a waiting thread yields the core's execution units to a sibling hardware
// thread instead of competing with it (measured: without it, two workers on this machine run
// slower than one)
inline void cpu_relax() {
#if defined(__x86_64__) || defined(__i386__)
    __builtin_ia32_pause();
#endif
}

// spin briefly, then give the core away: cheap when threads <= cores, still correct otherwise
template <class Done>
void wait_until(Done done) {
    for (int spins = 0; !done(); ++spins) {
        cpu_relax();
        if (spins > 2000) std::this_thread::yield();
    }
}
}  // namespace

void spin_barrier::arrive_and_wait() {
    const unsigned phase = phase_.load(std::memory_order_acquire);
    if (waiting_.fetch_add(1, std::memory_order_acq_rel) + 1 == n_) {
        waiting_.store(0, std::memory_order_relaxed);
        phase_.store(phase + 1, std::memory_order_release);
        return;
    }
    wait_until([&] { return phase_.load(std::memory_order_acquire) != phase; });
}

thread_team::thread_team(std::size_t n) : n_(n == 0 ? 1 : n), barrier_(n_) {
    threads_.reserve(n_ - 1);
    for (std::size_t i = 1; i < n_; ++i) threads_.emplace_back([this, i] { worker_main(i); });
}

thread_team::~thread_team() {
    stop_.store(true, std::memory_order_release);
    generation_.fetch_add(1, std::memory_order_acq_rel);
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
    call(job, 0);
    wait_until([&] { return done_.load(std::memory_order_acquire) == n_ - 1; });
    job_ = nullptr;
}

void thread_team::worker_main(std::size_t index) {
    unsigned seen = 0;
    for (;;) {
        wait_until([&] { return generation_.load(std::memory_order_acquire) != seen; });
        seen = generation_.load(std::memory_order_acquire);
        if (stop_.load(std::memory_order_acquire)) return;
        call_(job_, index);
        done_.fetch_add(1, std::memory_order_acq_rel);
    }
}

}  // namespace neuroloop::core
