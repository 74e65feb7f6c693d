#pragma once
// What the firmware costs on the Cortex-M4F, measured in the simulated-unit image: SysTick counts
// the processor clock, and under QEMU's -icount shift=0 (one instruction per nanosecond of virtual
// time) its ticks count instructions. The simulation runs inside the board's hal calls, so the
// metered board pauses the firmware's share while the simulated chips, lines and clock work; a
// shadow estimator fed the loop's own samples measures the estimator step alone.
#include <cstdint>

#include "driftless/firmware/estimator_scalar.hpp"
#include "driftless/firmware/superloop.hpp"
#include "driftless/hal/clock.hpp"
#include "driftless/hal/gpio.hpp"
#include "driftless/hal/i2c_bus.hpp"

namespace driftless::mcu {

// SysTick as a free-running 64-bit count of processor clock ticks (read at least every 2^24 ticks).
class TickCounter {
 public:
  TickCounter();
  std::uint64_t now();
  // Instructions per tick, measured on a loop of known length (40 on mps2-an386: 25 MHz SysTick,
  // 1 GHz of instructions under -icount shift=0; otherwise the figure is meaningless).
  double instructions_per_tick();

 private:
  std::uint32_t last_ = 0;
  std::uint64_t total_ = 0;
};

// Ticks spent inside the simulation, which the wrapped hal interfaces add to while they run.
struct SimulationTime {
  TickCounter* ticks = nullptr;
  std::uint64_t inside = 0;
};

class MeteredI2cBus final : public hal::I2cBus {
 public:
  MeteredI2cBus(hal::I2cBus& bus, SimulationTime& time) : bus_(bus), time_(time) {}
  hal::I2cStatus transfer(std::uint8_t address, std::span<const std::uint8_t> tx, std::span<std::uint8_t> rx) override;
  hal::I2cCapabilities capabilities() const override { return bus_.capabilities(); }

 private:
  hal::I2cBus& bus_;
  SimulationTime& time_;
};

class MeteredClock final : public hal::MonotonicClock {
 public:
  MeteredClock(hal::MonotonicClock& clock, SimulationTime& time) : clock_(clock), time_(time) {}
  hal::TimeNs now() override;
  void sleep_until(hal::TimeNs deadline) override;

 private:
  hal::MonotonicClock& clock_;
  SimulationTime& time_;
};

class MeteredEdgeInput final : public hal::EdgeInput {
 public:
  MeteredEdgeInput(hal::EdgeInput& line, SimulationTime& time) : line_(line), time_(time) {}
  hal::EdgeWait wait_edge(hal::TimeNs timeout, hal::EdgeEvent& event) override;
  bool level() override;

 private:
  hal::EdgeInput& line_;
  SimulationTime& time_;
};

// Steps copies of the unit's estimator on each sample the loop processed, and times those steps:
// one with the loop's own configuration, whose output must match the loop's, and one as a
// calibrated unit runs (the nominal end points loaded as a calibration: the landing states, the
// gyro's view of them and the step detectors on), the configuration a board with its calibration
// page spends its time in.
class EstimatorStepMeter final : public fw::SampleObserver {
 public:
  EstimatorStepMeter(const est::EstimatorConfig& config, TickCounter& ticks);
  void on_sample(const fw::StreamSample& sample, const fw::UnitEstimatorOutput& out) override;
  std::uint64_t ticks() const { return ticks_spent_; }
  std::uint64_t calibrated_ticks() const { return calibrated_ticks_spent_; }
  std::uint64_t steps() const { return steps_; }
  // Whether the copy's output matched the loop's every time (it must: same inputs, same code).
  bool agreed() const { return agreed_; }

 private:
  fw::UnitEstimator estimator_;
  fw::UnitEstimator calibrated_;
  TickCounter& ticks_;
  std::uint64_t ticks_spent_ = 0;
  std::uint64_t calibrated_ticks_spent_ = 0;
  std::uint64_t steps_ = 0;
  bool agreed_ = true;
};

}  // namespace driftless::mcu
