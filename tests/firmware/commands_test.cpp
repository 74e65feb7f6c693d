#include <gtest/gtest.h>

#include <deque>

#include "driftless/mavlink/dialect.hpp"
#include "driftless/mavlink/encoder.hpp"
#include "driftless/mavlink/parser.hpp"
#include "sim_run.hpp"

namespace driftless::test {
namespace {

// The laptop end of the link, in memory: what the unit writes is parsed, what the test queues
// is what the unit reads.
class LaptopLink final : public hal::ByteStream {
 public:
  hal::StreamResult write(std::span<const std::uint8_t> bytes) override {
    parser.feed(bytes, [&](const mav::Frame& f) {
      if (f.is_signed()) ++signed_frames;
      if (f.signature_verified) ++verified_frames;
      if (auto status = mav::decode<mav::msg::DriftlessStatus>(f)) last_status = *status;
      if (auto ack = mav::decode<mav::msg::CommandAck>(f)) acks.push_back(*ack);
      if (auto heartbeat = mav::decode<mav::msg::Heartbeat>(f)) heartbeats.push_back({f.system_id, f.component_id, *heartbeat});
    });
    return {hal::StreamResult::Status::ok, bytes.size()};
  }
  hal::StreamResult read(std::span<std::uint8_t> buffer) override {
    std::size_t n = 0;
    while (n < buffer.size() && !to_unit.empty()) {
      buffer[n++] = to_unit.front();
      to_unit.pop_front();
    }
    return {n > 0 ? hal::StreamResult::Status::ok : hal::StreamResult::Status::would_block, n};
  }
  void send(mav::msg::CommandLong command) {
    std::array<std::uint8_t, mav::max_frame_length_v2> frame{};
    const std::size_t n = gcs.encode(command, frame);
    to_unit.insert(to_unit.end(), frame.begin(), frame.begin() + static_cast<std::ptrdiff_t>(n));
  }
  void send_bytes(std::initializer_list<std::uint8_t> bytes) { to_unit.insert(to_unit.end(), bytes); }

  mav::Encoder gcs{255, 190};
  mav::Parser parser;
  std::uint64_t signed_frames = 0;
  std::uint64_t verified_frames = 0;
  mav::msg::DriftlessStatus last_status;
  std::deque<std::uint8_t> to_unit;
  std::vector<mav::msg::CommandAck> acks;
  struct SeenHeartbeat {
    std::uint8_t system_id;
    std::uint8_t component_id;
    mav::msg::Heartbeat message;
  };
  std::vector<SeenHeartbeat> heartbeats;
};

mav::msg::CommandLong command(mav::DriftlessCommand c, float p1 = 0, float p2 = 0, std::uint8_t system = 1,
                          std::uint8_t component = fw::UnitConfig{}.link.component_id) {
  mav::msg::CommandLong m;
  m.target_system = system;
  m.target_component = component;
  m.command = static_cast<std::uint16_t>(c);
  m.param1 = p1;
  m.param2 = p2;
  return m;
}

// QGroundControl lists a vehicle only for a HEARTBEAT from component 1 with a system id other than 0
// and a type other than GCS, ONBOARD_CONTROLLER, GIMBAL or ADSB (MultiVehicleManager); pymavlink's
// probably_vehicle_heartbeat(), which MAVProxy picks its target with, also refuses autopilot
// INVALID. The default unit sends one both take. As a component beside an autopilot it must not
// claim to be one.
TEST(FirmwareCommands, TheHeartbeatIsOneAGroundStationListsAndAComponentOneWhenConfiguredSo) {
  for (const std::uint8_t component : {std::uint8_t{1}, std::uint8_t{200}}) {
    LaptopLink link;
    fw::UnitConfig config;
    config.link.component_id = component;
    SimRun run(SimRun::scenario("lab", sim::UnitPreset::ideal), config, 6, &link);
    ASSERT_TRUE(run.start()) << run.last_error;
    run.run_for(3.0);
    ASSERT_GE(link.heartbeats.size(), 3u);
    for (const auto& seen : link.heartbeats) {
      EXPECT_EQ(seen.system_id, 1);
      EXPECT_EQ(seen.component_id, component);
      EXPECT_EQ(seen.message.mavlink_version, 3);
      EXPECT_EQ(seen.message.system_status, static_cast<std::uint8_t>(mav::MavState::active));
      if (component == 1) {
        EXPECT_EQ(seen.message.type, static_cast<std::uint8_t>(mav::MavType::generic));
        EXPECT_EQ(seen.message.autopilot, static_cast<std::uint8_t>(mav::MavAutopilot::generic));
      } else {
        EXPECT_EQ(seen.message.type, static_cast<std::uint8_t>(mav::MavType::onboard_controller));
        EXPECT_EQ(seen.message.autopilot, static_cast<std::uint8_t>(mav::MavAutopilot::invalid));
      }
    }
  }
}

// A board's calibration page: what became of it reaches the laptop in every DRIFTLESS_STATUS, so a
// refused page is seen, not just an uncalibrated stream.
TEST(FirmwareCommands, TheStatusSaysWhatBecameOfTheCalibrationPage) {
  for (const fw::CalibrationPageState state :
       {fw::CalibrationPageState::not_used, fw::CalibrationPageState::loaded, fw::CalibrationPageState::bad_crc}) {
    LaptopLink link;
    SimRun run(SimRun::scenario("lab", sim::UnitPreset::ideal), fw::UnitConfig{}, 6, &link);
    if (state != fw::CalibrationPageState::not_used) run.loop->set_calibration_page(state);
    ASSERT_TRUE(run.start()) << run.last_error;
    run.run_for(2.0);
    ASSERT_GT(link.last_status.time_usec, 0u) << "a DRIFTLESS_STATUS arrived";
    EXPECT_EQ(link.last_status.calibration_page, static_cast<std::uint8_t>(state)) << fw::to_string(state);
  }
}

TEST(FirmwareCommands, AppliedAnsweredAndGarbageCountedNotFatal) {
  LaptopLink link;
  SimRun run(SimRun::scenario("lab", sim::UnitPreset::ideal), fw::UnitConfig{}, 6, &link);
  run.keep_samples = true;
  ASSERT_TRUE(run.start()) << run.last_error;
  run.run_for(30.0);
  const double sigma_before = run.loop->estimator().gyro_filter().sigma(0).x();

  // Stop rotation: the commanded angles hold.
  link.send_bytes({0xFD, 0x09, 0x00, 0x00, 0x07, 0xFF, 0xBE, 0x00, 0x00, 0x00, 0x55});  // a torn frame
  link.send(command(mav::DriftlessCommand::stop_rotation));
  run.run_for(1.0);
  ASSERT_FALSE(run.loop->rotation_enabled());
  const std::size_t held_from = run.samples.size();
  run.run_for(20.0);
  for (std::size_t k = held_from; k < run.samples.size(); ++k) {
    EXPECT_EQ(run.samples[k].input.command_rad, run.samples[held_from].input.command_rad);
  }
  // Start again: the schedule resumes.
  link.send(command(mav::DriftlessCommand::start_rotation));
  run.run_for(12.0);
  EXPECT_TRUE(run.loop->rotation_enabled());
  EXPECT_NE(run.samples.back().input.command_rad, run.samples[held_from].input.command_rad);

  // Reset the filter: σ back at the prior.
  link.send(command(mav::DriftlessCommand::reset_filter));
  run.run_for(0.1);
  EXPECT_GT(run.loop->estimator().gyro_filter().sigma(0).x(), 100.0 * sigma_before);

  // Decimation: accepted in range, denied out of range; unknown commands unsupported;
  // a command for another component ignored.
  link.send(command(mav::DriftlessCommand::set_highres_imu_decimation, 4));
  link.send(command(mav::DriftlessCommand::set_highres_imu_decimation, 2.5f));
  link.send(command(static_cast<mav::DriftlessCommand>(31000)));
  link.send(command(mav::DriftlessCommand::reset_filter, 0, 0, 1, 77));
  run.run_for(0.5);
  EXPECT_EQ(run.loop->stream_rates().highres_decimation, 4);

  using R = mav::MavResult;
  const std::vector<std::pair<std::uint16_t, R>> expected{
      {47801, R::accepted}, {47800, R::accepted}, {47802, R::accepted}, {47803, R::accepted}, {47803, R::denied}, {31000, R::unsupported}};
  ASSERT_EQ(link.acks.size(), expected.size());
  for (std::size_t i = 0; i < expected.size(); ++i) {
    EXPECT_EQ(link.acks[i].command, expected[i].first) << i;
    EXPECT_EQ(link.acks[i].result, static_cast<std::uint8_t>(expected[i].second)) << i;
    EXPECT_EQ(link.acks[i].target_system, 255);
  }
  EXPECT_EQ(run.loop->commands().counters().applied, 4u);
  EXPECT_EQ(run.loop->commands().counters().refused, 2u);
  EXPECT_EQ(run.loop->commands().counters().not_for_us, 1u);
  EXPECT_GT(run.loop->commands().parser_stats().bytes_dropped, 0u);  // the torn frame, counted
  EXPECT_EQ(link.parser.stats().crc_errors, 0u);                     // and the unit's stream unharmed
}

constexpr mav::SigningKey unit_key{0x5e, 0x11, 0x0a, 0x42, 0x9c, 0x07, 0xd3, 0x18, 0x61, 0xfa, 0x2b,
                                   0x80, 0x33, 0x4d, 0x95, 0xe6, 0x0c, 0x7f, 0x21, 0xb8, 0x44, 0x19,
                                   0xa6, 0xcd, 0x58, 0x02, 0xee, 0x73, 0x3a, 0x90, 0x6b, 0xd1};

// With a key the unit signs every frame, obeys only commands signed with it and newer than the
// last from their stream, and counts what it refuses.
TEST(FirmwareCommands, WithASigningKeyOnlySignedCommandsAreObeyed) {
  LaptopLink link;
  link.parser.set_signing_key(unit_key);
  fw::UnitConfig config;
  config.link.signing_key = unit_key;
  SimRun run(SimRun::scenario("lab", sim::UnitPreset::ideal), config, 6, &link);
  ASSERT_TRUE(run.start()) << run.last_error;
  run.run_for(3.0);
  EXPECT_GT(link.signed_frames, 500u);
  EXPECT_EQ(link.verified_frames, link.signed_frames);
  EXPECT_EQ(link.parser.stats().frames_ok, link.signed_frames);  // every frame signed
  EXPECT_EQ(link.parser.stats().signature_errors, 0u);
  EXPECT_EQ(link.last_status.signing, 3);  // stream signed, unsigned commands refused

  // Unsigned, and signed with another key: not obeyed, not answered, counted.
  link.send(command(mav::DriftlessCommand::stop_rotation));
  mav::SigningKey stranger = unit_key;
  stranger[0] ^= 1;
  mav::Encoder intruder(255, 190);
  intruder.enable_signing(stranger, 0, 1);
  std::array<std::uint8_t, mav::max_frame_length_v2> frame{};
  std::size_t n = intruder.encode(command(mav::DriftlessCommand::stop_rotation), frame);
  link.to_unit.insert(link.to_unit.end(), frame.begin(), frame.begin() + static_cast<std::ptrdiff_t>(n));
  run.run_for(1.5);
  EXPECT_TRUE(run.loop->rotation_enabled());
  EXPECT_TRUE(link.acks.empty());
  EXPECT_EQ(link.last_status.rx_unauthenticated_commands, 2u);

  // Signed with the key: obeyed. The same frame sent again (a replay): refused.
  link.gcs.enable_signing(unit_key, 0, mav::signing_timestamp_from_unix_usec(1'767'225'600'000'000));
  n = link.gcs.encode(command(mav::DriftlessCommand::stop_rotation), frame);
  link.to_unit.insert(link.to_unit.end(), frame.begin(), frame.begin() + static_cast<std::ptrdiff_t>(n));
  run.run_for(0.5);
  EXPECT_FALSE(run.loop->rotation_enabled());
  ASSERT_EQ(link.acks.size(), 1u);
  run.loop->set_rotation_enabled(true);
  link.to_unit.insert(link.to_unit.end(), frame.begin(), frame.begin() + static_cast<std::ptrdiff_t>(n));
  run.run_for(1.5);
  EXPECT_TRUE(run.loop->rotation_enabled());
  EXPECT_EQ(link.acks.size(), 1u);
  EXPECT_EQ(run.loop->commands().signatures().replayed, 1u);
  EXPECT_EQ(link.last_status.rx_unauthenticated_commands, 3u);
}

// A unit told to refuse unsigned commands without having a key (hardware without one) obeys none.
TEST(FirmwareCommands, RefusingUnsignedCommandsWithoutAKeyObeysNone) {
  LaptopLink link;
  fw::UnitConfig config;
  config.link.accept_unsigned_commands = false;
  SimRun run(SimRun::scenario("lab", sim::UnitPreset::ideal), config, 6, &link);
  ASSERT_TRUE(run.start()) << run.last_error;
  link.send(command(mav::DriftlessCommand::stop_rotation));
  run.run_for(1.5);
  EXPECT_TRUE(run.loop->rotation_enabled());
  EXPECT_TRUE(link.acks.empty());
  EXPECT_EQ(link.last_status.signing, 2);
  EXPECT_EQ(link.last_status.rx_unauthenticated_commands, 1u);
  EXPECT_EQ(link.signed_frames, 0u);
}

}  // namespace
}  // namespace driftless::test
