// Every libgpiod 1.x call of the project. libgpiod 2 replaces chips/lines by line requests and
// edge-event buffers; porting means rewriting this file against the same GpiodEdgeInput.
#include <gpiod.h>

#include <cerrno>
#include <cstring>
#include <ctime>
#include <utility>

#include "driftless/hal/linux/gpiod_edge_input.hpp"

namespace driftless::hal::linux_dev {

struct GpiodEdgeInput::Handle {
  gpiod_chip* chip = nullptr;
  gpiod_line* line = nullptr;
  ~Handle() {
    if (line != nullptr) gpiod_line_release(line);
    if (chip != nullptr) gpiod_chip_close(chip);
  }
};

namespace {

constexpr const char* kGroupAdvice =
    " (permission denied: add the user to the 'gpio' group with 'sudo usermod -aG gpio $USER' and log in again; "
    "the udev rule must give /dev/gpiochip* to that group)";

TimeNs read_clock(clockid_t id) {
  timespec ts{};
  clock_gettime(id, &ts);
  return static_cast<TimeNs>(ts.tv_sec) * kNsPerSecond + ts.tv_nsec;
}

// "gpiochip0 [pinctrl-bcm2835], gpiochip1 [raspberrypi-exp-gpio]" for error messages.
std::string list_chips(int& list_errno) {
  list_errno = 0;
  gpiod_chip_iter* iter = gpiod_chip_iter_new();
  if (iter == nullptr) {
    list_errno = errno;
    return "";
  }
  std::string out;
  gpiod_chip* chip = nullptr;
  gpiod_foreach_chip(iter, chip) {
    if (!out.empty()) out += ", ";
    out += std::string(gpiod_chip_name(chip)) + " [" + gpiod_chip_label(chip) + "]";
  }
  gpiod_chip_iter_free(iter);
  return out.empty() ? "none" : out;
}

std::string list_line_names(gpiod_chip* chip) {
  std::string out;
  const unsigned int count = gpiod_chip_num_lines(chip);
  for (unsigned int offset = 0; offset < count && offset < 64; ++offset) {
    gpiod_line* line = gpiod_chip_get_line(chip, offset);
    const char* name = line != nullptr ? gpiod_line_name(line) : nullptr;
    if (name == nullptr || *name == '\0') continue;
    if (!out.empty()) out += ", ";
    out += name;
  }
  return out.empty() ? "the chip's lines have no names" : "named lines: " + out;
}

gpiod_chip* open_chip(const std::string& chip_spec, std::string& error) {
  if (chip_spec.empty()) {
    error = "no GPIO chip configured for the data-ready lines";
    return nullptr;
  }
  gpiod_chip* chip = gpiod_chip_open_by_label(chip_spec.c_str());
  int e = errno;
  if (chip == nullptr && e != EACCES && e != EPERM) {
    // Not a label: accept a chip name, path or number as 'gpiodetect' shows them.
    chip = gpiod_chip_open_lookup(chip_spec.c_str());
    e = errno;
  }
  if (chip != nullptr) return chip;
  int list_errno = 0;
  const std::string chips = list_chips(list_errno);
  if (e == EACCES || e == EPERM || list_errno == EACCES || list_errno == EPERM) {
    error = "cannot open GPIO chip \"" + chip_spec + "\"" + kGroupAdvice;
  } else {
    error = "no GPIO chip with label \"" + chip_spec + "\" (chips present: " + (chips.empty() ? "none" : chips) +
            "; 'gpiodetect' lists them)";
  }
  return nullptr;
}

}  // namespace

std::unique_ptr<GpiodEdgeInput> GpiodEdgeInput::open(const std::string& chip_spec, const std::string& line_name,
                                                     Edge edge, const std::string& consumer, std::string& error) {
  auto handle = std::make_unique<Handle>();
  handle->chip = open_chip(chip_spec, error);
  if (handle->chip == nullptr) return nullptr;
  const std::string chip_text =
      std::string(gpiod_chip_name(handle->chip)) + " [" + gpiod_chip_label(handle->chip) + "]";
  if (line_name.empty()) {
    error = "no data-ready line name configured for GPIO chip " + chip_text + " (" + list_line_names(handle->chip) +
            ")";
    return nullptr;
  }
  handle->line = gpiod_chip_find_line(handle->chip, line_name.c_str());
  if (handle->line == nullptr) {
    error = "GPIO chip " + chip_text + " has no line named \"" + line_name + "\" (" + list_line_names(handle->chip) +
            "; 'gpioinfo' shows them)";
    return nullptr;
  }
  const unsigned int offset = gpiod_line_offset(handle->line);
  const int rc = edge == Edge::rising ? gpiod_line_request_rising_edge_events(handle->line, consumer.c_str())
                                      : gpiod_line_request_falling_edge_events(handle->line, consumer.c_str());
  if (rc != 0) {
    const int e = errno;
    gpiod_line_update(handle->line);
    const char* holder = gpiod_line_consumer(handle->line);
    error = "cannot request edge events on " + chip_text + " line " + std::to_string(offset) + " \"" + line_name +
            "\": " + std::strerror(e);
    if (e == EBUSY) {
      error += std::string(" (the line is in use by \"") + (holder != nullptr ? holder : "another program") +
               "\": stop it, or remove the overlay that claims the pin)";
    } else if (e == EACCES || e == EPERM) {
      error += kGroupAdvice;
    }
    handle->line = nullptr;  // not requested: nothing to release
    return nullptr;
  }
  std::string description = chip_text + " line " + std::to_string(offset) + " \"" + line_name + "\" " +
                            (edge == Edge::rising ? "rising" : "falling") + " edges";
  return std::unique_ptr<GpiodEdgeInput>(new GpiodEdgeInput(std::move(handle), std::move(description)));
}

GpiodEdgeInput::GpiodEdgeInput(std::unique_ptr<Handle> handle, std::string description)
    : handle_(std::move(handle)), description_(std::move(description)) {}

GpiodEdgeInput::~GpiodEdgeInput() = default;

EdgeWait GpiodEdgeInput::wait_edge(TimeNs timeout, EdgeEvent& event) {
  const TimeNs wait = timeout > 0 ? timeout : 0;
  timespec ts{static_cast<time_t>(wait / kNsPerSecond), static_cast<long>(wait % kNsPerSecond)};
  int rc = 0;
  do {
    rc = gpiod_line_event_wait(handle_->line, &ts);
  } while (rc < 0 && errno == EINTR);
  if (rc == 0) return EdgeWait::timeout;
  if (rc < 0) return EdgeWait::error;
  gpiod_line_event raw{};
  if (gpiod_line_event_read(handle_->line, &raw) != 0) return EdgeWait::error;
  const TimeNs kernel_ns = static_cast<TimeNs>(raw.ts.tv_sec) * kNsPerSecond + raw.ts.tv_nsec;
  const TimeNs mono = read_clock(CLOCK_MONOTONIC);
  const TimeNs real = read_clock(CLOCK_REALTIME);
  const ConvertedTimestamp converted = event_time_to_monotonic(kernel_ns, mono, real);
  clock_ = converted.clock;
  event.timestamp = converted.monotonic_ns;
  event.edge = raw.event_type == GPIOD_LINE_EVENT_RISING_EDGE ? Edge::rising : Edge::falling;
  return EdgeWait::edge;
}

bool GpiodEdgeInput::level() { return gpiod_line_get_value(handle_->line) == 1; }

std::string GpiodEdgeInput::describe() const { return description_; }

}  // namespace driftless::hal::linux_dev
