// CRC-16/MCRF4XX, CRC_EXTRA and wire field order against published values.
#include <gtest/gtest.h>

#include <array>
#include <cstdint>
#include <string_view>

#include "driftless/mavlink/crc.hpp"
#include "driftless/mavlink/dialect.hpp"

namespace driftless::mav {
namespace {

TEST(MavlinkCrc, Mcrf4xxCheckValue) {
  // The catalogue check value of CRC-16/MCRF4XX is the CRC of the ASCII digits "123456789".
  constexpr std::string_view digits = "123456789";
  Crc16Mcrf4xx crc;
  crc.add(digits);
  EXPECT_EQ(crc.value(), 0x6F91);
}

TEST(MavlinkCrc, EmptyInputLeavesInitialValue) {
  EXPECT_EQ(crc16_mcrf4xx({}), 0xFFFF);
}

TEST(MavlinkCrc, CrcExtraOfHandListedHeartbeat) {
  // HEARTBEAT base fields in wire order (uint32 first), written out by hand from minimal.xml, so
  // this checks the routine independently of the generator's field sorting.
  constexpr std::array<FieldSignature, 6> fields{{{"uint32_t", "custom_mode", 0},
                                                  {"uint8_t", "type", 0},
                                                  {"uint8_t", "autopilot", 0},
                                                  {"uint8_t", "base_mode", 0},
                                                  {"uint8_t", "system_status", 0},
                                                  {"uint8_t", "mavlink_version", 0}}};
  EXPECT_EQ(compute_crc_extra("HEARTBEAT", fields), 50);
}

TEST(MavlinkCrc, CrcExtraOfHandListedCommandAckIgnoresExtensions) {
  constexpr std::array<FieldSignature, 2> fields{{{"uint16_t", "command", 0}, {"uint8_t", "result", 0}}};
  EXPECT_EQ(compute_crc_extra("COMMAND_ACK", fields), 143);
}

TEST(MavlinkCrc, GeneratedCrcExtraMatchesPublishedValues) {
  // Values from the MAVLink message tables (MAVLINK_MESSAGE_CRCS of c_library_v2, MAGIC_NUMBER of
  // node-mavlink).
  EXPECT_EQ(msg::Heartbeat::info.crc_extra, 50);
  EXPECT_EQ(msg::HighresImu::info.crc_extra, 93);
  EXPECT_EQ(msg::RawImu::info.crc_extra, 144);
  EXPECT_EQ(msg::CommandLong::info.crc_extra, 152);
  EXPECT_EQ(msg::CommandAck::info.crc_extra, 143);
  EXPECT_EQ(msg::Statustext::info.crc_extra, 83);
}

TEST(MavlinkCrc, GeneratedPayloadLengths) {
  EXPECT_EQ(msg::Heartbeat::info.max_payload_length, 9);
  EXPECT_EQ(msg::HighresImu::info.min_payload_length, 62);
  EXPECT_EQ(msg::HighresImu::info.max_payload_length, 63);
  EXPECT_EQ(msg::RawImu::info.min_payload_length, 26);
  EXPECT_EQ(msg::RawImu::info.max_payload_length, 29);
  EXPECT_EQ(msg::CommandLong::info.max_payload_length, 33);
  EXPECT_EQ(msg::CommandAck::info.min_payload_length, 3);
  EXPECT_EQ(msg::CommandAck::info.max_payload_length, 10);
  // 8 + 4 + 12 floats + 4 floats + 2 + 2
  EXPECT_EQ(msg::DriftlessRawSample::info.max_payload_length, 82);  // 80 + the sensor2_offset extension
}

TEST(MavlinkCrc, WireOrderSortsBySizeStablyWithExtensionsLast) {
  constexpr std::array<std::string_view, 11> command_long{"param1", "param2", "param3", "param4",
                                                          "param5", "param6", "param7", "command",
                                                          "target_system", "target_component", "confirmation"};
  EXPECT_TRUE(std::equal(command_long.begin(), command_long.end(), msg::CommandLong::wire_order.begin()));
  // COMMAND_ACK: the int32 extension stays behind the uint8 one (extensions keep XML order).
  constexpr std::array<std::string_view, 6> command_ack{"command", "result", "progress", "result_param2",
                                                        "target_system", "target_component"};
  EXPECT_TRUE(std::equal(command_ack.begin(), command_ack.end(), msg::CommandAck::wire_order.begin()));
  EXPECT_EQ(msg::HighresImu::wire_order.back(), "id");
  EXPECT_EQ(msg::HighresImu::wire_order[msg::HighresImu::wire_order.size() - 2], "fields_updated");
}

TEST(MavlinkCrc, DialectTableIsSortedAndFindable) {
  for (std::size_t i = 1; i < dialect_messages.size(); ++i) {
    EXPECT_LT(dialect_messages[i - 1].id, dialect_messages[i].id);
  }
  ASSERT_NE(find_message(dialect_messages, 105), nullptr);
  EXPECT_EQ(find_message(dialect_messages, 105)->name, "HIGHRES_IMU");
  EXPECT_EQ(find_message(dialect_messages, 106), nullptr);
  EXPECT_EQ(find_message(dialect_messages, msg::DriftlessStatus::info.id)->name, "DRIFTLESS_STATUS");
}

}  // namespace
}  // namespace driftless::mav
