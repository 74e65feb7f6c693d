#include <gtest/gtest.h>

#include <algorithm>
#include <span>
#include <vector>

#include "chip_fixture.hpp"

namespace driftless::sim {
namespace {

using namespace mpu6050;
using testing::kMs;
using testing::MpuBench;

constexpr double kG = 9.80665;

// Distinct raw values per axis so every FIFO byte says where it came from.
void distinct_axes(MpuBench& bench) {
  bench.signal.accel_mps2 = Eigen::Vector3d(0.125, 0.25, 0.5) * kG;         // 2048, 4096, 8192
  bench.signal.gyro_radps = Eigen::Vector3d(-1.0, 2.0, -3.0) * (3.14159265358979323846 / 180.0);  // -131, 262, -393
}

// As the register map asks: FIFO_RESET while FIFO_EN is 0, then FIFO_EN. FIFO_RESET self-clears.
void reset_and_enable_fifo(MpuBench& bench) {
  bench.write(reg::USER_CTRL, bit::FIFO_RESET);
  EXPECT_EQ(bench.read(reg::USER_CTRL), 0);
  bench.write(reg::USER_CTRL, bit::USER_FIFO_EN);
  EXPECT_EQ(bench.read(reg::USER_CTRL), bit::USER_FIFO_EN);
}

std::uint16_t fifo_count(MpuBench& bench) {
  const auto b = bench.read_block<2>(reg::FIFO_COUNTH);
  return static_cast<std::uint16_t>((b[0] << 8) | b[1]);
}

// Reads in chunks the adapter accepts (255 bytes), as a driver must.
std::vector<std::uint8_t> read_fifo(MpuBench& bench, std::size_t n) {
  std::vector<std::uint8_t> out(n);
  const std::array<std::uint8_t, 1> port{reg::FIFO_R_W};
  for (std::size_t done = 0; done < n;) {
    const std::size_t chunk = std::min<std::size_t>(n - done, bench.bus.capabilities().max_read_bytes);
    EXPECT_EQ(bench.bus.write_read(testing::kMpuAddress, port, std::span(out).subspan(done, chunk)),
              hal::I2cStatus::ok);
    done += chunk;
  }
  return out;
}

// The register map: FIFO_RESET "resets the FIFO buffer when set to 1 while FIFO_EN equals 0". A
// driver that sets it together with FIFO_EN keeps a full FIFO on the real chip, so on the model too.
TEST(SimChipsMpu6050Fifo, FifoResetActsOnlyWhileTheFifoIsDisabled) {
  MpuBench bench;
  bench.write(reg::SMPLRT_DIV, 9);  // 100 Hz
  bench.wake();
  bench.write(reg::FIFO_EN, bit::XG_FIFO_EN | bit::YG_FIFO_EN | bit::ZG_FIFO_EN | bit::ACCEL_FIFO_EN);
  bench.write(reg::USER_CTRL, bit::USER_FIFO_EN);
  bench.clock.sleep_until(bench.clock.now() + 50 * kMs);
  const std::uint16_t filled = fifo_count(bench);
  ASSERT_GE(filled, 12 * 4);

  bench.mpu.clear_errors();
  bench.write(reg::USER_CTRL, bit::USER_FIFO_EN | bit::FIFO_RESET);
  EXPECT_GE(fifo_count(bench), filled) << "FIFO_RESET with FIFO_EN set cleared the FIFO";
  ASSERT_EQ(bench.mpu.errors().size(), 1U) << bench.mpu.describe_errors();
  EXPECT_EQ(bench.mpu.errors()[0].kind, RegisterErrorKind::ignored_write);
  EXPECT_EQ(bench.read(reg::USER_CTRL), bit::USER_FIFO_EN);  // FIFO_RESET still self-clears

  bench.write(reg::USER_CTRL, bit::FIFO_RESET);  // FIFO_EN cleared in the same write: it resets
  EXPECT_EQ(fifo_count(bench), 0U);
}

TEST(SimChipsMpu6050Fifo, FramesFollowRegisterOrderAndCountGrowsPerSample) {
  MpuBench bench;
  distinct_axes(bench);
  bench.write(reg::CONFIG, 1);
  bench.write(reg::SMPLRT_DIV, 9);  // 100 Hz
  bench.wake();
  bench.write(reg::FIFO_EN, bit::TEMP_FIFO_EN | bit::XG_FIFO_EN | bit::YG_FIFO_EN | bit::ZG_FIFO_EN |
                                bit::ACCEL_FIFO_EN);
  reset_and_enable_fifo(bench);
  const auto before = bench.mpu.output_samples();
  bench.clock.sleep_until(bench.clock.now() + 50 * kMs);
  const auto samples = static_cast<std::size_t>(bench.mpu.output_samples() - before);
  ASSERT_EQ(samples, 5U);
  ASSERT_EQ(fifo_count(bench), 14 * samples);
  const auto registers = bench.read_block<14>(reg::ACCEL_XOUT_H);
  const auto fifo = read_fifo(bench, 14 * samples);
  for (std::size_t f = 0; f < samples; ++f) {
    for (std::size_t i = 0; i < 14; ++i) EXPECT_EQ(fifo[14 * f + i], registers[i]) << "frame " << f << " byte " << i;
  }
  EXPECT_EQ(fifo_count(bench), 0);
  EXPECT_TRUE(bench.mpu.errors().empty()) << bench.mpu.describe_errors();
}

TEST(SimChipsMpu6050Fifo, GyroOnlyFramesAreSixBytesXyz) {
  MpuBench bench;
  distinct_axes(bench);
  bench.write(reg::CONFIG, 1);
  bench.wake();
  bench.write(reg::FIFO_EN, bit::XG_FIFO_EN | bit::YG_FIFO_EN | bit::ZG_FIFO_EN);
  reset_and_enable_fifo(bench);
  bench.clock.sleep_until(bench.clock.now() + 3 * kMs);
  const std::uint16_t count = fifo_count(bench);
  ASSERT_GT(count, 0);
  EXPECT_EQ(count % 6, 0);
  const auto frame = read_fifo(bench, 6);
  EXPECT_EQ(testing::be16(frame[0], frame[1]), -131);
  EXPECT_EQ(testing::be16(frame[2], frame[3]), 262);
  EXPECT_EQ(testing::be16(frame[4], frame[5]), -393);
}

TEST(SimChipsMpu6050Fifo, OverflowDropsTheOldestBytesAndSetsTheFlag) {
  MpuBench bench;
  distinct_axes(bench);
  bench.write(reg::CONFIG, 1);
  bench.wake();
  bench.write(reg::INT_ENABLE, bit::FIFO_OFLOW);
  bench.write(reg::FIFO_EN, bit::ACCEL_FIFO_EN | bit::XG_FIFO_EN | bit::YG_FIFO_EN | bit::ZG_FIFO_EN);
  reset_and_enable_fifo(bench);
  (void)bench.read(reg::INT_STATUS);
  bench.clock.sleep_until(bench.clock.now() + 200 * kMs);  // 200 frames of 12 bytes > 1024
  EXPECT_NE(bench.read(reg::INT_STATUS) & bit::FIFO_OFLOW, 0);
  ASSERT_EQ(fifo_count(bench), 1024);
  bench.write(reg::USER_CTRL, 0);  // stop filling so the read sees one consistent snapshot
  const auto fifo = read_fifo(bench, 1024);
  // 1024 = 85 * 12 + 4: the oldest kept bytes are the tail of a frame (gyro Y low, gyro Z).
  const std::array<std::uint8_t, 12> frame = {0x08, 0x00, 0x10, 0x00, 0x20, 0x00,   // accel 2048 4096 8192
                                              0xFF, 0x7D, 0x01, 0x06, 0xFE, 0x77};  // gyro -131 262 -393
  const std::size_t first_frame = 1024 % 12;
  for (std::size_t i = 0; i < first_frame; ++i) EXPECT_EQ(fifo[i], frame[12 - first_frame + i]) << i;
  for (std::size_t i = first_frame; i < 1024; ++i) EXPECT_EQ(fifo[i], frame[(i - first_frame) % 12]) << i;
}

TEST(SimChipsMpu6050Fifo, EmptyFifoReturnsTheLastByteRead) {
  MpuBench bench;
  distinct_axes(bench);
  bench.write(reg::CONFIG, 1);
  bench.write(reg::SMPLRT_DIV, 255);
  bench.wake();
  bench.write(reg::FIFO_EN, bit::ZG_FIFO_EN);
  reset_and_enable_fifo(bench);
  bench.clock.sleep_until(bench.clock.now() + 260 * kMs);
  ASSERT_EQ(fifo_count(bench), 2);
  const auto bytes = read_fifo(bench, 4);
  EXPECT_EQ(bytes[0], 0xFE);
  EXPECT_EQ(bytes[1], 0x77);
  EXPECT_EQ(bytes[2], 0x77);  // empty: last byte again
  EXPECT_EQ(bytes[3], 0x77);
}

TEST(SimChipsMpu6050Fifo, CountLatchesOnlyWhenTheHighByteIsRead) {
  MpuBench bench;
  bench.write(reg::CONFIG, 1);
  bench.wake();
  bench.write(reg::FIFO_EN, bit::ACCEL_FIFO_EN);
  reset_and_enable_fifo(bench);
  bench.clock.sleep_until(bench.clock.now() + 10 * kMs);
  const std::uint16_t latched = fifo_count(bench);
  ASSERT_GT(latched, 0);
  bench.clock.sleep_until(bench.clock.now() + 10 * kMs);
  EXPECT_EQ(bench.read(reg::FIFO_COUNTL), latched & 0xFF);  // stale until FIFO_COUNTH is read
  EXPECT_GT(fifo_count(bench), latched);
}

TEST(SimChipsMpu6050Fifo, InjectedOverflowFillsTheFifoAtOnce) {
  MpuBench bench;
  bench.write(reg::CONFIG, 1);
  bench.write(reg::SMPLRT_DIV, 255);
  bench.wake();
  bench.write(reg::FIFO_EN, bit::ACCEL_FIFO_EN | bit::XG_FIFO_EN | bit::YG_FIFO_EN | bit::ZG_FIFO_EN);
  reset_and_enable_fifo(bench);
  bench.mpu.force_fifo_overflow(bench.clock.now());
  EXPECT_EQ(fifo_count(bench), 1024);
  EXPECT_NE(bench.read(reg::INT_STATUS) & bit::FIFO_OFLOW, 0);
}

}  // namespace
}  // namespace driftless::sim
