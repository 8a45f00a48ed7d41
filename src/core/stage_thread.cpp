#include "neuroloop/core/stage_thread.hpp"

#include "neuroloop/core/assert.hpp"
#include "neuroloop/core/thread_roles.hpp"
#include "neuroloop/core/wait.hpp"

namespace neuroloop::core {

stage_thread::stage_thread()
    : thread_([this] {
          name_this_thread("nl-stage");
          run_this_thread_with_short_slices();
          main();
      }) {}

stage_thread::~stage_thread() {
    if (state_.load(std::memory_order_acquire) == posted) wait_while_equal(state_, static_cast<unsigned>(posted));
    state_.store(stopping, std::memory_order_release);
    state_.notify_one();
    thread_.join();
}

void stage_thread::start_erased(void* job, call_fn call) {
    NEUROLOOP_ASSERT(state_.load(std::memory_order_relaxed) == idle);
    job_ = job;
    call_ = call;
    error_ = nullptr;
    state_.store(posted, std::memory_order_release);
    state_.notify_one();
}

void stage_thread::finish() {
    wait_while_equal(state_, static_cast<unsigned>(posted));
    state_.store(idle, std::memory_order_relaxed);
    if (error_) std::rethrow_exception(std::exchange(error_, nullptr));
}

void stage_thread::main() {
    for (unsigned s = idle;;) {
        while (s != posted && s != stopping) s = wait_while_equal(state_, s, 0);
        if (s == stopping) return;
        try {
            call_(job_);
        } catch (...) {
            error_ = std::current_exception();
        }
        state_.store(running_done, std::memory_order_release);
        state_.notify_one();
        s = running_done;
    }
}

}  // namespace neuroloop::core
