#pragma once
// driftless-bench --link-errors: the laptop link at given bit-error rates. The simulated unit's own
// stream (lab scenario) is recorded once per seed, unsigned and signed; every bit of it is then
// flipped with the given probability and the result read as driftless-recv reads it (the parser,
// and with the key its signature gate). Counted: frames lost, and frames accepted that differ
// from every frame sent. A last row forces the case CRC-16 cannot catch: damage with the CRC made
// to match.
#include <cstdint>
#include <string>
#include <vector>

namespace driftless::bench {

struct LinkErrorSettings {
  std::vector<double> bit_error_rates;
  int seeds = 10;
  std::uint64_t first_seed = 1;
  double duration_s = 300.0;
  int jobs = 2;
};

struct LinkErrorRow {
  std::string condition;  // "BER 1e-05" or the forced damage
  bool signed_stream = false;
  std::uint64_t frames_sent = 0;
  std::uint64_t bytes_sent = 0;
  std::uint64_t bits_flipped = 0;
  std::uint64_t frames_damaged = 0;      // frames with at least one flipped bit (or forced damage)
  std::uint64_t frames_as_sent = 0;      // accepted and byte for byte a frame that was sent
  std::uint64_t accepted_different = 0;  // accepted, yet no frame sent had these bytes
  std::uint64_t crc_errors = 0;
  std::uint64_t signature_errors = 0;
  std::uint64_t refused_by_gate = 0;     // unsigned, replayed or too old under the key
};

std::vector<LinkErrorRow> measure_link_errors(const LinkErrorSettings& settings);
std::string link_errors_markdown(const LinkErrorSettings& settings, const std::vector<LinkErrorRow>& rows,
                                 const std::string& command);

}  // namespace driftless::bench
