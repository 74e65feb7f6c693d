#pragma once
// The recent data-ready edges of one MPU6050: the instants its samples were really taken. A FIFO
// read only bounds a sample's instant (no later than the read, up to a period earlier), and the
// reads follow sensor 1's edges, so sensor 2's bound runs up to a whole period late; the two
// halves of a pair were then up to 2.5 ms apart in truth, which under vibration and turns is a
// larger difference than the sensors' noise (docs/results.md, flight). The edge gives the instant
// to the interrupt's latency.
//
// An edge that is not on the chip's sample grid (crosstalk, a glitch) is not kept: the grid is
// the history's, to the edges' jitter plus the chips' 0.1 % clock error per period. Edges off it
// that lie on a grid of their own (a chip restarted, a history that began on a stray) become the
// new history once two of them agree; a history times nothing until four edges confirm its grid.
// A record is matched to an edge only when the edges leave no doubt: the newest record to the
// latest edge before the read began, when no edge came while the chip latched its count (it may or may not
// hold that sample) and the next sample cannot yet have been taken (its edge would be missing);
// an older record to the edge as many places earlier, spaced by as many periods. Otherwise (an
// edge during the count, a missing edge, a dead line) the caller falls back on the read's
// bounds, as without edges.
#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>

#include "driftless/hal/clock.hpp"

namespace driftless::fw {

class DataReadyEdges {
 public:
  // More than a FIFO read ever returns at once in steady running (one or two records).
  static constexpr std::size_t kCapacity = 32;

  explicit DataReadyEdges(hal::TimeNs period) : period_(period), jitter_(period / 50), drift_per_period_(period / 500) {}

  // Edges in the order they came; one that runs back in time starts the history again.
  void add(hal::TimeNs edge);
  // The instant of the sample `age` records before the newest one of a read that began at
  // `read_at` and whose count the chip had latched by `latched_by`, or nothing when the edges do
  // not say it for certain.
  [[nodiscard]] std::optional<hal::TimeNs> sample_instant(hal::TimeNs read_at, hal::TimeNs latched_by,
                                                          std::size_t age) const;
  void clear() { size_ = 0; }

  std::uint64_t off_grid() const { return off_grid_; }

 private:
  hal::TimeNs at(std::size_t back) const { return edges_[(head_ + kCapacity - back) % kCapacity]; }  // 0: newest
  // Whether `since` is a whole number of periods, to the edges' jitter (interrupt latency: 100 µs
  // at 200 Hz) and the chips' clock error (0.1 %, twice over) per period.
  bool whole_periods(hal::TimeNs since, std::int64_t periods) const;
  // Whether `since` is one or more whole periods within the grid's memory; their number in `periods`.
  bool on_grid(hal::TimeNs since, std::int64_t& periods) const;
  void restart(hal::TimeNs edge);
  void push(hal::TimeNs edge);

  hal::TimeNs period_;
  hal::TimeNs jitter_;
  hal::TimeNs drift_per_period_;
  std::array<hal::TimeNs, kCapacity> edges_{};
  std::size_t head_ = 0;  // index of the newest
  std::size_t size_ = 0;
  std::uint64_t off_grid_ = 0;
  // The latest refused edge: with another on its grid, the chip's new grid.
  std::optional<hal::TimeNs> candidate_;
};

}  // namespace driftless::fw
