#pragma once
// Mcp2221Bus's reports delivered straight to the chip model, with the faults a USB link adds:
// a lost response (which may turn up late, in front of the next one).
#include <deque>

#include "driftless/hal/mcp2221/mcp2221_bus.hpp"
#include "mcp2221_chip_model.hpp"

namespace driftless::test {

class ModelTransport final : public hal::mcp2221::ReportTransport {
 public:
  explicit ModelTransport(Mcp2221ChipModel& chip) : chip_(chip) {}

  bool send(const hal::mcp2221::Report& report) override {
    ++sent;
    auto response = chip_.handle(report);
    if (!response) return true;
    if (withhold_next > 0) {
      --withhold_next;
      withheld_.push_back(*response);
      return true;
    }
    queue_.push_back(*response);
    return true;
  }

  int receive(hal::mcp2221::Report& report, int /*timeout_ms*/) override {
    if (release_withheld_late && !withheld_.empty()) {
      queue_.push_front(withheld_.front());  // the late answer arrives first
      withheld_.pop_front();
    }
    if (queue_.empty()) return 0;
    report = queue_.front();
    queue_.pop_front();
    return 1;
  }

  int withhold_next = 0;
  bool release_withheld_late = false;
  int sent = 0;

 private:
  Mcp2221ChipModel& chip_;
  std::deque<hal::mcp2221::Report> queue_;
  std::deque<hal::mcp2221::Report> withheld_;
};

}  // namespace driftless::test
