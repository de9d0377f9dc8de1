#include "timejerk/common/interrupt.hpp"

#include <atomic>

namespace timejerk {
namespace {
std::atomic<InterruptCheck> installed{nullptr};
}  // namespace

InterruptCheck set_interrupt_check(InterruptCheck check) { return installed.exchange(check); }

void poll_interrupt() {
  if (const InterruptCheck check = installed.load(std::memory_order_relaxed)) check();
}

}  // namespace timejerk
