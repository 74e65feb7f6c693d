#include "driftless/firmware/calibration_page.hpp"

#include <bit>
#include <cmath>
#include <cstring>

namespace driftless::fw {

namespace {

constexpr std::uint8_t kMagic[4] = {'D', 'L', 'C', 'P'};

class Writer {
 public:
  explicit Writer(std::span<std::uint8_t> out) : out_(out) {}
  void u8(std::uint8_t v) { out_[at_++] = v; }
  void u16(std::uint16_t v) {
    u8(static_cast<std::uint8_t>(v));
    u8(static_cast<std::uint8_t>(v >> 8));
  }
  void u32(std::uint32_t v) {
    for (int i = 0; i < 4; ++i) u8(static_cast<std::uint8_t>(v >> (8 * i)));
  }
  void f64(double v) {
    const auto bits = std::bit_cast<std::uint64_t>(v);
    for (int i = 0; i < 8; ++i) u8(static_cast<std::uint8_t>(bits >> (8 * i)));
  }
  void matrix(const Eigen::Matrix3d& m) {
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 3; ++c) f64(m(r, c));
  }
  std::size_t size() const { return at_; }

 private:
  std::span<std::uint8_t> out_;
  std::size_t at_ = 0;
};

class Reader {
 public:
  explicit Reader(std::span<const std::uint8_t> in) : in_(in) {}
  std::uint8_t u8() { return in_[at_++]; }
  std::uint16_t u16() {
    const std::uint16_t lo = u8();
    return static_cast<std::uint16_t>(lo | (static_cast<std::uint16_t>(u8()) << 8));
  }
  std::uint32_t u32() {
    std::uint32_t v = 0;
    for (int i = 0; i < 4; ++i) v |= static_cast<std::uint32_t>(u8()) << (8 * i);
    return v;
  }
  double f64() {
    std::uint64_t bits = 0;
    for (int i = 0; i < 8; ++i) bits |= static_cast<std::uint64_t>(u8()) << (8 * i);
    const double v = std::bit_cast<double>(bits);
    finite_ = finite_ && std::isfinite(v);
    return v;
  }
  void matrix(Eigen::Matrix3d& m) {
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 3; ++c) m(r, c) = f64();
  }
  bool finite() const { return finite_; }

 private:
  std::span<const std::uint8_t> in_;
  std::size_t at_ = 0;
  bool finite_ = true;
};

}  // namespace

const char* to_string(CalibrationPageState state) {
  switch (state) {
    case CalibrationPageState::not_used: return "no calibration page";
    case CalibrationPageState::loaded: return "loaded";
    case CalibrationPageState::erased: return "erased (never written)";
    case CalibrationPageState::bad_magic: return "refused: not a calibration page";
    case CalibrationPageState::bad_version: return "refused: a format version this firmware does not read";
    case CalibrationPageState::bad_length: return "refused: wrong length";
    case CalibrationPageState::bad_crc: return "refused: CRC mismatch (damaged)";
    case CalibrationPageState::bad_values: return "refused: a value not finite";
    case CalibrationPageState::id_mismatch: return "refused: the stored calibration id is not its values' id";
  }
  return "refused";
}

std::uint32_t crc32_ieee(std::span<const std::uint8_t> bytes) {
  std::uint32_t crc = 0xFFFF'FFFFu;
  for (const std::uint8_t byte : bytes) {
    crc ^= byte;
    for (int bit = 0; bit < 8; ++bit) crc = (crc >> 1) ^ (0xEDB8'8320u & (0u - (crc & 1u)));
  }
  return ~crc;
}

std::size_t encode_calibration_page(const est::Calibration& calibration, std::span<std::uint8_t> out) {
  if (out.size() < kCalibrationPageBytes) return 0;
  Writer w(out);
  for (const std::uint8_t m : kMagic) w.u8(m);
  w.u16(kCalibrationPageVersion);
  w.u16(static_cast<std::uint16_t>(kCalibrationPayloadBytes));
  w.u32(est::calibration_id(calibration));
  for (const est::SensorCalibration& s : calibration.sensors) {
    w.matrix(s.accel_scale_misalignment);
    w.matrix(s.gyro_scale_misalignment);
    w.matrix(s.gyro_g_sensitivity);
  }
  for (const std::optional<est::EndpointCalibration>& e : calibration.endpoints) {
    const est::EndpointCalibration value = e.value_or(est::EndpointCalibration{});
    w.u8(e.has_value() ? 1 : 0);
    for (const double angle : value.angle_rad) w.f64(angle);
    for (const Eigen::Matrix3d& r : value.sensor_to_body) w.matrix(r);
  }
  for (const std::optional<double>& sigma : calibration.landing_sigma_rad) {
    w.u8(sigma.has_value() ? 1 : 0);
    w.f64(sigma.value_or(0.0));
  }
  w.u32(crc32_ieee(out.first(w.size())));
  return w.size();
}

CalibrationPageRead read_calibration_page(std::span<const std::uint8_t> page) {
  CalibrationPageRead result;
  if (page.size() < 8) {
    result.state = CalibrationPageState::bad_length;
    return result;
  }
  if (page[0] == 0xFF && page[1] == 0xFF && page[2] == 0xFF && page[3] == 0xFF) {
    result.state = CalibrationPageState::erased;
    return result;
  }
  if (std::memcmp(page.data(), kMagic, sizeof kMagic) != 0) {
    result.state = CalibrationPageState::bad_magic;
    return result;
  }
  Reader header(page.subspan(4, 4));
  if (header.u16() != kCalibrationPageVersion) {
    result.state = CalibrationPageState::bad_version;
    return result;
  }
  const std::size_t length = header.u16();
  if (length != kCalibrationPayloadBytes || page.size() < 8 + length + 4) {
    result.state = CalibrationPageState::bad_length;
    return result;
  }
  Reader crc(page.subspan(8 + length, 4));
  if (crc.u32() != crc32_ieee(page.first(8 + length))) {
    result.state = CalibrationPageState::bad_crc;
    return result;
  }
  Reader r(page.subspan(8, length));
  est::Calibration& c = result.calibration;
  const std::uint32_t stored_id = r.u32();
  for (est::SensorCalibration& s : c.sensors) {
    r.matrix(s.accel_scale_misalignment);
    r.matrix(s.gyro_scale_misalignment);
    r.matrix(s.gyro_g_sensitivity);
  }
  for (std::optional<est::EndpointCalibration>& e : c.endpoints) {
    const bool present = r.u8() != 0;
    est::EndpointCalibration value;
    for (double& angle : value.angle_rad) angle = r.f64();
    for (Eigen::Matrix3d& rotation : value.sensor_to_body) r.matrix(rotation);
    if (present) e = value;
  }
  for (std::optional<double>& sigma : c.landing_sigma_rad) {
    const bool present = r.u8() != 0;
    const double value = r.f64();
    if (present) sigma = value;
  }
  if (!r.finite()) {
    result.state = CalibrationPageState::bad_values;
    return result;
  }
  c.id = est::calibration_id(c);
  if (c.id != stored_id) {
    result.state = CalibrationPageState::id_mismatch;
    return result;
  }
  result.state = CalibrationPageState::loaded;
  return result;
}

CalibrationPageState apply_calibration_page(std::span<const std::uint8_t> page, est::EstimatorConfig& config) {
  const CalibrationPageRead read = read_calibration_page(page);
  if (read.state != CalibrationPageState::loaded) return read.state;
  est::apply_calibration(read.calibration, config);
  return CalibrationPageState::loaded;
}

}  // namespace driftless::fw
