#include "instruction_meter.hpp"

#include "driftless/estimator/geometry.hpp"
#include "driftless/mavlink/dialect.hpp"

namespace driftless::mcu {
namespace {

// ARMv7-M SysTick (B3.3): control and status, reload, current value.
volatile std::uint32_t& systick(std::uintptr_t address) { return *reinterpret_cast<volatile std::uint32_t*>(address); }
constexpr std::uintptr_t kSystCsr = 0xE000E010u;
constexpr std::uintptr_t kSystRvr = 0xE000E014u;
constexpr std::uintptr_t kSystCvr = 0xE000E018u;
constexpr std::uint32_t kEnableWithProcessorClock = 0x5u;
constexpr std::uint32_t kMask = 0x00FFFFFFu;

// Pauses the firmware's share while the simulation works.
class Inside {
 public:
  explicit Inside(SimulationTime& time) : time_(time), start_(time.ticks->now()) {}
  ~Inside() { time_.inside += time_.ticks->now() - start_; }
  Inside(const Inside&) = delete;
  Inside& operator=(const Inside&) = delete;

 private:
  SimulationTime& time_;
  std::uint64_t start_;
};

}  // namespace

TickCounter::TickCounter() {
  systick(kSystRvr) = kMask;
  systick(kSystCvr) = 0;
  systick(kSystCsr) = kEnableWithProcessorClock;
  last_ = systick(kSystCvr) & kMask;
}

std::uint64_t TickCounter::now() {
  const std::uint32_t value = systick(kSystCvr) & kMask;
  total_ += (last_ - value) & kMask;  // it counts down
  last_ = value;
  return total_;
}

double TickCounter::instructions_per_tick() {
  constexpr std::uint32_t kIterations = 1'000'000;  // two instructions each
  const std::uint64_t before = now();
  std::uint32_t count = kIterations;
  asm volatile("1: subs %0, %0, #1\n\tbne 1b" : "+r"(count) : : "cc");
  const std::uint64_t ticks = now() - before;
  return ticks > 0 ? 2.0 * kIterations / static_cast<double>(ticks) : 0.0;
}

hal::I2cStatus MeteredI2cBus::transfer(std::uint8_t address, std::span<const std::uint8_t> tx, std::span<std::uint8_t> rx) {
  const Inside inside(time_);
  return bus_.transfer(address, tx, rx);
}

hal::TimeNs MeteredClock::now() {
  const Inside inside(time_);
  return clock_.now();
}

void MeteredClock::sleep_until(hal::TimeNs deadline) {
  const Inside inside(time_);
  clock_.sleep_until(deadline);
}

hal::EdgeWait MeteredEdgeInput::wait_edge(hal::TimeNs timeout, hal::EdgeEvent& event) {
  const Inside inside(time_);
  return line_.wait_edge(timeout, event);
}

bool MeteredEdgeInput::level() {
  const Inside inside(time_);
  return line_.level();
}

namespace {

// The unit's nominal end-point rotations loaded as if a calibration had measured them.
est::EstimatorConfig with_nominal_calibration(est::EstimatorConfig config) {
  for (int sensor = 0; sensor < est::kSensorCount; ++sensor) {
    est::EndpointCalibration ends;
    ends.angle_rad = {-config.schedule.amplitude_rad, config.schedule.amplitude_rad};
    for (std::size_t end = 0; end < 2; ++end) {
      ends.sensor_to_body[end] = est::sensor_to_body<double>(config.geometry, sensor, ends.angle_rad[end]);
    }
    config.geometry.endpoints[static_cast<std::size_t>(sensor)] = ends;
  }
  config.calibration_id = 1;
  return config;
}

}  // namespace

EstimatorStepMeter::EstimatorStepMeter(const est::EstimatorConfig& config, TickCounter& ticks)
    : estimator_(config), calibrated_(with_nominal_calibration(config)), ticks_(ticks) {}

void EstimatorStepMeter::on_sample(const fw::StreamSample& sample, const fw::UnitEstimatorOutput& out) {
  using F = mav::DriftlessSampleFlags;
  const auto fresh = [&](F flag) { return (sample.sample_flags & static_cast<std::uint16_t>(flag)) != 0; };
  const bool both = fresh(F::gyro1_fresh) && fresh(F::gyro2_fresh);
  const int single = fresh(F::gyro1_fresh) ? 0 : 1;
  const fw::UnitEstimator::Sample input = est::cast_sample<fw::EstimatorScalar>(sample.input);
  std::uint64_t before = ticks_.now();
  const fw::UnitEstimatorOutput& copy = both ? estimator_.step(input) : estimator_.step_single(single, input);
  ticks_spent_ += ticks_.now() - before;
  before = ticks_.now();
  if (both) calibrated_.step(input);
  else calibrated_.step_single(single, input);
  calibrated_ticks_spent_ += ticks_.now() - before;
  ++steps_;
  if (copy.flags != out.flags || copy.gyro_radps != out.gyro_radps || copy.accel_mps2 != out.accel_mps2) agreed_ = false;
}

}  // namespace driftless::mcu
