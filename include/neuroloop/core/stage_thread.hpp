#pragma once
// One thread of its own for one stage of the step (the brain, beside the world's physics),
// started once: start() hands it a job and returns at once, finish() waits for it. Handing over
// costs a store and a wake-up; nothing is allocated or copied, and the idle thread blocks.
#include <atomic>
#include <exception>
#include <thread>
#include <type_traits>
#include <utility>

namespace neuroloop::core {

class stage_thread {
public:
    stage_thread();
    ~stage_thread();
    stage_thread(const stage_thread&) = delete;
    stage_thread& operator=(const stage_thread&) = delete;

    /// Starts job() on the stage's thread. The job is kept by reference: it must outlive finish().
    template <class Job>
    void start(Job& job) {
        start_erased(&job, [](void* j) { (*static_cast<Job*>(j))(); });
    }
    /// Waits for the job started last; rethrows what it threw.
    void finish();

private:
    using call_fn = void (*)(void*);
    void start_erased(void* job, call_fn call);
    void main();

    enum : unsigned { idle, posted, running_done, stopping };
    std::atomic<unsigned> state_{idle};
    void* job_ = nullptr;
    call_fn call_ = nullptr;
    std::exception_ptr error_;
    std::thread thread_;
};

}  // namespace neuroloop::core
