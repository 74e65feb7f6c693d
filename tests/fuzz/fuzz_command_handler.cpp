// The firmware's command path: bytes from the link, in chunks of the sizes the input's first byte
// chooses, through CommandHandler::poll. Checked: every COMMAND_LONG the link carried (found by an
// independent parser on the same bytes) is answered by exactly one COMMAND_ACK to its sender when
// it is addressed to us, and only counted otherwise; ACKs are valid frames; accepted ACKs are the
// applied commands; a decimation reaches the unit only when it is a whole number in its range.
#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "driftless/firmware/command_handler.hpp"
#include "driftless/firmware/stream_publisher.hpp"
#include "driftless/firmware/unit_config.hpp"
#include "driftless/mavlink/dialect.hpp"
#include "fuzz_check.hpp"

namespace {

using namespace driftless;

constexpr std::uint8_t kSystemId = 1;
constexpr std::uint8_t kComponentId = 191;

// The link: hands out the input in chunks, then would-block (as a quiet serial port does).
class ScriptedLink final : public hal::ByteStream {
 public:
  ScriptedLink(std::span<const std::uint8_t> bytes, std::size_t chunk) : bytes_(bytes), chunk_(chunk) {}
  hal::StreamResult write(std::span<const std::uint8_t> bytes) override {
    return {hal::StreamResult::Status::ok, bytes.size()};
  }
  hal::StreamResult read(std::span<std::uint8_t> buffer) override {
    const std::size_t n = std::min({chunk_, buffer.size(), bytes_.size() - at_});
    if (n == 0) return {hal::StreamResult::Status::would_block, 0};
    std::copy_n(bytes_.begin() + static_cast<std::ptrdiff_t>(at_), n, buffer.begin());
    at_ += n;
    return {hal::StreamResult::Status::ok, n};
  }
  [[nodiscard]] bool drained() const { return at_ == bytes_.size(); }

 private:
  std::span<const std::uint8_t> bytes_;
  std::size_t chunk_;
  std::size_t at_ = 0;
};

class RecordingTarget final : public fw::CommandTarget {
 public:
  void set_rotation_enabled(bool enabled) override { rotation_ = enabled; }
  void reset_filter() override { ++resets_; }
  bool set_stream_rates(const fw::StreamRates& rates) override {
    FUZZ_CHECK(rates.highres_decimation >= 0 && rates.highres_decimation <= 255, "HIGHRES_IMU decimation in range");
    FUZZ_CHECK(rates.raw_decimation >= 0 && rates.raw_decimation <= 65535, "raw decimation in range");
    FUZZ_CHECK(rates.bias_decimation >= 0 && rates.bias_decimation <= 65535, "bias decimation in range");
    // The unit refuses what its link cannot carry; stand in for that with a simple rule.
    if (rates.highres_decimation == 0 && rates.raw_decimation == 0) return false;
    rates_ = rates;
    return true;
  }
  fw::StreamRates stream_rates() const override { return rates_; }

 private:
  bool rotation_ = true;
  int resets_ = 0;
  fw::StreamRates rates_;
};

class AckCollector final : public fw::FrameSink {
 public:
  void on_frame(std::span<const std::uint8_t> frame) override {
    std::size_t frames = 0;
    parser_.feed(frame, [&](const mav::Frame& f) {
      ++frames;
      const auto ack = mav::decode<mav::msg::CommandAck>(f);
      FUZZ_CHECK(ack.has_value(), "the handler sends only COMMAND_ACK");
      acks.push_back(*ack);
    });
    FUZZ_CHECK(frames == 1, "each frame the handler sends is one valid frame");
  }
  std::vector<mav::msg::CommandAck> acks;

 private:
  mav::Parser parser_;
};

bool for_us(const mav::msg::CommandLong& c) {
  return (c.target_system == 0 || c.target_system == kSystemId) &&
         (c.target_component == 0 || c.target_component == kComponentId);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  const std::size_t chunk = 1 + data[0] % 64;
  const std::span<const std::uint8_t> bytes(data + 1, size - 1);

  fw::UnitConfig config;
  config.link.system_id = kSystemId;
  config.link.component_id = kComponentId;
  fw::StreamPublisher publisher(config, nullptr);
  AckCollector sink;
  publisher.set_sink(&sink);
  RecordingTarget target;
  fw::CommandHandler handler(kSystemId, kComponentId);
  ScriptedLink link(bytes, chunk);
  while (!link.drained()) handler.poll(link, target, publisher);

  // What the link carried, read independently in one piece.
  mav::Parser reference;
  std::vector<mav::Frame> commands;
  std::uint32_t addressed = 0;
  std::uint32_t elsewhere = 0;
  reference.feed(bytes, [&](const mav::Frame& f) {
    const auto command = mav::decode<mav::msg::CommandLong>(f);
    if (!command) return;
    mav::PayloadBuffer repacked{};
    command->pack(repacked);
    FUZZ_CHECK(std::equal(repacked.begin(), repacked.begin() + mav::msg::CommandLong::info.max_payload_length,
                          f.payload.begin()),
               "COMMAND_LONG unpacks and packs back to the bytes received");
    if (for_us(*command)) {
      ++addressed;
      commands.push_back(f);
    } else {
      ++elsewhere;
    }
  });
  FUZZ_CHECK(reference.stats().frames_ok == handler.parser_stats().frames_ok,
             "chunked reads deliver the frames one read would");
  const fw::CommandCounters& counters = handler.counters();
  FUZZ_CHECK(counters.not_for_us == elsewhere, "commands for others are counted, not acted on");
  FUZZ_CHECK(counters.applied + counters.refused == addressed, "every command for us is applied or refused");
  FUZZ_CHECK(sink.acks.size() == addressed, "every command for us is answered once");
  std::uint32_t accepted = 0;
  for (std::size_t i = 0; i < sink.acks.size(); ++i) {
    const auto& ack = sink.acks[i];
    const auto command = mav::decode<mav::msg::CommandLong>(commands[i]);
    FUZZ_CHECK(ack.command == command->command, "the ACK names the command it answers");
    FUZZ_CHECK(ack.target_system == commands[i].system_id && ack.target_component == commands[i].component_id,
               "the ACK goes to the sender");
    if (ack.result == static_cast<std::uint8_t>(mav::MavResult::accepted)) ++accepted;
  }
  FUZZ_CHECK(accepted == counters.applied, "accepted ACKs are the applied commands");
  return 0;
}
