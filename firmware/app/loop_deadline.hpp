#pragma once
// The loop's own deadline (docs/reliability.md, "Watchdog"): a thread that watches the loop's
// progress and, when no iteration has completed for `deadline` (a driver stuck in the kernel, a
// wait that never ends), says so and acts. The program's action ends the process with exit status
// 70, so that its service manager restarts it, and the next start reports the unclean end in
// DRIFTLESS_STATUS (unit_state.hpp).
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <functional>
#include <mutex>
#include <thread>

namespace driftless::app {

inline constexpr int kExitLoopStalled = 70;  // EX_SOFTWARE

class LoopDeadlineMonitor {
 public:
  using Clock = std::chrono::steady_clock;
  // `on_stall(seconds since the last completed iteration)`, called once, on the monitor's thread.
  LoopDeadlineMonitor(std::chrono::milliseconds deadline, std::function<void(double)> on_stall);
  ~LoopDeadlineMonitor();
  LoopDeadlineMonitor(const LoopDeadlineMonitor&) = delete;
  LoopDeadlineMonitor& operator=(const LoopDeadlineMonitor&) = delete;

  // From the loop, after each iteration.
  void progress() { last_progress_ns_.store(Clock::now().time_since_epoch().count(), std::memory_order_relaxed); }

 private:
  void watch();

  std::chrono::milliseconds deadline_;
  std::function<void(double)> on_stall_;
  std::atomic<Clock::rep> last_progress_ns_;
  std::mutex mutex_;
  std::condition_variable wake_;
  bool stop_ = false;
  std::thread thread_;
};

// The program's action: the message on stderr, then _exit(kExitLoopStalled).
[[noreturn]] void end_stalled_process(double stalled_s);

}  // namespace driftless::app
