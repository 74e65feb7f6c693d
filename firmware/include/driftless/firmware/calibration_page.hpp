#pragma once
// A calibration as a board keeps it in a flash page (the board image's sector 1): the same
// est::Calibration as driftless-calibrate's TOML file, in a fixed binary layout with a CRC, so
// that a microcontroller reads it without a parser and refuses a damaged or foreign page.
//
//   offset  size  field
//   0       4     "DLCP"
//   4       2     format version, little-endian (kCalibrationPageVersion)
//   6       2     payload length n, little-endian
//   8       n     payload: the calibration id (u32), then per sensor C_a, C_g, G (row-major,
//                 9 doubles each), then per servo a presence byte, the two end-point angles and
//                 the two sensor-to-body rotations (2 + 18 doubles), then per servo a presence
//                 byte and the landing σ (double); all little-endian, doubles as IEEE 754 bits
//   8 + n   4     CRC-32 (IEEE 802.3, reflected 0xEDB88320) of bytes 0 … 8 + n − 1
//
// A page is loaded only when every check passes: the magic, the version, the length, the CRC,
// finite values, and the id recomputed from the values equal to the one stored (as the TOML
// loader checks it). An erased page (its first bytes 0xFF) is not an error: no page was written.
#include <cstddef>
#include <cstdint>
#include <span>

#include "driftless/estimator/calibration.hpp"
#include "driftless/estimator/estimator_config.hpp"

namespace driftless::fw {

inline constexpr std::uint16_t kCalibrationPageVersion = 1;
// The payload's size, and the whole page's: header, payload, CRC.
inline constexpr std::size_t kCalibrationPayloadBytes = 4 + 2 * 27 * 8 + 2 * (1 + 20 * 8) + 2 * (1 + 8);
inline constexpr std::size_t kCalibrationPageBytes = 8 + kCalibrationPayloadBytes + 4;

// What became of the page; DRIFTLESS_STATUS.calibration_page carries it (DRIFTLESS_CALIBRATION_PAGE).
enum class CalibrationPageState : std::uint8_t {
  not_used = 0,       // this unit has no calibration page (a Linux board, the simulated unit)
  loaded = 1,         // the page's calibration is in use
  erased = 2,         // the page was never written: the unit runs uncalibrated
  bad_magic = 3,      // refused: not a calibration page
  bad_version = 4,    // refused: a format version this firmware does not read
  bad_length = 5,     // refused: the length does not fit the page or the format
  bad_crc = 6,        // refused: damaged
  bad_values = 7,     // refused: a value not finite
  id_mismatch = 8,    // refused: the stored id is not the values' id
};
const char* to_string(CalibrationPageState state);

struct CalibrationPageRead {
  CalibrationPageState state = CalibrationPageState::erased;
  est::Calibration calibration;  // meaningful only when state is loaded
};

// The page's bytes for `calibration` (its id is recomputed), or 0 when `out` is too small.
std::size_t encode_calibration_page(const est::Calibration& calibration, std::span<std::uint8_t> out);
// Reads a page from the bytes where it lies (a flash sector, a file); never allocates.
CalibrationPageRead read_calibration_page(std::span<const std::uint8_t> page);

// What a board does at start: reads the page and, when it loads, applies its calibration to
// `config`; any other outcome leaves `config` as it was, uncalibrated. Returns the outcome for the
// stream. The estimator's plausibility checks (est::validate) ran when the page was made, on the
// calibration file (driftless-calibration-page refuses a file they refuse), and the id ties the
// page to exactly those values; they are not linked into the board image, whose flash they would
// nearly double (their messages format numbers).
CalibrationPageState apply_calibration_page(std::span<const std::uint8_t> page, est::EstimatorConfig& config);

// CRC-32 (IEEE 802.3), as zlib's crc32() computes it.
std::uint32_t crc32_ieee(std::span<const std::uint8_t> bytes);

}  // namespace driftless::fw
