// The whole firmware loop through the MCP2221A backend on the system's monotonic clock, as
// `driftless --hal mcp2221` runs it: the chip model keeps the simulated unit's time level with
// the wall clock, as the uhid emulator does in the `kernel` test.
#include <gtest/gtest.h>

#include "driftless/firmware/superloop.hpp"
#include "driftless/hal/mcp2221/mcp2221_bus.hpp"
#include "driftless/hal/posix/monotonic_clock.hpp"
#include "driftless/sim_hal/sim_unit.hpp"
#include "mcp2221_chip_model.hpp"
#include "model_transport.hpp"

namespace driftless::test {
namespace {

TEST(HardwareBridgeSession, UnitTimeStartsAtBootAndTheRunEndsOnTime) {
  sim::SimUnitConfig unit_config;
  unit_config.bus.capabilities = hal::I2cCapabilities{65535, 65535, true};
  sim::SimUnit unit(unit_config, 4);
  Mcp2221ChipModel chip(unit.i2c());
  hal::posix::SystemMonotonicClock clock;
  const hal::TimeNs emulator_start = clock.now();
  chip.set_before_transfer([&] {
    const hal::TimeNs wall = clock.now() - emulator_start;
    if (wall > unit.virtual_clock().now()) unit.virtual_clock().advance_to(wall);
  });
  std::string error;
  auto bus = hal::mcp2221::Mcp2221Bus::attach(std::make_unique<ModelTransport>(chip), {}, "model", error);
  ASSERT_NE(bus, nullptr) << error;

  fw::UnitConfig config;
  fw::Board board;
  board.i2c = bus.get();
  board.clock = &clock;
  fw::Superloop loop(board, config);
  const hal::TimeNs before_start = clock.now();
  ASSERT_TRUE(loop.start(error)) << error;
  EXPECT_GE(loop.boot_time(), before_start);
  EXPECT_LE(loop.boot_time(), clock.now());

  // main()'s loop for --duration 1.
  const hal::TimeNs end = loop.boot_time() + hal::from_seconds(1.0);
  const hal::TimeNs give_up = before_start + hal::from_seconds(10.0);
  while (clock.now() < end && clock.now() < give_up) loop.iterate();
  const double unit_s = hal::to_seconds(clock.now() - loop.boot_time());
  EXPECT_GE(unit_s, 1.0);
  EXPECT_LT(unit_s, 1.5);
  // 200 Hz for a second, less the bring-up and the first FIFO fill.
  EXPECT_GT(loop.counters().pairs, 150U);
}

}  // namespace
}  // namespace driftless::test
