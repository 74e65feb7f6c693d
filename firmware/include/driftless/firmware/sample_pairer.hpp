#pragma once
// Pairs the samples of two free-running MPU6050s. Their internal oscillators differ by up to a
// few tenths of a percent, so over minutes one sensor delivers extra samples; pairing by order
// would let the pair drift apart in time. Pairing by time stamp keeps the two halves of every
// pair within a sample period, and each sample that has no partner is dropped and counted.
//
// Where the two are brought to one instant (EstimatorConfig::align_sample_instants) sensor 2's
// half is the one taken next after sensor 1's (up to a tenth of a period before it, so that two
// chips on one clock, whose edges jitter about the same instant, do not chatter between partners):
// sensor 2 is then interpolated back to sensor 1's instant, which the stream carries. Otherwise
// the nearest, within half a period either way.
#include <array>
#include <cstdint>

#include "driftless/drivers/mpu6050_types.hpp"

namespace driftless::fw {

template <typename T, std::size_t Capacity>
class FixedQueue {
 public:
  bool empty() const { return size_ == 0; }
  std::size_t size() const { return size_; }
  const T& front() const { return items_[head_]; }
  void pop() {
    head_ = (head_ + 1) % Capacity;
    --size_;
  }
  // Returns false (and drops the oldest) when full.
  bool push(const T& item) {
    bool kept_all = true;
    if (size_ == Capacity) {
      pop();
      kept_all = false;
    }
    items_[(head_ + size_) % Capacity] = item;
    ++size_;
    return kept_all;
  }
  void clear() { head_ = size_ = 0; }

 private:
  std::array<T, Capacity> items_{};
  std::size_t head_ = 0;
  std::size_t size_ = 0;
};

struct SamplePair {
  drv::ImuSample sensor[2];
};

class SamplePairer {
 public:
  static constexpr std::size_t kQueueCapacity = 128;
  // A clock slip drops one sample and the start-up stagger ~11; this many drops without a pair
  // in between (0.2 s of one sensor at 200 Hz) is pairing that has failed, whatever the cause.
  static constexpr std::uint32_t kDropsBeforePairingLost = 40;

  explicit SamplePairer(hal::TimeNs sample_period, bool sensor2_after = false)
      : earliest_(sensor2_after ? -sample_period / 10 : -sample_period / 2),
        latest_(sensor2_after ? sample_period - sample_period / 10 - 1 : sample_period / 2) {}

  void push(int sensor, const drv::ImuSample& sample);
  // The oldest complete pair, dropping unpartnered samples on the way.
  bool pop(SamplePair& pair);
  // The oldest sample of one sensor, for when the other has stopped delivering.
  bool pop_single(int sensor, drv::ImuSample& sample);
  // Forget a sensor's queue (its driver re-initialised: the FIFO history is gone).
  void clear(int sensor);

  // Both sensors deliver but their samples no longer pair: the caller must say so and resync.
  bool pairing_lost() const { return drops_since_pair_ >= kDropsBeforePairingLost; }
  std::uint32_t unpaired_drops() const { return unpaired_drops_; }
  std::uint32_t overflow_drops() const { return overflow_drops_; }

 private:
  // Sensor 2's instant minus sensor 1's in a pair: at least earliest_, at most latest_.
  hal::TimeNs earliest_;
  hal::TimeNs latest_;
  std::array<FixedQueue<drv::ImuSample, kQueueCapacity>, 2> queue_;
  std::uint32_t unpaired_drops_ = 0;
  std::uint32_t overflow_drops_ = 0;
  std::uint32_t drops_since_pair_ = 0;
};

}  // namespace driftless::fw
