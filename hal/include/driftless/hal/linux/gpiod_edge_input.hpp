#pragma once
// A GPIO data-ready input through libgpiod: the line is found by chip label and line name
// (numbers move between kernels and boards), requested for edge events, and each event keeps
// its kernel timestamp converted to the CLOCK_MONOTONIC base the rest of the firmware uses.
// Every libgpiod call lives in gpiod_v1.cpp, so moving to libgpiod 2 replaces that one file.
#include <cstdint>
#include <memory>
#include <string>
#include <string_view>

#include "driftless/hal/gpio.hpp"

namespace driftless::hal::linux_dev {

// Which clock the kernel stamped an event with. The v1 character-device uAPI (what libgpiod
// 1.6 uses) stamped CLOCK_REALTIME before Linux 5.7 and CLOCK_MONOTONIC since; the two differ
// by decades, so one comparison tells them apart.
enum class EventClock : std::uint8_t { unknown, monotonic, realtime };

struct ConvertedTimestamp {
  TimeNs monotonic_ns;
  EventClock clock;
};

// `event_ns` from the kernel; `monotonic_now`/`realtime_now` read just after the event was read.
ConvertedTimestamp event_time_to_monotonic(TimeNs event_ns, TimeNs monotonic_now, TimeNs realtime_now);

std::string_view to_string(EventClock clock);

class GpiodEdgeInput final : public EdgeInput {
 public:
  // `chip` is a chip label (as in 'gpiodetect'), or failing that a chip name, path or number.
  // On failure returns null and `error` says what to check.
  static std::unique_ptr<GpiodEdgeInput> open(const std::string& chip, const std::string& line_name, Edge edge,
                                              const std::string& consumer, std::string& error);
  ~GpiodEdgeInput() override;
  GpiodEdgeInput(const GpiodEdgeInput&) = delete;
  GpiodEdgeInput& operator=(const GpiodEdgeInput&) = delete;

  EdgeWait wait_edge(TimeNs timeout, EdgeEvent& event) override;
  bool level() override;

  std::string describe() const;  // "gpiochip2 [gpio-sim.0-node0] line 3 \"INT1\" rising"
  EventClock event_clock() const { return clock_; }  // unknown until the first event

  struct Handle;  // the libgpiod objects, defined next to the calls that use them

 private:
  GpiodEdgeInput(std::unique_ptr<Handle> handle, std::string description);
  std::unique_ptr<Handle> handle_;
  std::string description_;
  EventClock clock_ = EventClock::unknown;
};

}  // namespace driftless::hal::linux_dev
