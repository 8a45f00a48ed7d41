#include "neuroloop/core/interrupt.hpp"

namespace neuroloop::core {

std::atomic<int>& pending_signal() {
    static std::atomic<int> signal{0};
    static_assert(std::atomic<int>::is_always_lock_free, "set from a signal handler");
    return signal;
}

}  // namespace neuroloop::core
