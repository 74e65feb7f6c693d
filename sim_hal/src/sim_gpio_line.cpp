#include "driftless/sim_hal/sim_gpio_line.hpp"

namespace driftless::sim {

bool SimGpioLine::selected(hal::Edge edge) const {
  switch (select_) {
    case EdgeSelect::rising: return edge == hal::Edge::rising;
    case EdgeSelect::falling: return edge == hal::Edge::falling;
    case EdgeSelect::both: return true;
  }
  return false;
}

void SimGpioLine::drive(bool level, hal::TimeNs t) {
  if (level == level_) return;
  level_ = level;
  const hal::Edge edge = level ? hal::Edge::rising : hal::Edge::falling;
  ++edges_;
  if (!selected(edge) || t < suppressed_until_) return;
  enqueue(hal::EdgeEvent{t, edge});
}

void SimGpioLine::inject_spurious_edge(hal::TimeNs t) {
  ++spurious_;
  enqueue(hal::EdgeEvent{t, select_ == EdgeSelect::falling ? hal::Edge::falling : hal::Edge::rising});
}

void SimGpioLine::enqueue(hal::EdgeEvent event) {
  if (stamp_clock_ != nullptr) event.timestamp = stamp_clock_->at(event.timestamp);
  if (queued_ >= kEventQueueDepth) {
    ++dropped_;
    return;
  }
  queue_[(head_ + queued_) % kEventQueueDepth] = event;
  ++queued_;
}

hal::EdgeWait SimGpioLine::wait_edge(hal::TimeNs timeout, hal::EdgeEvent& event) {
  if (timeout < 0) return hal::EdgeWait::error;
  if (queued_ == 0) {
    clock_.advance_until(clock_.now() + timeout, [this] { return queued_ != 0; });
  }
  if (queued_ == 0) return hal::EdgeWait::timeout;
  event = queue_[head_];
  head_ = (head_ + 1) % kEventQueueDepth;
  --queued_;
  return hal::EdgeWait::edge;
}

}  // namespace driftless::sim
