#pragma once
// The driftless program as a systemd service (Type=notify, WatchdogSec=, docs/hardware.md):
// READY=1 once the unit runs, WATCHDOG=1 from the loop itself while it completes iterations (so a
// loop stuck anywhere stops the pets and systemd restarts the service), STOPPING=1 at the end.
// Outside systemd ($NOTIFY_SOCKET unset) every call does nothing.
#include <chrono>
#include <cstdint>

namespace driftless::app {

class ServiceNotifier {
 public:
  using Clock = std::chrono::steady_clock;

  ServiceNotifier();
  void ready();
  // After each completed iteration: a pet when a quarter of the watchdog interval has passed.
  void loop_alive(Clock::time_point now = Clock::now());
  void stopping();

  [[nodiscard]] bool watchdog_enabled() const { return interval_.count() > 0; }
  [[nodiscard]] std::chrono::microseconds watchdog_interval() const { return interval_; }
  [[nodiscard]] std::uint64_t pets() const { return pets_; }

 private:
  std::chrono::microseconds interval_{0};
  Clock::time_point next_pet_{};
  std::uint64_t pets_ = 0;
};

}  // namespace driftless::app
