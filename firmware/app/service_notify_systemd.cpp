// ServiceNotifier with libsystemd's sd_notify(3) and sd_watchdog_enabled(3).
#include <systemd/sd-daemon.h>

#include "service_notify.hpp"

namespace driftless::app {

ServiceNotifier::ServiceNotifier() {
  std::uint64_t usec = 0;
  if (sd_watchdog_enabled(0, &usec) > 0) interval_ = std::chrono::microseconds(usec);
}

void ServiceNotifier::ready() {
  sd_notify(0, "READY=1");
  next_pet_ = Clock::now();
}

void ServiceNotifier::loop_alive(Clock::time_point now) {
  if (!watchdog_enabled() || now < next_pet_) return;
  if (sd_notify(0, "WATCHDOG=1") > 0) ++pets_;
  next_pet_ = now + interval_ / 4;
}

void ServiceNotifier::stopping() { sd_notify(0, "STOPPING=1"); }

}  // namespace driftless::app
