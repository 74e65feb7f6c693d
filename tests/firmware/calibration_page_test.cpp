// The calibration page a board keeps in flash: written, read back bit for bit, and every damage a
// page can take refused with its reason, never loaded as a calibration it is not.
#include "driftless/firmware/calibration_page.hpp"

#include <gtest/gtest.h>

#include <array>
#include <cstring>
#include <vector>

namespace driftless::fw {
namespace {

est::Calibration example() {
  est::Calibration c;
  for (std::size_t i = 0; i < 2; ++i) {
    const double k = static_cast<double>(i + 1);
    c.sensors[i].accel_scale_misalignment << 1.0 + 0.01 * k, 0.002, -0.001, 0.002, 0.99, 0.003, -0.001, 0.003, 1.004;
    c.sensors[i].gyro_scale_misalignment << 1.02, 0.01 * k, 0.0, -0.01, 0.97, 0.004, 0.002, -0.003, 1.0 + 1.0 / 3.0 * 0.01;
    c.sensors[i].gyro_g_sensitivity = Eigen::Matrix3d::Constant(1.7e-4 / k);
  }
  est::EndpointCalibration ends;
  ends.angle_rad = {-1.5717963267948966, 1.5714963267948966};
  const Eigen::Vector3d axis = Eigen::Vector3d(0.01, 0.02, 1.0).normalized();
  ends.sensor_to_body[0] = Eigen::AngleAxisd(-1.55, axis).toRotationMatrix();
  ends.sensor_to_body[1] = Eigen::AngleAxisd(1.6, axis).toRotationMatrix();
  c.endpoints[0] = ends;  // servo 2's end points left nominal
  c.landing_sigma_rad = {0.0021, std::nullopt};
  c.id = est::calibration_id(c);
  return c;
}

std::vector<std::uint8_t> page_of(const est::Calibration& c) {
  std::vector<std::uint8_t> page(16 * 1024, 0xFF);  // a whole erased sector with the page at its start
  EXPECT_EQ(encode_calibration_page(c, page), kCalibrationPageBytes);
  return page;
}

TEST(FirmwareCalibrationPage, Crc32IsTheIeeeOne) {
  const char* check = "123456789";
  EXPECT_EQ(crc32_ieee(std::span(reinterpret_cast<const std::uint8_t*>(check), 9)), 0xCBF43926u) << "the standard check value";
}

TEST(FirmwareCalibrationPage, ReadsBackTheCalibrationBitForBit) {
  const est::Calibration c = example();
  const CalibrationPageRead read = read_calibration_page(page_of(c));
  ASSERT_EQ(read.state, CalibrationPageState::loaded) << to_string(read.state);
  EXPECT_EQ(read.calibration.id, c.id);
  for (std::size_t i = 0; i < 2; ++i) {
    EXPECT_EQ(read.calibration.sensors[i].accel_scale_misalignment, c.sensors[i].accel_scale_misalignment);
    EXPECT_EQ(read.calibration.sensors[i].gyro_scale_misalignment, c.sensors[i].gyro_scale_misalignment);
    EXPECT_EQ(read.calibration.sensors[i].gyro_g_sensitivity, c.sensors[i].gyro_g_sensitivity);
    EXPECT_EQ(read.calibration.endpoints[i].has_value(), c.endpoints[i].has_value());
    EXPECT_EQ(read.calibration.landing_sigma_rad[i], c.landing_sigma_rad[i]);
  }
  EXPECT_EQ(read.calibration.endpoints[0]->sensor_to_body[1], c.endpoints[0]->sensor_to_body[1]);
  EXPECT_EQ(read.calibration.endpoints[0]->angle_rad, c.endpoints[0]->angle_rad);
}

TEST(FirmwareCalibrationPage, AnErasedPageIsNoPageAndAShortBufferIsRefused) {
  std::vector<std::uint8_t> erased(16 * 1024, 0xFF);
  EXPECT_EQ(read_calibration_page(erased).state, CalibrationPageState::erased);
  std::array<std::uint8_t, 16> small{};
  EXPECT_EQ(encode_calibration_page(example(), small), 0u);
  const std::vector<std::uint8_t> page = page_of(example());
  EXPECT_EQ(read_calibration_page(std::span(page).first(kCalibrationPageBytes - 1)).state, CalibrationPageState::bad_length);
}

// Every single bit flipped anywhere in the page: refused, and never loaded.
TEST(FirmwareCalibrationPage, EveryFlippedBitIsRefused) {
  const std::vector<std::uint8_t> good = page_of(example());
  int refused_by_crc = 0;
  for (std::size_t byte = 0; byte < kCalibrationPageBytes; ++byte) {
    for (int bit = 0; bit < 8; ++bit) {
      std::vector<std::uint8_t> bad = good;
      bad[byte] ^= static_cast<std::uint8_t>(1u << bit);
      const CalibrationPageState state = read_calibration_page(bad).state;
      ASSERT_NE(state, CalibrationPageState::loaded) << "byte " << byte << " bit " << bit;
      if (state == CalibrationPageState::bad_crc) ++refused_by_crc;
    }
  }
  EXPECT_GT(refused_by_crc, static_cast<int>(8 * (kCalibrationPageBytes - 12))) << "past the header, the CRC refuses";
}

TEST(FirmwareCalibrationPage, NamesWhyAPageIsRefused) {
  const est::Calibration c = example();
  std::vector<std::uint8_t> page = page_of(c);
  const auto reseal = [](std::vector<std::uint8_t>& p) {
    const std::uint32_t crc = crc32_ieee(std::span(p).first(kCalibrationPageBytes - 4));
    for (int i = 0; i < 4; ++i) p[kCalibrationPageBytes - 4 + static_cast<std::size_t>(i)] = static_cast<std::uint8_t>(crc >> (8 * i));
  };
  std::vector<std::uint8_t> other = page;
  std::memcpy(other.data(), "DLCQ", 4);
  EXPECT_EQ(read_calibration_page(other).state, CalibrationPageState::bad_magic);
  other = page;
  other[4] = 2;
  EXPECT_EQ(read_calibration_page(other).state, CalibrationPageState::bad_version);
  other = page;
  other[6] = static_cast<std::uint8_t>(other[6] + 8);
  EXPECT_EQ(read_calibration_page(other).state, CalibrationPageState::bad_length);
  // A value changed and the CRC made to match, as a tool with a bug would: the id says no.
  other = page;
  other[8 + 4 + 3] ^= 0x01;  // a low bit of C_a(0,0) of sensor 1
  reseal(other);
  EXPECT_EQ(read_calibration_page(other).state, CalibrationPageState::id_mismatch);
  // A NaN written with a matching CRC.
  other = page;
  for (int i = 0; i < 8; ++i) other[8 + 4 + static_cast<std::size_t>(i)] = 0xFF;
  reseal(other);
  EXPECT_EQ(read_calibration_page(other).state, CalibrationPageState::bad_values);
}

TEST(FirmwareCalibrationPage, AppliesALoadedPageAndNothingElse) {
  est::EstimatorConfig config;
  const est::Calibration c = example();
  EXPECT_EQ(apply_calibration_page(page_of(c), config), CalibrationPageState::loaded);
  EXPECT_EQ(config.calibration_id, c.id);
  est::EstimatorConfig untouched;
  std::vector<std::uint8_t> erased(64, 0xFF);
  EXPECT_EQ(apply_calibration_page(erased, untouched), CalibrationPageState::erased);
  std::vector<std::uint8_t> damaged = page_of(c);
  damaged[100] ^= 0x10;
  EXPECT_EQ(apply_calibration_page(damaged, untouched), CalibrationPageState::bad_crc);
  EXPECT_EQ(untouched.calibration_id, 0u) << "a refused page leaves the unit uncalibrated";
}

}  // namespace
}  // namespace driftless::fw
