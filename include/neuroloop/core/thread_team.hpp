#pragma once
// A fixed team of worker threads, started once, that meet at a barrier. Running a job costs one
// wake-up and one barrier; nothing is spawned or allocated per step. Idle workers block.
#include <atomic>
#include <cstddef>
#include <type_traits>
#include <thread>
#include <vector>

namespace neuroloop::core {

/// The cores this process may run on: its CPU affinity (what `taskset`, Slurm or `mpirun
/// --bind-to core` gave it), not every core of the machine, so that ranks bound to their share
/// of a node do not start a thread for each of its cores.
std::size_t usable_cores();

/// Sense-reversing barrier: spins briefly, then blocks (core/wait.hpp), so workers that share a
/// core with other threads give it up instead of spinning on it.
class spin_barrier {
public:
    explicit spin_barrier(std::size_t n) : n_(n) {}
    void arrive_and_wait();

private:
    const std::size_t n_;
    std::atomic<std::size_t> waiting_{0};
    std::atomic<unsigned> phase_{0};
};

class thread_team {
public:
    /// A team of `n` workers: the calling thread is worker 0, n−1 threads are started here.
    explicit thread_team(std::size_t n);
    ~thread_team();
    thread_team(const thread_team&) = delete;
    thread_team& operator=(const thread_team&) = delete;

    std::size_t size() const { return n_; }

    /// Runs job(worker) on every worker and returns when all have finished. The job must not
    /// throw; it may call sync() to meet the other workers mid-job. The job is passed by
    /// reference, not copied into a std::function, so running one allocates nothing.
    template <class Job>
    void run(Job&& job) {
        run_erased(&job, [](void* j, std::size_t w) { (*static_cast<std::remove_reference_t<Job>*>(j))(w); });
    }

    /// Barrier among all workers of the running job.
    void sync() { barrier_.arrive_and_wait(); }

private:
    using call_fn = void (*)(void*, std::size_t);
    void run_erased(void* job, call_fn call);
    void worker_main(std::size_t index);

    const std::size_t n_;
    spin_barrier barrier_;
    std::vector<std::thread> threads_;
    void* job_ = nullptr;
    call_fn call_ = nullptr;
    std::atomic<unsigned> generation_{0};
    std::atomic<std::size_t> done_{0};
    std::atomic<bool> stop_{false};
};

}  // namespace neuroloop::core
