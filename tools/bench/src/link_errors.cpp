#include "link_errors.hpp"

#include <fmt/format.h>

#include <atomic>
#include <cmath>
#include <mutex>
#include <random>
#include <thread>
#include <unordered_set>

#include "driftless/firmware/superloop.hpp"
#include "driftless/mavlink/crc.hpp"
#include "driftless/mavlink/dialect.hpp"
#include "driftless/mavlink/parser.hpp"
#include "driftless/mavlink/signing.hpp"
#include "driftless/runfiles/recorded_stream.hpp"
#include "driftless/sim_board/sim_board.hpp"
#include "driftless/sim_hal/scenarios.hpp"
#include "parallel_for.hpp"

namespace driftless::bench {
namespace {

using Bytes = std::vector<std::uint8_t>;

constexpr mav::SigningKey kBenchKey{
    0x3b, 0x91, 0x0e, 0x5d, 0xc2, 0x47, 0xa8, 0x16, 0xf0, 0x6c, 0x29,
    0xd4, 0x83, 0x1a, 0x75, 0xbe, 0x08, 0xe9, 0x52, 0x3f, 0xa1, 0x64,
    0xcd, 0x17, 0x9b, 0x40, 0x2e, 0xf8, 0x61, 0xb5, 0x0a, 0xd7};

class FrameCapture final : public fw::FrameSink {
public:
  void on_frame(std::span<const std::uint8_t> frame) override {
    frames.emplace_back(frame.begin(), frame.end());
  }
  std::vector<Bytes> frames;
};

// The unit's stream as it leaves the unit.
std::vector<Bytes> record_stream(std::uint64_t seed, bool signed_stream,
                                 double duration_s) {
  const auto scenario = sim::make_scenario("lab", sim::UnitPreset::datasheet);
  fw::UnitConfig config;
  if (signed_stream)
    config.link.signing_key = kBenchKey;
  simboard::SimBoard sim(scenario->unit, config, seed);
  fw::Superloop loop(sim.board(), config);
  FrameCapture capture;
  loop.set_frame_sink(&capture);
  std::string error;
  if (!loop.start(error))
    throw std::runtime_error("the simulated unit did not start: " + error);
  sim.run_until(loop, loop.boot_time() + hal::from_seconds(duration_s));
  return std::move(capture.frames);
}

std::string key_of(const Bytes &b) { return std::string(b.begin(), b.end()); }

// Reads `bytes` as driftless-recv does and counts into `row`.
void read_as_recv(const Bytes &bytes, bool signed_stream,
                  const std::unordered_set<std::string> &sent,
                  LinkErrorRow &row) {
  mav::Parser parser;
  if (signed_stream)
    parser.set_signing_key(kBenchKey);
  mav::ReplayGuard guard(0);
  const auto deliver = [&](const mav::Frame &f) {
    if (signed_stream &&
        mav::judge_signature(f, guard) != mav::SignatureVerdict::accepted) {
      ++row.refused_by_gate;
      return;
    }
    if (sent.count(key_of(run::frame_bytes(f))) != 0)
      ++row.frames_as_sent;
    else
      ++row.accepted_different;
  };
  parser.feed(std::span<const std::uint8_t>(bytes), deliver);
  parser.finish(deliver);
  row.crc_errors += parser.stats().crc_errors;
  row.signature_errors += parser.stats().signature_errors;
}

// Every bit flipped with probability `ber`: the gaps between flips are
// geometric.
Bytes with_bit_errors(const std::vector<Bytes> &frames, double ber,
                      std::uint64_t seed, LinkErrorRow &row) {
  Bytes stream;
  std::vector<std::size_t> frame_end;
  for (const Bytes &f : frames) {
    stream.insert(stream.end(), f.begin(), f.end());
    frame_end.push_back(stream.size());
  }
  std::mt19937_64 rng(seed);
  std::geometric_distribution<std::uint64_t> gap(ber);
  const std::uint64_t bits = 8 * static_cast<std::uint64_t>(stream.size());
  std::size_t frame = 0;
  std::size_t last_damaged_frame = static_cast<std::size_t>(-1);
  for (std::uint64_t bit = gap(rng); bit < bits; bit += 1 + gap(rng)) {
    stream[bit / 8] ^= static_cast<std::uint8_t>(1u << (bit % 8));
    ++row.bits_flipped;
    while (frame_end[frame] <= bit / 8)
      ++frame;
    if (frame != last_damaged_frame)
      ++row.frames_damaged;
    last_damaged_frame = frame;
  }
  return stream;
}

// Every 50th HIGHRES_IMU with a gyro bit flipped and its CRC made to match.
Bytes with_crc_matching_damage(const std::vector<Bytes> &frames,
                               LinkErrorRow &row) {
  Bytes stream;
  std::size_t highres = 0;
  for (Bytes f : frames) {
    const std::uint32_t id =
        static_cast<std::uint32_t>(f[7] | (f[8] << 8) | (f[9] << 16));
    if (id == mav::msg::HighresImu::info.id && ++highres % 50 == 0 &&
        f[1] > 24) {
      f[mav::header_length_v2 + 21] ^= 0x10;
      const std::size_t at = mav::header_length_v2 + f[1];
      mav::Crc16Mcrf4xx crc;
      crc.add(std::span<const std::uint8_t>(f).subspan(1, at - 1));
      crc.add(mav::msg::HighresImu::info.crc_extra);
      f[at] = static_cast<std::uint8_t>(crc.value() & 0xFF);
      f[at + 1] = static_cast<std::uint8_t>(crc.value() >> 8);
      ++row.frames_damaged;
    }
    stream.insert(stream.end(), f.begin(), f.end());
  }
  return stream;
}

void add(LinkErrorRow &total, const LinkErrorRow &r) {
  total.frames_sent += r.frames_sent;
  total.bytes_sent += r.bytes_sent;
  total.bits_flipped += r.bits_flipped;
  total.frames_damaged += r.frames_damaged;
  total.frames_as_sent += r.frames_as_sent;
  total.accepted_different += r.accepted_different;
  total.crc_errors += r.crc_errors;
  total.signature_errors += r.signature_errors;
  total.refused_by_gate += r.refused_by_gate;
}

std::string rate_text(double ber) { return fmt::format("BER {:.0e}", ber); }

} // namespace

std::vector<LinkErrorRow> measure_link_errors(const LinkErrorSettings &s) {
  const std::size_t conditions = s.bit_error_rates.size() + 1;
  std::vector<LinkErrorRow> rows;
  for (const bool signed_stream : {false, true}) {
    for (std::size_t c = 0; c < conditions; ++c) {
      LinkErrorRow row;
      row.condition = c < s.bit_error_rates.size()
                          ? rate_text(s.bit_error_rates[c])
                          : "damage with a matching CRC (forced)";
      row.signed_stream = signed_stream;
      rows.push_back(row);
    }
  }
  std::mutex merge;
  parallel_for(static_cast<std::size_t>(s.seeds), s.jobs, [&](std::size_t k) {
    const std::uint64_t seed = s.first_seed + static_cast<std::uint64_t>(k);
    for (const bool signed_stream : {false, true}) {
      const std::vector<Bytes> frames =
          record_stream(seed, signed_stream, s.duration_s);
      std::unordered_set<std::string> sent;
      std::uint64_t bytes = 0;
      for (const Bytes &f : frames) {
        sent.insert(key_of(f));
        bytes += f.size();
      }
      for (std::size_t c = 0; c < conditions; ++c) {
        LinkErrorRow part;
        part.frames_sent = frames.size();
        part.bytes_sent = bytes;
        const Bytes damaged =
            c < s.bit_error_rates.size()
                ? with_bit_errors(frames, s.bit_error_rates[c], seed * 7919 + c,
                                  part)
                : with_crc_matching_damage(frames, part);
        read_as_recv(damaged, signed_stream, sent, part);
        const std::lock_guard lock(merge);
        add(rows[(signed_stream ? conditions : 0) + c], part);
      }
    }
  });
  return rows;
}

std::string link_errors_markdown(const LinkErrorSettings &s,
                                 const std::vector<LinkErrorRow> &rows,
                                 const std::string &command) {
  std::string md = "# Link errors\n\n";
  md += fmt::format("`{}`\n\n", command);
  md += fmt::format(
      "The simulated unit's stream (lab, datasheet sensors, {} s per seed, {} "
      "seeds) with every bit flipped at the "
      "rate given, read as driftless-recv reads it: without a key (CRC-16 "
      "only) and with the unit's signing key "
      "(CRC-16, then the 48-bit signature, then the replay check). \"Accepted, "
      "not as sent\" is a frame that reached "
      "the run files and differs from every frame the unit sent.\n\n",
      s.duration_s, s.seeds);
  md += "| condition | stream | frames sent | bits flipped | frames damaged | "
        "frames lost | lost % | accepted, not as sent "
        "| CRC errors | signature wrong | refused (unsigned, replayed) |\n";
  md += "|---|---|---|---|---|---|---|---|---|---|---|\n";
  for (const LinkErrorRow &r : rows) {
    const std::uint64_t lost =
        r.frames_sent > r.frames_as_sent ? r.frames_sent - r.frames_as_sent : 0;
    md += fmt::format(
        "| {} | {} | {} | {} | {} | {} | {:.3f} | **{}** | {} | {} | {} |\n",
        r.condition, r.signed_stream ? "signed, read with the key" : "unsigned",
        r.frames_sent, r.bits_flipped, r.frames_damaged, lost,
        100.0 * static_cast<double>(lost) /
            static_cast<double>(std::max<std::uint64_t>(1, r.frames_sent)),
        r.accepted_different, r.crc_errors, r.signature_errors,
        r.refused_by_gate);
  }
  return md;
}

} // namespace driftless::bench
