// The simulated unit's faults as a user writes them: `--fault KIND@T[:D[:TARGET]]` and the
// configuration's [[fault]] tables, every mistake refused with where it is.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "driftless/firmware/config_file.hpp"
#include "fault_option.hpp"
#include "fault_table.hpp"

namespace driftless::app {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

std::string issues_of(const FaultTableLoad& load) {
  std::string text;
  for (const fw::ConfigIssue& i : load.issues) text += fw::format_issue(i) + "\n";
  return text;
}

TEST(FirmwareFaultOption, TargetsIncludeBothAndBusWideKindsTakeNone) {
  std::string error;
  const auto both = parse_fault("stuck_data@30:2:both", error);
  ASSERT_TRUE(both) << error;
  EXPECT_EQ(both->target, sim::kBothTargets);
  EXPECT_EQ(both->duration, hal::from_seconds(2.0));
  const auto pwm = parse_fault("pwm_gone@10:3", error);
  ASSERT_TRUE(pwm) << error;
  EXPECT_EQ(pwm->kind, sim::FaultKind::pwm_gone);
  EXPECT_FALSE(parse_fault("bus_low@10::2", error));
  EXPECT_NE(error.find("whole bus"), std::string::npos) << error;
  EXPECT_FALSE(parse_fault("register_corrupt@10:1", error));
  EXPECT_NE(error.find("takes no duration"), std::string::npos) << error;
  EXPECT_FALSE(parse_fault("stuck_data@10:1:3", error));
  EXPECT_FALSE(parse_fault("stuck_data@1e7", error));  // past what the clock can add a duration to
}

TEST(FirmwareFaultTable, EveryParameterOfAKindCanBeSet) {
  const FaultTableLoad load = load_fault_tables(R"(
[[fault]]
kind = "bias_step"
at_s = 300
target = 2
gyro_step_dph = [180, 0, -36]

[[fault]]
kind = "i2c_nack"
at_s = 10.5
count = 40

[[fault]]
kind = "servo_stop_short"
at_s = 12
target = "both"
short_by_deg = 4

[[fault]]
kind = "register_corrupt"
at_s = 13
register = 0x1C
xor_mask = 0x08

[[fault]]
kind = "drdy_spurious"
at_s = 14
duration_s = 3
rate_hz = 50

[[fault]]
kind = "wrong_whoami"
at_s = 15
who_am_i = 0x98

[[fault]]
kind = "clock_jump"
at_s = 16
step_s = -0.5
)", "unit.toml");
  ASSERT_TRUE(load.issues.empty()) << issues_of(load);
  ASSERT_EQ(load.faults.size(), 7U);
  EXPECT_EQ(load.faults[6].step_s, -0.5);
  const sim::Fault& step = load.faults[0];
  EXPECT_EQ(step.target, 1);
  EXPECT_NEAR(step.gyro_step_radps.x(), 180.0 / 3600.0 * kDeg, 1e-15);
  EXPECT_NEAR(step.gyro_step_radps.z(), -36.0 / 3600.0 * kDeg, 1e-15);
  EXPECT_EQ(step.accel_step_mps2, Eigen::Vector3d::Zero());  // a step given is the whole step
  EXPECT_EQ(load.faults[1].count, 40);
  EXPECT_EQ(load.faults[1].at, hal::from_seconds(10.5));
  EXPECT_EQ(load.faults[2].target, sim::kBothTargets);
  EXPECT_NEAR(load.faults[2].magnitude, 4 * kDeg, 1e-15);
  EXPECT_EQ(load.faults[3].register_address, 0x1C);
  EXPECT_EQ(load.faults[3].xor_mask, 0x08);
  EXPECT_EQ(load.faults[4].duration, hal::from_seconds(3.0));
  EXPECT_EQ(load.faults[4].rate_hz, 50.0);
  EXPECT_EQ(load.faults[5].who_am_i, 0x98);
}

TEST(FirmwareFaultTable, MistakesAreRefusedWithLineAndField) {
  const FaultTableLoad load = load_fault_tables(R"([[fault]]
kind = "stuck_data"
at_s = 5
count = 3

[[fault]]
kind = "brown_out"
at_s = 1

[[fault]]
kind = "bus_low"
at_s = 2
target = 1

[[fault]]
at_s = 3

[[fault]]
kind = "servo_stall"
at_s = -1
duration_s = 0
colour = "red"
)", "unit.toml");
  const std::string text = issues_of(load);
  EXPECT_TRUE(load.faults.empty());
  EXPECT_NE(text.find("unit.toml:4: fault[1].count: stuck_data takes no count"), std::string::npos) << text;
  EXPECT_NE(text.find("unit.toml:7: fault[2].kind: unknown kind 'brown_out'"), std::string::npos) << text;
  EXPECT_NE(text.find("unit.toml:13: fault[3].target: bus_low acts on the whole bus"), std::string::npos) << text;
  EXPECT_NE(text.find("unit.toml:15: fault[4].kind: missing"), std::string::npos) << text;
  EXPECT_NE(text.find("unit.toml:20: fault[5].at_s: must be 0 or more"), std::string::npos) << text;
  EXPECT_NE(text.find("unit.toml:21: fault[5].duration_s: must be above 0"), std::string::npos) << text;
  EXPECT_NE(text.find("unit.toml:22: fault[5].colour: unknown key"), std::string::npos) << text;
}

TEST(FirmwareFaultTable, TheUnitConfigurationKeepsFaultTablesForTheProgramAndRefusesAnythingElseByThatName) {
  const fw::ConfigLoad with_tables = fw::load_config_text("[[fault]]\nkind = \"pwm_gone\"\nat_s = 1\n", "unit.toml");
  EXPECT_TRUE(with_tables.config.has_value());
  const fw::ConfigLoad wrong = fw::load_config_text("fault = 3\n", "unit.toml");
  ASSERT_FALSE(wrong.config.has_value());
  EXPECT_EQ(fw::format_issue(wrong.issues.at(0)), "unit.toml:1: fault: must be tables, each starting [[fault]]");
}

}  // namespace
}  // namespace driftless::app
