#include "run_steps.hpp"

#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <optional>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>

#include "driftless/cli/cli.hpp"
#include "driftless/csv/csv_error.hpp"
#include "loop_deadline.hpp"
#include "service_notify.hpp"

namespace driftless::app {
namespace {

constexpr const char* kProgram = "driftless";

volatile std::sig_atomic_t g_stop = 0;
void request_stop(int) { g_stop = 1; }

void print_progress(double unit_s, double duration_s, const fw::Superloop& loop, double wall_s) {
  std::fprintf(stderr, "\r  %8.1f / %.0f s   %9llu samples   %9llu frames   %llu dropped   %5.0fx real time ", unit_s, duration_s,
               static_cast<unsigned long long>(loop.counters().pairs),
               static_cast<unsigned long long>(loop.publisher().frames_encoded()),
               static_cast<unsigned long long>(loop.tx().frames_dropped() + loop.pairer().unpaired_drops()),
               wall_s > 0 ? unit_s / wall_s : 0.0);
}

}  // namespace

std::unique_ptr<TlogRecorder> attach_recorder(const Options& o, fw::Superloop& loop, Unit& unit) {
  if (o.record_path.empty()) return nullptr;
  hal::MonotonicClock& clock = unit.clock();
  std::function<std::uint64_t()> stamp;
  if (unit.simulated()) {
    stamp = [&clock, &loop] { return static_cast<std::uint64_t>(std::max<hal::TimeNs>(0, clock.now() - loop.boot_time()) / 1000); };
  } else {
    stamp = [] {
      return static_cast<std::uint64_t>(
          std::chrono::duration_cast<std::chrono::microseconds>(std::chrono::system_clock::now().time_since_epoch()).count());
    };
  }
  auto recorder = std::make_unique<TlogRecorder>(o.record_path, stamp);
  if (!recorder->ok()) throw cli::Stop{cli::kBadInput, "cannot write " + o.record_path};
  loop.set_frame_sink(recorder.get());
  return recorder;
}

void start_unit(const Options& o, fw::Superloop& loop, Unit& unit) {
  std::string error;
  if (!loop.start(error)) {
    // The laptop on the link, and the recording, learn why there is no stream.
    loop.report_not_started(error);
    static_cast<void>(loop.drain_link());
    throw cli::Stop{cli::kBadInput, error};
  }
  unit.loop_started(loop, o.duration_s / 2.0);
}

std::chrono::milliseconds loop_deadline(const Options& o) {
  const double s = o.loop_deadline_s > 0.0 ? o.loop_deadline_s : (o.simulated() ? 10.0 : 2.0);
  return std::chrono::milliseconds(static_cast<long long>(std::llround(std::min(s, 1e6) * 1000.0)));
}

double run_until_done(const Options& o, fw::Superloop& loop, Unit& unit, UnitStateFile* state) {
  std::signal(SIGINT, request_stop);
  std::signal(SIGTERM, request_stop);
  const auto wall_start = std::chrono::steady_clock::now();
  const auto wall_seconds = [&] { return std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count(); };
  const bool show_progress = !o.quiet && isatty(STDERR_FILENO) != 0;
  double next_progress_s = 0.5;
  hal::MonotonicClock& clock = unit.clock();
  const hal::TimeNs end = o.duration_s > 0.0 ? hal::deadline_after(loop.boot_time(), o.duration_s) : INT64_MAX;
  ServiceNotifier service;
  LoopDeadlineMonitor monitor(loop_deadline(o), end_stalled_process);
  std::atomic<std::uint64_t> signing_time{loop.signing_time_in_use()};
  std::optional<SigningTimeSaver> saver;
  if (state != nullptr) saver.emplace(*state, signing_time);
  service.ready();
  while (g_stop == 0 && clock.now() < end) {
    loop.iterate();
    monitor.progress();
    signing_time.store(loop.signing_time_in_use(), std::memory_order_relaxed);
    service.loop_alive();
    if (show_progress && wall_seconds() >= next_progress_s) {
      next_progress_s += 0.5;
      print_progress(hal::to_seconds(clock.now() - loop.boot_time()), o.duration_s, loop, wall_seconds());
    }
  }
  service.stopping();
  if (show_progress) std::fprintf(stderr, "\n");
  return wall_seconds();
}

int close_outputs(const Options& o, fw::Superloop& loop, Unit& unit, TlogRecorder* recorder) {
  const bool drained = loop.drain_link();
  int status = cli::kSuccess;
  if (recorder != nullptr && !recorder->close()) {
    cli::report(kProgram, "writing " + o.record_path + " failed (disk full?); the recording is incomplete");
    status = cli::kBadInput;
  }
  try {
    unit.close_truth();
  } catch (const csv::CsvError& e) {
    cli::report(kProgram, e.what());
    status = cli::kBadInput;
  }
  if (!drained) std::fprintf(stderr, "driftless: the link did not take the last %zu queued bytes\n", loop.tx().queued_bytes());
  return status;
}

}  // namespace driftless::app
