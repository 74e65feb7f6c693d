#include "driftless/firmware/data_ready_edges.hpp"

#include <algorithm>
#include <cstdlib>

namespace driftless::fw {

namespace {
// Beyond this gap the grid is no longer known to the tolerance: the history starts again.
constexpr std::int64_t kGridMemoryPeriods = 20;
// Edges one grid must hold before they time samples: four strays on one grid do not happen.
constexpr std::size_t kConfirmingEdges = 4;
}  // namespace

bool DataReadyEdges::whole_periods(hal::TimeNs since, std::int64_t periods) const {
  return std::llabs(since - periods * period_) <= jitter_ + periods * drift_per_period_;
}

bool DataReadyEdges::on_grid(hal::TimeNs since, std::int64_t& periods) const {
  if (since < 0 || since > kGridMemoryPeriods * period_) return false;
  periods = (since + period_ / 2) / period_;
  return periods > 0 && whole_periods(since, periods);
}

void DataReadyEdges::restart(hal::TimeNs edge) {
  size_ = 0;
  candidate_.reset();
  push(edge);
}

void DataReadyEdges::push(hal::TimeNs edge) {
  head_ = (head_ + 1) % kCapacity;
  edges_[head_] = edge;
  size_ = std::min(size_ + 1, kCapacity);
}

void DataReadyEdges::add(hal::TimeNs edge) {
  if (size_ == 0) {
    restart(edge);
    return;
  }
  const hal::TimeNs since = edge - at(0);
  if (since < 0 || since > kGridMemoryPeriods * period_) {  // time ran back, or the grid is forgotten
    restart(edge);
    return;
  }
  std::int64_t periods = 0;
  if (on_grid(since, periods)) {
    push(edge);
    candidate_.reset();
    return;
  }
  ++off_grid_;
  // A history that began on a stray (or a chip whose grid moved) refuses every true edge after it;
  // two refused edges on one grid of their own take over.
  if (candidate_ && on_grid(edge - *candidate_, periods)) {
    const hal::TimeNs first = *candidate_;
    restart(first);
    push(edge);
    return;
  }
  candidate_ = edge;
}

std::optional<hal::TimeNs> DataReadyEdges::sample_instant(hal::TimeNs read_at, hal::TimeNs latched_by,
                                                          std::size_t age) const {
  std::size_t newest = 0;
  while (newest < size_ && at(newest) > latched_by) ++newest;  // edges of samples after the count
  // A history's first edges may be strays (after a gap a stray begins one as well as a true edge
  // does, and under a burst of them two can fall on a grid of their own): they time nothing until
  // enough edges on one grid confirm it.
  const std::size_t usable = size_ - newest;
  if (usable < kConfirmingEdges || age >= usable) return std::nullopt;
  const hal::TimeNs e0 = at(newest);
  if (e0 > read_at) return std::nullopt;  // taken while the count was latched: in it or not
  // One period on (less the chips' 0.1 % clock error, twice over) the next sample may have been
  // taken before the count with its edge lost.
  if (latched_by - e0 >= period_ - period_ / 500) return std::nullopt;
  const hal::TimeNs e = at(newest + age);
  if (!whole_periods(e0 - e, static_cast<std::int64_t>(age))) return std::nullopt;
  return e;
}

}  // namespace driftless::fw
