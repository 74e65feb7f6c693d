// Writes a MAVLink stream with our encoder plus a JSON file of what was sent, for the independent
// decoder check (node_decode_check.cjs, run by the MavlinkNodeDecode test).
//
//   mavlink_node_fixture OUT_DIR                   ->  OUT_DIR/stream.bin, OUT_DIR/expected.json
//   mavlink_node_fixture OUT_DIR --from-tlog FILE [--signing-key-hex HEX]  ->  the same for the
//     frames a recording holds (the firmware's own stream: the values it sent are read back with
//     our decoder, whose bytes the published-frame tests pin down); with the key, expected.json
//     names it and node-mavlink must find every frame signed with it.
#include <fmt/format.h>

#include <cstdio>
#include <fstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "driftless/mavlink/dialect.hpp"
#include "driftless/mavlink/encoder.hpp"
#include "driftless/recording/tlog.hpp"

namespace {

using namespace driftless::mav;

// Nine significant digits identify a float exactly, so the checker can compare with Math.fround.
std::string json_float(float value) { return fmt::format("{:.9g}", value); }

std::string heartbeat_json(const msg::Heartbeat& m) {
  return fmt::format(
      R"({{"type": {}, "autopilot": {}, "base_mode": {}, "custom_mode": {}, "system_status": {}, "mavlink_version": {}}})",
      m.type, m.autopilot, m.base_mode, m.custom_mode, m.system_status, m.mavlink_version);
}

std::string highres_json(const msg::HighresImu& m) {
  return fmt::format(
      R"({{"time_usec": "{}", "xacc": {}, "yacc": {}, "zacc": {}, "xgyro": {}, "ygyro": {}, "zgyro": {}, )"
      R"("xmag": {}, "ymag": {}, "zmag": {}, "abs_pressure": {}, "diff_pressure": {}, "pressure_alt": {}, )"
      R"("temperature": {}, "fields_updated": {}, "id": {}}})",
      m.time_usec, json_float(m.xacc), json_float(m.yacc), json_float(m.zacc), json_float(m.xgyro),
      json_float(m.ygyro), json_float(m.zgyro), json_float(m.xmag), json_float(m.ymag), json_float(m.zmag),
      json_float(m.abs_pressure), json_float(m.diff_pressure), json_float(m.pressure_alt), json_float(m.temperature),
      m.fields_updated, m.id);
}

class Fixture {
 public:
  // A frame exactly as recorded.
  void add_recorded(const std::vector<std::uint8_t>& bytes, const Frame& frame) {
    std::string fields = "null";
    if (auto h = decode<msg::Heartbeat>(frame)) fields = heartbeat_json(*h);
    if (auto m = decode<msg::HighresImu>(frame)) fields = highres_json(*m);
    stream_.insert(stream_.end(), bytes.begin(), bytes.end());
    records_.push_back(fmt::format(R"({{"msgid": {}, "seq": {}, "sysid": {}, "compid": {}, "fields": {}}})", frame.message_id,
                                   frame.sequence, frame.system_id, frame.component_id, fields));
  }

  template <typename Message>
  void add(Encoder& encoder, const Message& message, const std::string& fields_json) {
    std::vector<std::uint8_t> frame(max_frame_length_v2);
    const std::uint8_t sequence = encoder.next_sequence();
    frame.resize(encoder.encode(message, frame));
    if (frame.empty()) throw std::runtime_error("frame did not fit");
    stream_.insert(stream_.end(), frame.begin(), frame.end());
    records_.push_back(fmt::format(R"({{"msgid": {}, "seq": {}, "sysid": {}, "compid": {}, "fields": {}}})",
                                   Message::info.id, sequence, encoder.system_id(), encoder.component_id(),
                                   fields_json));
  }

  std::string signing_key_hex;

  void write(const std::string& dir) const {
    std::ofstream bin(dir + "/stream.bin", std::ios::binary | std::ios::trunc);
    bin.write(reinterpret_cast<const char*>(stream_.data()), static_cast<std::streamsize>(stream_.size()));
    std::ofstream json(dir + "/expected.json", std::ios::trunc);
    json << "{\n";
    if (!signing_key_hex.empty()) json << "  \"signing_key\": \"" << signing_key_hex << "\",\n";
    json << "  \"messages\": {\n";
    for (std::size_t i = 0; i < dialect_messages.size(); ++i) {
      const MessageInfo& m = dialect_messages[i];
      json << fmt::format(R"(    "{}": {{"name": "{}", "crc_extra": {}, "max_payload_length": {}}}{})", m.id, m.name,
                          m.crc_extra, m.max_payload_length, i + 1 < dialect_messages.size() ? ",\n" : "\n");
    }
    json << "  },\n  \"frames\": [\n";
    for (std::size_t i = 0; i < records_.size(); ++i) json << "    " << records_[i] << (i + 1 < records_.size() ? ",\n" : "\n");
    json << "  ]\n}\n";
    if (!bin || !json) throw std::runtime_error("cannot write fixture files in " + dir);
  }

 private:
  std::vector<std::uint8_t> stream_;
  std::vector<std::string> records_;
};

msg::HighresImu imu_sample(int i) {
  msg::HighresImu m;
  const auto k = static_cast<float>(i);
  m.time_usec = 1'700'000'000'000'000ULL + 5000ULL * static_cast<std::uint64_t>(i);
  m.xacc = 0.0123F * k - 0.5F;
  m.yacc = -0.25F + 1e-3F * k;
  m.zacc = -9.80665F + 1e-4F * k;
  m.xgyro = 1.5e-5F * k;
  m.ygyro = -7.27e-5F;
  m.zgyro = 3.14159265F / (k + 1.0F);
  m.xmag = 0.21F;
  m.ymag = -0.04F * k;
  m.zmag = 0.43F;
  m.abs_pressure = 1013.25F - k;
  m.diff_pressure = 1e-3F;
  m.pressure_alt = 12.5F + k;
  m.temperature = 25.0F + 0.125F * k;
  m.fields_updated = static_cast<std::uint16_t>(0x003F | (i % 2 == 0 ? 0x1000 : 0));
  m.id = static_cast<std::uint8_t>(i % 2);
  return m;
}

}  // namespace

int from_tlog(const std::string& out_dir, const std::string& tlog_path, const std::string& signing_key_hex) {
  std::ifstream in(tlog_path, std::ios::binary);
  if (!in) throw std::runtime_error("cannot read " + tlog_path);
  TlogReader reader(in);
  Fixture fixture;
  fixture.signing_key_hex = signing_key_hex;
  TlogRecord record;
  std::size_t frames = 0;
  for (;;) {
    const TlogReader::Status status = reader.next(record);
    if (status == TlogReader::Status::end_of_log) break;
    if (status != TlogReader::Status::record || !record.frame) throw std::runtime_error(tlog_path + ": " + reader.error());
    fixture.add_recorded(record.frame_bytes, *record.frame);
    ++frames;
  }
  if (frames == 0) throw std::runtime_error(tlog_path + " holds no frames");
  fixture.write(out_dir);
  return 0;
}

int main(int argc, char** argv) {
  if ((argc == 4 || (argc == 6 && std::string(argv[4]) == "--signing-key-hex")) && std::string(argv[2]) == "--from-tlog") {
    try {
      return from_tlog(argv[1], argv[3], argc == 6 ? argv[5] : "");
    } catch (const std::exception& e) {
      std::fprintf(stderr, "mavlink_node_fixture: %s\n", e.what());
      return 1;
    }
  }
  if (argc != 2) {
    std::fprintf(stderr, "usage: mavlink_node_fixture OUT_DIR [--from-tlog FILE.tlog [--signing-key-hex HEX]]\n");
    return 2;
  }
  try {
    Fixture fixture;
    Encoder unit(42, static_cast<std::uint8_t>(MavComponent::autopilot1));
    Encoder imu_component(42, static_cast<std::uint8_t>(MavComponent::imu));
    for (int i = 0; i < 24; ++i) {
      if (i % 8 == 0) {
        msg::Heartbeat heartbeat;
        heartbeat.type = static_cast<std::uint8_t>(MavType::onboard_controller);
        heartbeat.autopilot = static_cast<std::uint8_t>(MavAutopilot::generic);
        heartbeat.base_mode = static_cast<std::uint8_t>(MavModeFlag::custom_mode_enabled);
        heartbeat.custom_mode = 0x00010000U * static_cast<std::uint32_t>(i + 1) + 7U;
        heartbeat.system_status = static_cast<std::uint8_t>(MavState::active);
        fixture.add(unit, heartbeat, heartbeat_json(heartbeat));
      }
      const msg::HighresImu m = imu_sample(i);
      fixture.add(i % 5 == 4 ? imu_component : unit, m, highres_json(m));
      if (i % 6 == 3) {  // dialect messages node-mavlink does not decode; it still checks their CRC
        fixture.add(unit, msg::DriftlessStatus{}, "null");
        msg::DriftlessRawSample raw;
        raw.sample_seq = static_cast<std::uint32_t>(i);
        raw.accel1 = {0.0F, 0.0F, -9.81F};
        fixture.add(unit, raw, "null");
      }
    }
    // A HIGHRES_IMU whose tail is zero: the frame is truncated and must be zero-extended.
    msg::HighresImu sparse;
    sparse.time_usec = 99;
    sparse.xacc = -1.0F;
    fixture.add(unit, sparse, highres_json(sparse));
    fixture.write(argv[1]);
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "mavlink_node_fixture: %s\n", e.what());
    return 1;
  }
}
