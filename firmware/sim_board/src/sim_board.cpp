#include "driftless/sim_board/sim_board.hpp"

#include "driftless/firmware/superloop.hpp"

namespace driftless::simboard {

sim::SimUnitConfig configured_unit(sim::SimUnitConfig unit, const fw::UnitConfig& config) {
  for (std::size_t i = 0; i < 2; ++i) {
    unit.world.mounts[i].axis_b = config.estimator.geometry.axis[i];
    unit.world.mounts[i].mounting = config.estimator.geometry.mounting[i];
    unit.servo_channel[i] = config.servo.channel[i];
  }
  unit.imu_address = config.imu.address;
  unit.pwm_address = config.servo.pca9685_address;
  return unit;
}

namespace {

sim::SimUnitConfig composed(const sim::SimUnitConfig& unit, const fw::UnitConfig& config,
                            const std::function<void(sim::SimUnitConfig&)>& rewire) {
  sim::SimUnitConfig c = configured_unit(unit, config);
  if (rewire) rewire(c);
  return c;
}

}  // namespace

SimBoard::SimBoard(const sim::SimUnitConfig& unit, const fw::UnitConfig& config, std::uint64_t seed,
                   const std::function<void(sim::SimUnitConfig&)>& rewire)
    : unit_(composed(unit, config, rewire), seed) {}

fw::Board SimBoard::board(hal::ByteStream* link) {
  fw::Board b;
  b.i2c = &unit_.i2c();
  b.clock = &unit_.clock();
  b.data_ready = {&unit_.data_ready(0), &unit_.data_ready(1)};
  b.link = link;
  // A fixed wall time (2026-01-01 00:00 UTC) at the unit's start keeps signed streams reproducible.
  b.unix_usec_at_clock_zero = 1'767'225'600'000'000;
  return b;
}

void SimBoard::add_truth_sink(TruthSink sink) {
  sinks_.push_back(std::move(sink));
  if (sinks_.size() == 1) {
    unit_.set_truth_sink([this](const sim::TruthSample& t) {
      for (const TruthSink& s : sinks_) s(t);
    });
  }
}

std::array<sim::I2cDeviceStats, 3> SimBoard::chip_traffic() const {
  const sim::SimUnitConfig& c = unit_.config();
  return {unit_.bus().stats(c.imu_address[0]), unit_.bus().stats(c.imu_address[1]), unit_.bus().stats(c.pwm_address)};
}

void SimBoard::run_until(fw::Superloop& loop, hal::TimeNs end) {
  while (unit_.clock().now() < end) loop.iterate();
}

}  // namespace driftless::simboard
