// Failure paths: each is detected, counted in its own counter, and recovered from.
#include <gtest/gtest.h>

#include <array>

#include "driftless/sim_hal/pca9685_model.hpp"
#include "mpu6050_rig.hpp"

namespace driftless::drv {
namespace {

using test::Mpu6050Rig;
using test::RampSource;

constexpr hal::TimeNs kMs = 1'000'000;

// Something at 0x68 that is not an MPU-6050: it answers every register with `who_am_i` at
// 0x75 and records whether anyone wrote to it.
class ForeignChip final : public sim::SimI2cDevice {
 public:
  explicit ForeignChip(std::uint8_t who_am_i) : who_am_i_(who_am_i) {}
  hal::I2cStatus on_transfer(std::span<const std::uint8_t> tx, std::span<std::uint8_t> rx, hal::TimeNs) override {
    if (tx.size() > 1) ++writes;
    const std::uint8_t reg = tx.empty() ? 0 : tx[0];
    for (std::uint8_t& b : rx) b = reg == 0x75 ? who_am_i_ : 0x00;
    return hal::I2cStatus::ok;
  }
  int writes = 0;

 private:
  std::uint8_t who_am_i_;
};

TEST(DriversMpu6050Faults, InjectedNacksAreCountedAndRiddenOut) {
  RampSource source;
  Mpu6050Rig rig(source);
  Mpu6050 driver(rig.bus, rig.clock, Mpu6050Config{});
  ASSERT_TRUE(driver.bring_up(1'000'000'000));
  rig.run(driver, 100 * kMs, 10 * kMs);

  rig.bus.inject_nack(0x68, 3);
  std::vector<ImuSample> buffer(64);
  const Mpu6050::PollResult r = driver.poll(buffer);
  EXPECT_EQ(r.fault, Mpu6050Fault::bus_nack);
  EXPECT_EQ(r.samples, 0U);
  const std::vector<ImuSample> after = rig.run(driver, 200 * kMs, 10 * kMs);
  EXPECT_EQ(driver.counters().bus_nacks, 3U);  // each refused transaction counted once
  EXPECT_EQ(driver.counters().bus_errors, 0U);
  EXPECT_EQ(driver.state(), Mpu6050State::running);  // 3 < 10 consecutive failures: no reset
  EXPECT_EQ(driver.counters().resets, 1U);
  EXPECT_GT(after.size(), 30U);
  EXPECT_EQ(to_string(r.fault), "I2C not acknowledged");
}

TEST(DriversMpu6050Faults, PersistentNacksResetTheDriverWithBackOff) {
  RampSource source;
  Mpu6050Rig rig(source);
  Mpu6050 driver(rig.bus, rig.clock, Mpu6050Config{});
  ASSERT_TRUE(driver.bring_up(1'000'000'000));
  rig.bus.inject_nack(0x68, 1'000'000);
  rig.run(driver, 3'000 * kMs, 1 * kMs);
  EXPECT_NE(driver.state(), Mpu6050State::running);
  EXPECT_EQ(driver.last_fault(), Mpu6050Fault::bus_nack);
  // Doubling back-off (10 ms .. 1 s): a handful of retries in 3 s, not one per poll.
  const std::uint64_t nacks = rig.bus.stats(0x68).nacks;
  EXPECT_LT(nacks, 40U);
  EXPECT_EQ(driver.counters().bus_nacks, nacks);
  EXPECT_GE(driver.counters().resets, 1U);
}

TEST(DriversMpu6050Faults, RecoversWhenTheBusComesBack) {
  RampSource source;
  Mpu6050Rig rig(source);
  Mpu6050 driver(rig.bus, rig.clock, Mpu6050Config{});
  ASSERT_TRUE(driver.bring_up(1'000'000'000));
  // Running: 10 failed polls (count read, then the flush attempt) use 19 NACKs and send the
  // driver to back-off; identify then retries after 10, 20, 40, 80, 160, 320 ms.
  rig.bus.inject_nack(0x68, 25);
  rig.run(driver, 2'000 * kMs, 5 * kMs);
  EXPECT_EQ(driver.state(), Mpu6050State::running);
  EXPECT_EQ(driver.counters().bus_nacks, 25U);
  EXPECT_GE(driver.counters().resets, 2U);
  const std::vector<ImuSample> later = rig.run(driver, 200 * kMs, 10 * kMs);
  EXPECT_GT(later.size(), 30U);
  EXPECT_TRUE(rig.model.errors().empty()) << rig.model.describe_errors();
}

TEST(DriversMpu6050Faults, NoDeviceAtTheAddressNeverRuns) {
  sim::VirtualClock clock;
  sim::SimI2cBus bus(clock);
  Mpu6050 driver(bus, clock, Mpu6050Config{});
  EXPECT_FALSE(driver.bring_up(500 * kMs));
  EXPECT_EQ(driver.last_fault(), Mpu6050Fault::bus_nack);
  EXPECT_GE(driver.counters().bus_nacks, 3U);
  EXPECT_EQ(driver.counters().resets, 0U);  // never got past identify
}

class DriversMpu6050WrongChip : public ::testing::TestWithParam<std::uint8_t> {};

TEST_P(DriversMpu6050WrongChip, IsRefusedWithoutBeingWrittenTo) {
  sim::VirtualClock clock;
  sim::SimI2cBus bus(clock);
  ForeignChip chip(GetParam());
  bus.attach(0x68, chip, "foreign");
  Mpu6050 driver(bus, clock, Mpu6050Config{});
  EXPECT_FALSE(driver.bring_up(500 * kMs));
  EXPECT_EQ(driver.last_fault(), Mpu6050Fault::whoami_mismatch);
  EXPECT_EQ(driver.last_who_am_i(), GetParam());
  EXPECT_GE(driver.counters().whoami_mismatches, 3U);
  EXPECT_EQ(driver.counters().resets, 0U);
  EXPECT_EQ(chip.writes, 0);  // no DEVICE_RESET poked into a chip we do not know
}

// 0x70: MPU-6500 die sold on "MPU6050" boards; 0x98: another clone id; 0x00: a chip with
// nothing at 0x75.
INSTANTIATE_TEST_SUITE_P(Ids, DriversMpu6050WrongChip, ::testing::Values(0x70, 0x98, 0x00));

TEST(DriversMpu6050Faults, APca9685AtTheAddressIsRefusedWithoutBeingWrittenTo) {
  sim::VirtualClock clock;
  sim::SimI2cBus bus(clock);
  sim::Pca9685Model pwm_chip;
  bus.attach(0x68, pwm_chip, "PCA9685 strapped to 0x68");
  Mpu6050 driver(bus, clock, Mpu6050Config{});
  EXPECT_FALSE(driver.bring_up(500 * kMs));
  EXPECT_EQ(driver.last_fault(), Mpu6050Fault::whoami_mismatch);
  EXPECT_GE(driver.counters().whoami_mismatches, 1U);
  EXPECT_EQ(driver.counters().resets, 0U);
  EXPECT_EQ(bus.stats(0x68).bytes_written, bus.stats(0x68).transactions);  // register pointer only
  // The only complaint the PCA9685 has is reads of its reserved register 0x75.
  ASSERT_FALSE(pwm_chip.errors().empty());
  for (const sim::RegisterError& e : pwm_chip.errors()) {
    EXPECT_EQ(e.kind, sim::RegisterErrorKind::unknown_register_read);
    EXPECT_EQ(e.reg, 0x75);
  }
}

TEST(DriversMpu6050Faults, ForcedFifoOverflowIsCountedOnceAndFlushed) {
  RampSource source;
  Mpu6050Rig rig(source);
  Mpu6050 driver(rig.bus, rig.clock, Mpu6050Config{});
  ASSERT_TRUE(driver.bring_up(1'000'000'000));
  rig.run(driver, 100 * kMs, 10 * kMs);
  rig.model.force_fifo_overflow(rig.clock.now());
  std::vector<ImuSample> buffer(128);
  const Mpu6050::PollResult r = driver.poll(buffer);
  EXPECT_EQ(r.fault, Mpu6050Fault::fifo_overflow);
  EXPECT_EQ(r.samples, 0U);
  // The whole health-check rotation passes INT_STATUS again: no second count for one event.
  const std::vector<ImuSample> after = rig.run(driver, 500 * kMs, 10 * kMs);
  EXPECT_EQ(driver.counters().fifo_overflows, 1U);
  EXPECT_EQ(driver.counters().fifo_flushes, 1U);
  EXPECT_EQ(driver.state(), Mpu6050State::running);
  EXPECT_GT(after.size(), 80U);
}

TEST(DriversMpu6050Faults, AStarvedFifoOverflowsAndRecovers) {
  RampSource source;
  Mpu6050Rig rig(source);
  Mpu6050 driver(rig.bus, rig.clock, Mpu6050Config{});
  ASSERT_TRUE(driver.bring_up(1'000'000'000));
  rig.clock.sleep_until(rig.clock.now() + 600 * kMs);  // 120 records x 14 B > 1024 B
  EXPECT_GT(rig.model.fifo_overflows(), 0U);
  std::vector<ImuSample> buffer(128);
  EXPECT_EQ(driver.poll(buffer).fault, Mpu6050Fault::fifo_overflow);
  EXPECT_EQ(driver.counters().fifo_overflows, 1U);
  const std::vector<ImuSample> after = rig.run(driver, 200 * kMs, 10 * kMs);
  EXPECT_GT(after.size(), 30U);
  // The 600 ms without a poll is the caller's doing, not stuck data.
  EXPECT_EQ(driver.counters().stuck_data, 0U);
  EXPECT_EQ(driver.counters().resets, 1U);
}

TEST(DriversMpu6050Faults, AMisalignedFifoIsFlushed) {
  RampSource source;
  Mpu6050Rig rig(source);
  Mpu6050 driver(rig.bus, rig.clock, Mpu6050Config{});
  ASSERT_TRUE(driver.bring_up(1'000'000'000));
  rig.run(driver, 50 * kMs, 10 * kMs);
  rig.clock.sleep_until(rig.clock.now() + 20 * kMs);
  // Another bus master steals one byte: the FIFO no longer starts on a record.
  std::array<std::uint8_t, 1> stolen{};
  const std::array<std::uint8_t, 1> fifo_r_w{0x74};
  ASSERT_EQ(rig.bus.write_read(0x68, fifo_r_w, stolen), hal::I2cStatus::ok);
  std::vector<ImuSample> buffer(128);
  EXPECT_EQ(driver.poll(buffer).fault, Mpu6050Fault::fifo_misaligned);
  EXPECT_EQ(driver.counters().fifo_misalignments, 1U);
  EXPECT_EQ(driver.counters().fifo_overflows, 0U);
  const std::vector<ImuSample> after = rig.run(driver, 200 * kMs, 10 * kMs);
  EXPECT_GT(after.size(), 30U);
}

TEST(DriversMpu6050Faults, AChipResetBehindTheDriversBackIsCaughtAndReinitialised) {
  RampSource source;
  Mpu6050Rig rig(source);
  Mpu6050 driver(rig.bus, rig.clock, Mpu6050Config{});
  ASSERT_TRUE(driver.bring_up(1'000'000'000));
  rig.run(driver, 100 * kMs, 10 * kMs);
  rig.model.power_on_reset(rig.clock.now());  // brown-out: defaults, asleep, FIFO off
  // One register per 20 ms: the whole 11-slot rotation within 220 ms, so a mismatch within it.
  rig.run(driver, 300 * kMs, 10 * kMs);
  EXPECT_GE(driver.counters().config_mismatches, 1U);
  EXPECT_EQ(driver.counters().resets, 2U);
  EXPECT_EQ(driver.state(), Mpu6050State::running);
  const std::vector<ImuSample> after = rig.run(driver, 200 * kMs, 10 * kMs);
  EXPECT_GT(after.size(), 30U);
  for (const RegisterSetting& s : driver.register_table()) {
    const std::uint8_t value = rig.model.registers().get(mpu6050::reg(s.reg));
    EXPECT_EQ(value & (s.set_bits | s.clear_bits), s.set_bits);
  }
  EXPECT_TRUE(rig.model.errors().empty()) << rig.model.describe_errors();
}

TEST(DriversMpu6050Faults, StuckDataIsDetectedAndTheChipReset) {
  RampSource source;
  Mpu6050Rig rig(source);
  Mpu6050 driver(rig.bus, rig.clock, Mpu6050Config{});
  ASSERT_TRUE(driver.bring_up(1'000'000'000));
  rig.run(driver, 100 * kMs, 10 * kMs);
  rig.model.stick_data_until(rig.clock.now() + 400 * kMs);
  rig.run(driver, 300 * kMs, 10 * kMs);
  EXPECT_EQ(driver.counters().stuck_data, 1U);
  EXPECT_EQ(driver.last_fault(), Mpu6050Fault::stuck_data);
  // After the fault clears the driver is back with fresh data.
  rig.run(driver, 400 * kMs, 10 * kMs);
  const std::vector<ImuSample> after = rig.run(driver, 200 * kMs, 10 * kMs);
  EXPECT_EQ(driver.state(), Mpu6050State::running);
  EXPECT_GT(after.size(), 30U);
}

TEST(DriversMpu6050Faults, FrozenOutputRegistersAreStuckInDataReadyMode) {
  RampSource source;
  Mpu6050Rig rig(source);
  Mpu6050Config c;
  c.mode = ReadMode::data_ready;
  Mpu6050 driver(rig.bus, rig.clock, c);
  ASSERT_TRUE(driver.bring_up(1'000'000'000));
  rig.run(driver, 100 * kMs, 2 * kMs);
  rig.model.stick_data_until(rig.clock.now() + 1'000 * kMs);
  rig.run(driver, 400 * kMs, 2 * kMs);
  EXPECT_GE(driver.counters().stuck_data, 1U);
  EXPECT_GE(driver.counters().resets, 2U);
}

// Issue 15: a 0.1 s freeze was 20 fresh-looking samples. Every repeat is marked as it comes, the
// freeze is reported within stuck_sample_limit samples, and a freeze shorter than stuck_timeout
// ends when the data moves, without re-initialising the chip.
TEST(DriversMpu6050Faults, AShortFreezeIsFoundWithinAFewSamplesAndEndsWhenTheDataMoves) {
  for (const ReadMode mode : {ReadMode::data_ready, ReadMode::fifo}) {
    RampSource source;
    Mpu6050Rig rig(source);
    Mpu6050Config c;
    c.mode = mode;
    Mpu6050 driver(rig.bus, rig.clock, c);
    ASSERT_TRUE(driver.bring_up(1'000'000'000));
    rig.run(driver, 100 * kMs, 5 * kMs);
    ASSERT_FALSE(driver.data_frozen());
    const hal::TimeNs frozen_at = rig.clock.now();
    rig.model.stick_data_until(frozen_at + 100 * kMs);
    std::vector<ImuSample> buffer(128);
    hal::TimeNs found_at = 0;
    int fresh_while_frozen = 0;
    while (rig.clock.now() < frozen_at + 100 * kMs) {
      const Mpu6050::PollResult r = driver.poll(buffer);
      for (std::size_t k = 0; k < r.samples; ++k) fresh_while_frozen += buffer[k].repeats_previous ? 0 : 1;
      if (found_at == 0 && driver.data_frozen()) found_at = rig.clock.now();
      rig.clock.sleep_until(rig.clock.now() + 5 * kMs);
    }
    const char* name = mode == ReadMode::fifo ? "fifo" : "data-ready";
    ASSERT_NE(found_at, 0) << name;
    EXPECT_LE(found_at - frozen_at, static_cast<hal::TimeNs>(c.stuck_sample_limit + 1) * 5 * kMs) << name;
    EXPECT_LE(fresh_while_frozen, 1) << name << ": the sample in flight when it froze, no more";
    EXPECT_EQ(driver.counters().stuck_data, 1U) << name;
    const std::vector<ImuSample> after = rig.run(driver, 100 * kMs, 5 * kMs);
    EXPECT_FALSE(driver.data_frozen()) << name;
    EXPECT_GT(after.size(), 15U) << name;
    // The first poll after the end can come before the chip's next sample.
    for (std::size_t k = 1; k < after.size(); ++k) EXPECT_FALSE(after[k].repeats_previous) << name << " sample " << k;
    EXPECT_EQ(driver.counters().resets, 1U) << name << ": a short freeze is waited out";
  }
}

}  // namespace
}  // namespace driftless::drv
