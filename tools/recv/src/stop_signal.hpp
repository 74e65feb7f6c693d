#pragma once
// SIGINT and SIGTERM end driftless-recv's reception (and, after a file, its live view) in order:
// the handlers only note the signal; the loops look at it.
#include <optional>
#include <string>

namespace driftless::recv {

void install_stop_handlers();
// "interrupted (SIGINT)" / "terminated (SIGTERM)" once a stop signal came, else nothing.
[[nodiscard]] std::optional<std::string> stop_requested();
// Sleeps until a stop signal comes.
void wait_for_stop_signal();

}  // namespace driftless::recv
