#include "stop_signal.hpp"

#include <chrono>
#include <csignal>
#include <thread>

namespace driftless::recv {
namespace {

volatile std::sig_atomic_t g_stop_signal = 0;

extern "C" void on_stop_signal(int signal) { g_stop_signal = signal; }

}  // namespace

void install_stop_handlers() {
  struct sigaction action {};
  action.sa_handler = on_stop_signal;
  // One signal asks for an orderly end; a second one (the same key again) ends the program at once.
  action.sa_flags = SA_RESETHAND;
  sigemptyset(&action.sa_mask);
  sigaction(SIGINT, &action, nullptr);
  sigaction(SIGTERM, &action, nullptr);
}

std::optional<std::string> stop_requested() {
  const int signal = g_stop_signal;
  if (signal == 0) return std::nullopt;
  return signal == SIGINT ? "interrupted (SIGINT)" : "terminated (SIGTERM)";
}

void wait_for_stop_signal() {
  // A poll, not sigsuspend: the signal may have come before this call, and 50 ms is far below
  // what a person pressing Ctrl-C notices.
  while (!stop_requested()) std::this_thread::sleep_for(std::chrono::milliseconds(50));
}

}  // namespace driftless::recv
