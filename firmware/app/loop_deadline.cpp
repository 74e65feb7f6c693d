#include "loop_deadline.hpp"

#include <unistd.h>

#include <algorithm>
#include <cstdio>

namespace driftless::app {

LoopDeadlineMonitor::LoopDeadlineMonitor(std::chrono::milliseconds deadline, std::function<void(double)> on_stall)
    : deadline_(deadline), on_stall_(std::move(on_stall)), last_progress_ns_(Clock::now().time_since_epoch().count()) {
  thread_ = std::thread([this] { watch(); });
}

LoopDeadlineMonitor::~LoopDeadlineMonitor() {
  {
    const std::lock_guard lock(mutex_);
    stop_ = true;
  }
  wake_.notify_all();
  thread_.join();
}

void LoopDeadlineMonitor::watch() {
  const auto check_every = std::max(std::chrono::milliseconds(10), deadline_ / 10);
  std::unique_lock lock(mutex_);
  while (!wake_.wait_for(lock, check_every, [this] { return stop_; })) {
    const Clock::time_point last{Clock::duration(last_progress_ns_.load(std::memory_order_relaxed))};
    const auto stalled = Clock::now() - last;
    if (stalled < deadline_) continue;
    on_stall_(std::chrono::duration<double>(stalled).count());
    return;
  }
}

void end_stalled_process(double stalled_s) {
  // Not through stdio: the stuck loop may hold stderr's lock (a progress line to a blocked pipe).
  char message[200];
  const int n = std::snprintf(message, sizeof message,
                              "driftless: the loop has not completed an iteration for %.1f s (stuck in a driver or a "
                              "wait): ending with status %d so that the service restarts it\n",
                              stalled_s, kExitLoopStalled);
  if (n > 0) {
    const ssize_t written = ::write(STDERR_FILENO, message, static_cast<std::size_t>(std::min(n, 199)));
    static_cast<void>(written);  // nothing left to do if stderr is gone
  }
  _exit(kExitLoopStalled);
}

}  // namespace driftless::app
