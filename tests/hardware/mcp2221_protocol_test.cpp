// Byte layouts from the MCP2221A datasheet (DS20005565), section 3.1, tables 3-1 … 3-31.
#include <gtest/gtest.h>

#include <array>

#include "driftless/hal/mcp2221/mcp2221_protocol.hpp"

namespace driftless::hal::mcp2221 {
namespace {

TEST(HardwareMcp2221Protocol, SpeedDividerIs12MHzOverSpeedMinus3) {
  EXPECT_EQ(speed_divider(400000), std::optional<std::uint8_t>(27));
  EXPECT_EQ(speed_divider(100000), std::optional<std::uint8_t>(117));
  EXPECT_EQ(speed_divider(50000), std::optional<std::uint8_t>(237));
  EXPECT_FALSE(speed_divider(1000000).has_value());
  EXPECT_FALSE(speed_divider(10000).has_value());
  EXPECT_DOUBLE_EQ(speed_for_divider(27), 400000.0);
}

TEST(HardwareMcp2221Protocol, StatusCommandCarriesCancelAndSpeedSubcommands) {
  const Report plain = encode_status(false, std::nullopt);
  EXPECT_EQ(plain[0], 0x10);
  EXPECT_EQ(plain[2], 0x00);
  EXPECT_EQ(plain[3], 0x00);
  const Report cancel = encode_status(true, std::nullopt);
  EXPECT_EQ(cancel[2], 0x10);  // table 3-1, byte 2: cancel current transfer
  const Report speed = encode_status(false, std::uint8_t{27});
  EXPECT_EQ(speed[3], 0x20);  // byte 3: set speed; byte 4: divider
  EXPECT_EQ(speed[4], 27);
}

TEST(HardwareMcp2221Protocol, WriteCommandHasLittleEndianLengthAnd8BitAddress) {
  const std::array<std::uint8_t, 2> data{0x6B, 0x80};
  const Report r = encode_i2c_write(command::i2c_write, 0x68, 300, data);
  EXPECT_EQ(r[0], 0x90);
  EXPECT_EQ(r[1], 300 & 0xFF);  // table 3-20: length low byte
  EXPECT_EQ(r[2], 300 >> 8);    //             length high byte
  EXPECT_EQ(r[3], 0xD0);        // 0x68 << 1, even: write
  EXPECT_EQ(r[4], 0x6B);
  EXPECT_EQ(r[5], 0x80);
  EXPECT_EQ(r[6], 0x00);
  EXPECT_EQ(encode_i2c_write(command::i2c_write_no_stop, 0x40, 1, data)[0], 0x94);
}

TEST(HardwareMcp2221Protocol, WriteCommandTakesAtMostSixtyBytes) {
  std::array<std::uint8_t, 64> data{};
  for (std::size_t i = 0; i < data.size(); ++i) data[i] = static_cast<std::uint8_t>(i + 1);
  const Report r = encode_i2c_write(command::i2c_write, 0x40, 64, data);
  EXPECT_EQ(r[63], 60);  // bytes 4..63 carry data bytes 1..60
}

TEST(HardwareMcp2221Protocol, ReadCommandAddressIsOdd) {
  const Report r = encode_i2c_read(command::i2c_read_repeated_start, 0x69, 1024);
  EXPECT_EQ(r[0], 0x93);
  EXPECT_EQ(r[1], 0x00);
  EXPECT_EQ(r[2], 0x04);
  EXPECT_EQ(r[3], 0xD3);  // (0x69 << 1) | 1
  EXPECT_EQ(encode_i2c_read(command::i2c_read, 0x68, 14)[0], 0x91);
  EXPECT_EQ(encode_get_data()[0], 0x40);
}

TEST(HardwareMcp2221Protocol, StatusResponseFieldsAtDatasheetOffsets) {
  Report r{};
  r[0] = 0x10;
  r[1] = 0x00;
  r[2] = 0x11;  // cancel while idle
  r[3] = 0x20;  // speed accepted
  r[4] = 27;
  r[8] = 0x25;  // engine: address NACK
  r[9] = 0x0E;
  r[10] = 0x01;  // requested 0x010E
  r[11] = 0x03;
  r[12] = 0x00;  // transferred 3
  r[14] = 117;
  r[20] = 0x40;  // ACK status: address not acknowledged
  r[22] = 1;
  r[23] = 0;
  const StatusResponse s = decode_status(r);
  EXPECT_TRUE(s.echo_ok);
  EXPECT_EQ(s.cancel, 0x11);
  EXPECT_EQ(s.speed, 0x20);
  EXPECT_EQ(s.divider_set, 27);
  EXPECT_EQ(s.engine, 0x25);
  EXPECT_EQ(s.requested_length, 0x010E);
  EXPECT_EQ(s.transferred_length, 3);
  EXPECT_EQ(s.current_divider, 117);
  EXPECT_TRUE(s.address_nack);
  EXPECT_TRUE(s.scl_high);
  EXPECT_FALSE(s.sda_high);
}

TEST(HardwareMcp2221Protocol, GetDataResponseCountAndInvalidMarker) {
  Report r{};
  r[0] = 0x40;
  r[1] = 0x00;
  r[2] = 0x55;
  r[3] = 3;
  r[4] = 0xAA;
  r[5] = 0xBB;
  r[6] = 0xCC;
  GetDataResponse g = decode_get_data(r);
  EXPECT_TRUE(g.echo_ok);
  EXPECT_FALSE(g.error);
  ASSERT_EQ(g.data.size(), 3U);
  EXPECT_EQ(g.data[2], 0xCC);
  r[1] = 0x41;
  r[3] = 127;  // table 3-31: error, data invalid
  g = decode_get_data(r);
  EXPECT_TRUE(g.error);
  EXPECT_EQ(g.count, kGetDataInvalidCount);
  EXPECT_TRUE(g.data.empty());
}

TEST(HardwareMcp2221Protocol, EngineStatesMapToI2cStatuses) {
  EXPECT_EQ(status_for_engine_state(0x00), I2cStatus::ok);
  EXPECT_EQ(status_for_engine_state(0x25), I2cStatus::nack_address);
  EXPECT_EQ(status_for_engine_state(0x12), I2cStatus::timeout);
  EXPECT_EQ(status_for_engine_state(0x23), I2cStatus::timeout);
  EXPECT_EQ(status_for_engine_state(0x44), I2cStatus::timeout);
  EXPECT_EQ(status_for_engine_state(0x62), I2cStatus::timeout);
  EXPECT_EQ(status_for_engine_state(0x50), I2cStatus::bus_error);
}

TEST(HardwareMcp2221Protocol, CommandResponseEchoAndBusyFlag) {
  Report r{};
  r[0] = 0x90;
  r[1] = 0x01;
  r[2] = 0x41;
  const CommandResponse c = decode_command_response(0x90, r);
  EXPECT_TRUE(c.echo_ok);
  EXPECT_FALSE(c.accepted);
  EXPECT_EQ(c.engine, 0x41);
  EXPECT_FALSE(decode_command_response(0x91, r).echo_ok);
}

}  // namespace
}  // namespace driftless::hal::mcp2221
