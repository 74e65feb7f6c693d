// Cost of the firmware superloop on the simulated unit, per dual-IMU sample: the loop with the
// simulation (everything the `driftless` program does per sample, full stream encoded into a
// link that discards it), and the simulation alone driven by the same register traffic pattern
// (a driver-like FIFO read of both sensors per sample) so the difference estimates the loop's
// own cost. CPU time per item; callgrind gives the deterministic split (docs/results.md).
#include <benchmark/benchmark.h>

#include <array>
#include <string>

#include "driftless/firmware/superloop.hpp"
#include "driftless/sim_board/sim_board.hpp"
#include "driftless/sim_hal/mpu6050_registers.hpp"
#include "driftless/sim_hal/scenarios.hpp"

namespace {

using namespace driftless;

class NullLink final : public hal::ByteStream {
 public:
  hal::StreamResult write(std::span<const std::uint8_t> bytes) override { return {hal::StreamResult::Status::ok, bytes.size()}; }
  hal::StreamResult read(std::span<std::uint8_t>) override { return {hal::StreamResult::Status::would_block, 0}; }
};

// Arg: preset 0 = datasheet, 1 = ideal. One iteration = one simulated second at 200 Hz.
void BM_SuperloopWithSim(benchmark::State& state) {
  const auto preset = state.range(0) == 0 ? sim::UnitPreset::datasheet : sim::UnitPreset::ideal;
  sim::SimUnitConfig unit_config = sim::make_scenario("lab", preset)->unit;
  unit_config.truth_capacity = 16;
  const fw::UnitConfig config;
  simboard::SimBoard sim(unit_config, config, 3);
  NullLink link;
  fw::Superloop loop(sim.board(&link), config);
  std::string error;
  if (!loop.start(error)) {
    state.SkipWithError(error.c_str());
    return;
  }
  const std::uint64_t pairs_start = loop.counters().pairs;
  for (auto _ : state) sim.run_until(loop, sim.unit().clock().now() + hal::kNsPerSecond);
  const auto pairs = static_cast<double>(loop.counters().pairs - pairs_start);
  state.SetItemsProcessed(static_cast<std::int64_t>(pairs));
  state.counters["real_time_factor"] = benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_SuperloopWithSim)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

// The simulated unit alone: both MPU6050s in FIFO mode at 200 Hz, one 14-byte record (temperature, accel, gyro) read from
// each per data-ready edge (what the loop's drivers fetch), servos at rest, no estimator, no stream.
void BM_SimOnlyFifoReads(benchmark::State& state) {
  using namespace sim::mpu6050;
  sim::SimUnitConfig unit_config = sim::make_scenario("lab", sim::UnitPreset::datasheet)->unit;
  unit_config.truth_capacity = 16;
  sim::SimUnit unit(unit_config, 3);
  hal::I2cBus& bus = unit.i2c();
  for (const std::uint8_t address : {std::uint8_t{0x68}, std::uint8_t{0x69}}) {
    hal::write_register(bus, address, reg::PWR_MGMT_1, bit::DEVICE_RESET);
    hal::write_register(bus, address, reg::PWR_MGMT_1, 0x01);
    hal::write_register(bus, address, reg::CONFIG, 3);
    hal::write_register(bus, address, reg::SMPLRT_DIV, 4);
    hal::write_register(bus, address, reg::FIFO_EN, bit::TEMP_FIFO_EN | bit::XG_FIFO_EN | bit::YG_FIFO_EN | bit::ZG_FIFO_EN | bit::ACCEL_FIFO_EN);
    hal::write_register(bus, address, reg::USER_CTRL, bit::USER_FIFO_EN);
    hal::write_register(bus, address, reg::INT_ENABLE, bit::DATA_RDY);
  }
  std::array<std::uint8_t, 14> record{};
  std::array<std::uint8_t, 2> count{};
  hal::EdgeEvent event{};
  std::int64_t samples = 0;
  for (auto _ : state) {
    for (int i = 0; i < 200; ++i) {
      if (unit.data_ready(0).wait_edge(100'000'000, event) != hal::EdgeWait::edge) {
        state.SkipWithError("no data-ready edge");
        return;
      }
      for (const std::uint8_t address : {std::uint8_t{0x68}, std::uint8_t{0x69}}) {
        hal::read_registers(bus, address, reg::FIFO_COUNTH, count);
        hal::read_registers(bus, address, reg::FIFO_R_W, record);
      }
      ++samples;
    }
  }
  state.SetItemsProcessed(samples);
}
BENCHMARK(BM_SimOnlyFifoReads)->Unit(benchmark::kMillisecond);

}  // namespace
