#include "driftless/firmware/calibration_page.hpp"

#include <cmath>
#include <cstring>
#include <type_traits>

#include "driftless/mavlink/wire.hpp"

namespace driftless::fw {

namespace {

constexpr std::uint8_t kMagic[4] = {'D', 'L', 'C', 'P'};

class Writer {
 public:
  explicit Writer(std::span<std::uint8_t> out) : out_(out) {}
  template <typename T>
  void put(T v) {
    mav::wire::put_le(out_, at_, v);
    at_ += sizeof(T);
  }
  void matrix(const Eigen::Matrix3d& m) {
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 3; ++c) put(m(r, c));
  }
  std::size_t size() const { return at_; }

 private:
  std::span<std::uint8_t> out_;
  std::size_t at_ = 0;
};

class Reader {
 public:
  explicit Reader(std::span<const std::uint8_t> in) : in_(in) {}
  template <typename T>
  T get() {
    const T v = mav::wire::get_le<T>(in_, at_);
    at_ += sizeof(T);
    if constexpr (std::is_floating_point_v<T>) finite_ = finite_ && std::isfinite(v);
    return v;
  }
  void matrix(Eigen::Matrix3d& m) {
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 3; ++c) m(r, c) = get<double>();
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
  for (const std::uint8_t m : kMagic) w.put(m);
  w.put(kCalibrationPageVersion);
  w.put(static_cast<std::uint16_t>(kCalibrationPayloadBytes));
  w.put(est::calibration_id(calibration));
  for (const est::SensorCalibration& s : calibration.sensors) {
    w.matrix(s.accel_scale_misalignment);
    w.matrix(s.gyro_scale_misalignment);
    w.matrix(s.gyro_g_sensitivity);
  }
  for (const std::optional<est::EndpointCalibration>& e : calibration.endpoints) {
    const est::EndpointCalibration value = e.value_or(est::EndpointCalibration{});
    w.put(static_cast<std::uint8_t>(e.has_value() ? 1 : 0));
    for (const double angle : value.angle_rad) w.put(angle);
    for (const Eigen::Matrix3d& r : value.sensor_to_body) w.matrix(r);
  }
  for (const std::optional<double>& sigma : calibration.landing_sigma_rad) {
    w.put(static_cast<std::uint8_t>(sigma.has_value() ? 1 : 0));
    w.put(sigma.value_or(0.0));
  }
  w.put(crc32_ieee(out.first(w.size())));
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
  if (header.get<std::uint16_t>() != kCalibrationPageVersion) {
    result.state = CalibrationPageState::bad_version;
    return result;
  }
  const std::size_t length = header.get<std::uint16_t>();
  if (length != kCalibrationPayloadBytes || page.size() < 8 + length + 4) {
    result.state = CalibrationPageState::bad_length;
    return result;
  }
  Reader crc(page.subspan(8 + length, 4));
  if (crc.get<std::uint32_t>() != crc32_ieee(page.first(8 + length))) {
    result.state = CalibrationPageState::bad_crc;
    return result;
  }
  Reader r(page.subspan(8, length));
  est::Calibration& c = result.calibration;
  const std::uint32_t stored_id = r.get<std::uint32_t>();
  for (est::SensorCalibration& s : c.sensors) {
    r.matrix(s.accel_scale_misalignment);
    r.matrix(s.gyro_scale_misalignment);
    r.matrix(s.gyro_g_sensitivity);
  }
  for (std::optional<est::EndpointCalibration>& e : c.endpoints) {
    const bool present = r.get<std::uint8_t>() != 0;
    est::EndpointCalibration value;
    for (double& angle : value.angle_rad) angle = r.get<double>();
    for (Eigen::Matrix3d& rotation : value.sensor_to_body) r.matrix(rotation);
    if (present) e = value;
  }
  for (std::optional<double>& sigma : c.landing_sigma_rad) {
    const bool present = r.get<std::uint8_t>() != 0;
    const double value = r.get<double>();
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
