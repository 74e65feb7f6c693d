#include "driftless/sim_hal/sim_unit.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "driftless/sim_hal/random.hpp"

namespace driftless::sim {
namespace {
// Random stream of the chips' clock offsets, apart from the physics' streams (0x100..0x6FF).
constexpr std::uint64_t kChipClockStream = 0x700;
// Streams of the spurious data-ready edges, one per line.
constexpr std::uint64_t kSpuriousEdgeStream = 0x800;

void check_index(int i, const char* what) {
  if (i != 0 && i != 1) throw std::out_of_range(std::string("SimUnit: ") + what + " index must be 0 or 1");
}
}  // namespace

// ---- TruthRing ------------------------------------------------------------------------------

TruthRing::TruthRing(std::size_t capacity) : buffer_(std::max<std::size_t>(capacity, 1)) {}

void TruthRing::push(const TruthSample& sample) {
  if (count_ == buffer_.size()) {
    head_ = (head_ + 1) % buffer_.size();
    --count_;
    ++dropped_;
  }
  buffer_[(head_ + count_) % buffer_.size()] = sample;
  ++count_;
}

const TruthSample& TruthRing::operator[](std::size_t i) const {
  if (i >= count_) throw std::out_of_range("TruthRing: index past the newest sample");
  return buffer_[(head_ + i) % buffer_.size()];
}

std::vector<TruthSample> TruthRing::drain() {
  std::vector<TruthSample> out;
  out.reserve(count_);
  for (std::size_t i = 0; i < count_; ++i) out.push_back((*this)[i]);
  head_ = 0;
  count_ = 0;
  return out;
}

// ---- SimUnit --------------------------------------------------------------------------------

std::array<double, 2> SimUnit::chip_clock_errors(const SimUnitConfig& config, std::uint64_t seed) {
  std::array<double, 2> errors{0.0, 0.0};
  if (config.clock_frequency_error) {
    errors = *config.clock_frequency_error;
  } else if (!config.identical_chip_clocks) {
    Rng rng(config.unit_seed.value_or(seed), kChipClockStream);
    errors[0] = rng.symmetric(config.max_clock_error);
    errors[1] = rng.symmetric(config.max_clock_error);
  }
  if (config.common_sample_clock) errors[1] = errors[0];
  return errors;
}

SimUnit::SimUnit(const SimUnitConfig& config, std::uint64_t seed)
    : config_(config),
      world_(std::make_unique<World>(config.world, seed, config.unit_seed)),
      bus_(clock_, config.bus),
      fault_runner_(*this),
      pwm_(config.pwm),
      truth_(config.truth_capacity) {
  for (int channel : config.servo_channel) {
    if (channel < 0 || channel >= pca9685::kChannels) {
      throw std::invalid_argument("SimUnit: servo channel must be 0..15");
    }
  }
  for (const Fault& fault : config.faults) validate(fault);
  const std::array<double, 2> clock_errors = chip_clock_errors(config, seed);
  clock_.add_device(fault_runner_);
  for (std::size_t i = 0; i < 2; ++i) {
    Mpu6050Config chip = config.imu;
    chip.sensor = static_cast<int>(i);
    chip.clock_frequency_error = clock_errors[i];
    if (config.common_sample_clock) chip.sample_grid_from_zero = true;
    imus_[i] = std::make_unique<Mpu6050Model>(*world_, chip);
    lines_[i] = std::make_unique<SimGpioLine>(clock_, config.data_ready_edges[i]);
    lines_[i]->stamp_with(&firmware_clock_);
    imus_[i]->connect_interrupt(lines_[i].get());
    spurious_edges_[i] = std::make_unique<SpuriousEdges>(*lines_[i], seed, static_cast<int>(i));
    clock_.add_device(*spurious_edges_[i]);
    clock_.add_device(*imus_[i]);
    bus_.attach(config.imu_address[i], *imus_[i], i == 0 ? "MPU6050 sensor 1" : "MPU6050 sensor 2");
  }
  bus_.attach(config.pwm_address, pwm_, "PCA9685");
  pwm_.set_output_listener([this](hal::TimeNs t) { forward_servo_pulses(t); });
  imus_[0]->set_sample_listener([this](hal::TimeNs t) {
    record_truth();
    record_chip_sample(0, t);
  });
  imus_[1]->set_sample_listener([this](hal::TimeNs t) { record_chip_sample(1, t); });
  pending_faults_ = config.faults;
  std::stable_sort(pending_faults_.begin(), pending_faults_.end(),
                   [](const Fault& a, const Fault& b) { return a.at < b.at; });
}

SimUnit::~SimUnit() = default;

Mpu6050Model& SimUnit::imu(int sensor) {
  check_index(sensor, "sensor");
  return *imus_[static_cast<std::size_t>(sensor)];
}

SimGpioLine& SimUnit::line(int sensor) {
  check_index(sensor, "sensor");
  return *lines_[static_cast<std::size_t>(sensor)];
}

void SimUnit::schedule_fault(const Fault& fault) {
  if (fault.at < clock_.now()) throw std::invalid_argument("SimUnit: fault scheduled in the past");
  validate(fault);
  // Insert after every pending fault at or before its time: equal times keep insertion order.
  const auto first_pending = pending_faults_.begin() + static_cast<std::ptrdiff_t>(next_fault_);
  const auto pos = std::upper_bound(first_pending, pending_faults_.end(), fault,
                                    [](const Fault& a, const Fault& b) { return a.at < b.at; });
  pending_faults_.insert(pos, fault);
}

hal::TimeNs SimUnit::FaultRunner::next_event_time() const {
  if (unit_.next_fault_ >= unit_.pending_faults_.size()) return kNever;
  return unit_.pending_faults_[unit_.next_fault_].at;
}

void SimUnit::FaultRunner::run_event(hal::TimeNs t) {
  const Fault fault = unit_.pending_faults_[unit_.next_fault_++];
  unit_.apply(fault, t);
}

SimUnit::SpuriousEdges::SpuriousEdges(SimGpioLine& line, std::uint64_t seed, int sensor)
    : line_(line), rng_(seed, kSpuriousEdgeStream + static_cast<std::uint64_t>(sensor)) {}

void SimUnit::SpuriousEdges::start(hal::TimeNs t, hal::TimeNs duration, double rate_hz) {
  rate_hz_ = rate_hz;
  end_ = t + duration;
  next_ = t + draw_interval();
  if (next_ >= end_) next_ = kNever;
}

// Poisson arrivals: exponential intervals, at least 1 ns apart.
hal::TimeNs SimUnit::SpuriousEdges::draw_interval() {
  const double interval_s = -std::log(1.0 - rng_.uniform()) / rate_hz_;
  return std::max<hal::TimeNs>(1, static_cast<hal::TimeNs>(interval_s * 1e9));
}

void SimUnit::SpuriousEdges::run_event(hal::TimeNs t) {
  line_.inject_spurious_edge(t);
  next_ = t + draw_interval();
  if (next_ >= end_) next_ = kNever;
}

void SimUnit::apply(const Fault& fault, hal::TimeNs t) {
  switch (fault.kind) {
    case FaultKind::bus_low: bus_.hold_low_until(t + fault.duration); break;
    case FaultKind::clock_jump: firmware_clock_.step(hal::from_seconds(fault.step_s)); break;
    case FaultKind::pwm_gone:
      pwm_.power_on_reset();  // outputs off the moment power goes
      forward_servo_pulses(t);
      bus_.make_absent_until(config_.pwm_address, t + fault.duration);
      break;
    default:
      if (fault.target == kBothTargets) {
        apply_to(fault, 0, t);
        apply_to(fault, 1, t);
      } else {
        check_index(fault.target, "fault target");
        apply_to(fault, static_cast<std::size_t>(fault.target), t);
      }
  }
  ++faults_applied_;
}

void SimUnit::apply_to(const Fault& fault, std::size_t target, hal::TimeNs t) {
  Mpu6050Model& chip = *imus_[target];
  switch (fault.kind) {
    case FaultKind::i2c_nack: bus_.inject_nack(config_.imu_address[target], fault.count); break;
    case FaultKind::sensor_reset: chip.power_on_reset(t); break;
    case FaultKind::stuck_data: chip.stick_data_until(t + fault.duration); break;
    case FaultKind::fifo_overflow: chip.force_fifo_overflow(t); break;
    case FaultKind::bus_hang: bus_.inject_hang(config_.imu_address[target], fault.duration); break;
    case FaultKind::wrong_whoami: chip.answer_who_am_i_until(fault.who_am_i, t + fault.duration); break;
    case FaultKind::register_corrupt: chip.flip_register_bits(fault.register_address, fault.xor_mask, t); break;
    case FaultKind::drdy_missing: lines_[target]->suppress_edges_until(t + fault.duration); break;
    case FaultKind::drdy_spurious: spurious_edges_[target]->start(t, fault.duration, fault.rate_hz); break;
    case FaultKind::servo_stall:
    case FaultKind::servo_stop_short:
    case FaultKind::bias_step: {
      Fault one = fault;
      one.target = static_cast<int>(target);
      world_->apply_fault(one);
      break;
    }
    case FaultKind::bus_low:
    case FaultKind::pwm_gone:
    case FaultKind::clock_jump: break;  // unit-wide: apply() handles them
  }
}

void SimUnit::forward_servo_pulses(hal::TimeNs t) {
  for (std::size_t i = 0; i < 2; ++i) {
    const double pulse = pwm_.pulse_width_s(config_.servo_channel[i]);
    if (pulse != last_pulse_s_[i]) {
      last_pulse_s_[i] = pulse;
      world_->set_servo_pulse(static_cast<int>(i), t, pulse);
    }
  }
}

void SimUnit::record_truth() {
  // Sensor 1 has just sampled, so the world stands at exactly this sample instant.
  const TruthSample sample = world_->truth();
  if (truth_sink_) truth_sink_(sample);
  else truth_.push(sample);
}

void SimUnit::record_chip_sample(std::size_t sensor, hal::TimeNs t) {
  if (!chip_sample_sink_) return;
  const std::optional<ImuInput>& ideal = imus_[sensor]->ideal_output();
  if (!ideal) return;
  chip_sample_sink_(ChipSampleTruth{static_cast<int>(sensor), hal::to_seconds(t), ideal->gyro_radps, ideal->accel_mps2});
}

}  // namespace driftless::sim
