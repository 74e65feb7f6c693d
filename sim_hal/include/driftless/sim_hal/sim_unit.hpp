#pragma once
// The whole simulated DriftLess unit behind the hal/ interfaces: a virtual clock, one I2C bus
// with two MPU6050s (0x68 = sensor 1, 0x69 = sensor 2) and a PCA9685 (0x40) driving the two
// servos, the two data-ready lines, the physics World, and a fault script run at its times.
// Firmware and drivers see only i2c(), clock() and data_ready(); the ground truth recorded at
// sensor 1's sample instants is for tests, benchmarks and the --truth writer only.
#include <array>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <vector>

#include "driftless/sim_hal/calibration_truth.hpp"
#include "driftless/sim_hal/fault_script.hpp"
#include "driftless/sim_hal/firmware_clock.hpp"
#include "driftless/sim_hal/mpu6050_model.hpp"
#include "driftless/sim_hal/pca9685_model.hpp"
#include "driftless/sim_hal/random.hpp"
#include "driftless/sim_hal/sim_gpio_line.hpp"
#include "driftless/sim_hal/sim_i2c_bus.hpp"
#include "driftless/sim_hal/truth.hpp"
#include "driftless/sim_hal/virtual_clock.hpp"
#include "driftless/sim_hal/world.hpp"
#include "driftless/sim_hal/world_config.hpp"

namespace driftless::sim {

struct SimUnitConfig {
  WorldConfig world;
  SimI2cBusConfig bus;
  std::array<std::uint8_t, 2> imu_address = {0x68, 0x69};  // AD0 low, AD0 high
  std::uint8_t pwm_address = 0x40;
  std::array<int, 2> servo_channel = {0, 1};  // PCA9685 channel driving servo 1, servo 2
  Mpu6050Config imu;                          // template; sensor index and clock error set per chip
  // Two real parts never run in lock-step: each chip's clock is off by a seeded uniform amount
  // within ±max_clock_error, unless identical_chip_clocks makes both exactly nominal, or
  // clock_frequency_error pins them.
  double max_clock_error = 1e-3;
  bool identical_chip_clocks = false;
  std::optional<std::array<double, 2>> clock_frequency_error;
  // Experiment switch: both chips on one sample clock (chip 1's frequency error, whichever of
  // the above chose it, for both) with their ticks on one grid from t = 0
  // (Mpu6050Config::sample_grid_from_zero), so every output sample of one chip is taken at the
  // same instant as one of the other's.
  bool common_sample_clock = false;
  // Unset: the run seed draws everything. Set: it draws the unit's fixed parameters (sensor
  // errors, servo end-point offsets, chip clock errors) while the run seed draws noise, in-run
  // bias walks and servo repeatability, so a calibration run and a later run with another
  // seed are the same unit (see World's constructor).
  std::optional<std::uint64_t> unit_seed;
  Pca9685Config pwm;
  std::array<EdgeSelect, 2> data_ready_edges = {EdgeSelect::rising, EdgeSelect::rising};
  std::size_t truth_capacity = 1 << 16;  // samples kept in the ring when no sink is set
  FaultScript faults;
};

// A bounded ring of truth samples: the oldest are dropped (and counted) when it is full.
class TruthRing {
 public:
  explicit TruthRing(std::size_t capacity);
  void push(const TruthSample& sample);
  std::size_t size() const { return count_; }
  const TruthSample& operator[](std::size_t i) const;  // 0 = oldest kept
  std::vector<TruthSample> drain();
  std::uint64_t dropped() const { return dropped_; }

 private:
  std::vector<TruthSample> buffer_;
  std::size_t head_ = 0;
  std::size_t count_ = 0;
  std::uint64_t dropped_ = 0;
};

class SimUnit {
 public:
  SimUnit(const SimUnitConfig& config, std::uint64_t seed);
  SimUnit(const SimUnit&) = delete;
  SimUnit& operator=(const SimUnit&) = delete;
  ~SimUnit();

  // What firmware and drivers get.
  hal::I2cBus& i2c() { return bus_; }
  hal::MonotonicClock& clock() { return firmware_clock_; }
  hal::EdgeInput& data_ready(int sensor) { return line(sensor); }

  // Tests, benchmarks and the truth writer.
  VirtualClock& virtual_clock() { return clock_; }
  SimI2cBus& bus() { return bus_; }
  const SimI2cBus& bus() const { return bus_; }
  Mpu6050Model& imu(int sensor);
  Pca9685Model& pwm() { return pwm_; }
  World& world() { return *world_; }
  const World& world() const { return *world_; }
  // The true calibration-relevant parameters (calibration_truth.hpp).
  UnitCalibrationTruth calibration_truth() const { return sim::calibration_truth(*world_); }
  SimGpioLine& line(int sensor);
  const TruthRing& truth() const { return truth_; }
  std::vector<TruthSample> drain_truth() { return truth_.drain(); }
  // With a sink set, every truth sample goes to it instead of the ring.
  void set_truth_sink(std::function<void(const TruthSample&)> sink) { truth_sink_ = std::move(sink); }
  // Each chip's output samples, as each is taken (ChipSampleTruth); nothing is kept without a sink.
  void set_chip_sample_sink(std::function<void(const ChipSampleTruth&)> sink) { chip_sample_sink_ = std::move(sink); }
  // Adds a fault while running (it must not lie in the past).
  void schedule_fault(const Fault& fault);
  std::size_t faults_applied() const { return faults_applied_; }
  const SimUnitConfig& config() const { return config_; }

 private:
  // Runs the fault script in time order, ahead of any chip event at the same instant.
  class FaultRunner final : public ClockedDevice {
   public:
    explicit FaultRunner(SimUnit& unit) : unit_(unit) {}
    hal::TimeNs next_event_time() const override;
    void run_event(hal::TimeNs t) override;

   private:
    SimUnit& unit_;
  };

  // Edges on a data-ready line that no sample raised, at random instants (drdy_spurious).
  class SpuriousEdges final : public ClockedDevice {
   public:
    SpuriousEdges(SimGpioLine& line, std::uint64_t seed, int sensor);
    void start(hal::TimeNs t, hal::TimeNs duration, double rate_hz);
    hal::TimeNs next_event_time() const override { return next_; }
    void run_event(hal::TimeNs t) override;

   private:
    hal::TimeNs draw_interval();
    SimGpioLine& line_;
    Rng rng_;
    hal::TimeNs next_ = kNever;
    hal::TimeNs end_ = 0;
    double rate_hz_ = 0.0;
  };

  void apply(const Fault& fault, hal::TimeNs t);
  void apply_to(const Fault& fault, std::size_t target, hal::TimeNs t);
  void forward_servo_pulses(hal::TimeNs t);
  void record_truth();
  void record_chip_sample(std::size_t sensor, hal::TimeNs t);
  static std::array<double, 2> chip_clock_errors(const SimUnitConfig& config, std::uint64_t seed);

  SimUnitConfig config_;
  VirtualClock clock_;
  FirmwareClock firmware_clock_{clock_};
  std::unique_ptr<World> world_;
  SimI2cBus bus_;
  FaultRunner fault_runner_;
  std::array<std::unique_ptr<Mpu6050Model>, 2> imus_;
  Pca9685Model pwm_;
  std::array<std::unique_ptr<SimGpioLine>, 2> lines_;
  std::array<std::unique_ptr<SpuriousEdges>, 2> spurious_edges_;
  std::vector<Fault> pending_faults_;  // sorted by time, stable for equal times
  std::size_t next_fault_ = 0;
  std::size_t faults_applied_ = 0;
  std::array<double, 2> last_pulse_s_ = {-1.0, -1.0};
  TruthRing truth_;
  std::function<void(const TruthSample&)> truth_sink_;
  std::function<void(const ChipSampleTruth&)> chip_sample_sink_;
};

}  // namespace driftless::sim
