// ServiceNotifier for a build without libsystemd: not a service, nothing to tell.
#include "service_notify.hpp"

namespace driftless::app {

ServiceNotifier::ServiceNotifier() = default;
void ServiceNotifier::ready() {}
void ServiceNotifier::loop_alive(Clock::time_point) {}
void ServiceNotifier::stopping() {}

}  // namespace driftless::app
