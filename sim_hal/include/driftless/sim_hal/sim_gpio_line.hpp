#pragma once
// A simulated GPIO input wired to a chip's interrupt pin. The chip drives the level at its
// event times; edges of the selected kind queue up like the kernel's line-event buffer, and
// wait_edge advances virtual time to the next edge or the timeout.
#include <cstddef>
#include <cstdint>
#include <array>

#include "driftless/hal/gpio.hpp"
#include "driftless/sim_hal/firmware_clock.hpp"
#include "driftless/sim_hal/virtual_clock.hpp"

namespace driftless::sim {

enum class EdgeSelect : std::uint8_t { rising, falling, both };

class SimGpioLine final : public hal::EdgeInput {
 public:
  // The Linux GPIO character device buffers 16 line events; newer ones are dropped when full.
  static constexpr std::size_t kEventQueueDepth = 16;

  explicit SimGpioLine(VirtualClock& clock, EdgeSelect select = EdgeSelect::rising)
      : clock_(clock), select_(select) {}

  hal::EdgeWait wait_edge(hal::TimeNs timeout, hal::EdgeEvent& event) override;
  bool level() override { return level_; }

  // Called by the driving chip model.
  void drive(bool level, hal::TimeNs t);
  // Faults: until `end` no edge reaches the queue (a broken wire, a dead input); an edge of the
  // selected kind that no level change made (crosstalk).
  void suppress_edges_until(hal::TimeNs end) { suppressed_until_ = end; }
  void inject_spurious_edge(hal::TimeNs t);
  std::uint64_t spurious_edges() const { return spurious_; }

  void set_edge_select(EdgeSelect select) { select_ = select; }
  // Edges stamped on this clock instead of the virtual one (the firmware's, when it can jump).
  void stamp_with(const FirmwareClock* clock) { stamp_clock_ = clock; }
  std::size_t pending_events() const { return queued_; }
  std::uint64_t dropped_events() const { return dropped_; }
  std::uint64_t edges_seen() const { return edges_; }

 private:
  bool selected(hal::Edge edge) const;
  void enqueue(hal::EdgeEvent event);

  VirtualClock& clock_;
  const FirmwareClock* stamp_clock_ = nullptr;
  EdgeSelect select_;
  bool level_ = false;
  // A fixed ring, as the kernel's buffer is: the loop polls this line forever and must not
  // allocate while it does.
  std::array<hal::EdgeEvent, kEventQueueDepth> queue_{};
  std::size_t head_ = 0;
  std::size_t queued_ = 0;
  std::uint64_t dropped_ = 0;
  std::uint64_t edges_ = 0;
  std::uint64_t spurious_ = 0;
  hal::TimeNs suppressed_until_ = 0;
};

}  // namespace driftless::sim
