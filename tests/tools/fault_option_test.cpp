// `driftless --fault KIND@T[:D[:TARGET]]`: the simulator's faults within a user's reach, refused
// with a clear message when malformed, and injected where and when they say.
#include <gtest/gtest.h>

#include <fstream>
#include <regex>
#include <string>

#include "tools_test_support.hpp"

namespace driftless::tools_test {
namespace {

TEST(ToolsFaultOption, AMalformedFaultIsRefusedWithStatusTwoSayingWhy) {
  const fs::path dir = scratch_dir();
  for (const auto& [spec, why] : std::vector<std::pair<std::string, std::string>>{
           {"bogus@1", "unknown kind 'bogus'; choose one of i2c_nack"},
           {"servo_stall", "no @T"},
           {"servo_stall@-1", "T must be a finite number"},
           {"stuck_data@nan", "T must be a finite number"},
           {"stuck_data@1:0", "D must be a finite number of seconds above 0"},
           {"i2c_nack@1:2", "i2c_nack takes no duration"},
           {"servo_stall@1:2:3", "TARGET must be 1, 2 or both"},
           {"servo_stall@1:2:1:4", "too many fields"}}) {
    EXPECT_EQ(run_tool(DRIFTLESS_FIRMWARE_EXE " --uncalibrated --duration 1 --fault '" + spec + "'", dir), 2) << spec;
    EXPECT_NE(read_text(dir / "stderr.txt").find(why), std::string::npos) << spec << ": " << read_text(dir / "stderr.txt");
  }
}

// Servo 2 stalls 12 s from t = 12 s and then catches up: the servo watch sees it turn on its
// own. Servo 1 is left alone.
TEST(ToolsFaultOption, AnInjectedServoStallIsFoundByTheServoWatch) {
  const fs::path dir = scratch_dir();
  ASSERT_EQ(run_tool(DRIFTLESS_FIRMWARE_EXE " --uncalibrated --duration 45 --quiet --fault servo_stall@12:12:2", dir), 0)
      << read_text(dir / "stderr.txt");
  const std::string out = read_text(dir / "stdout.txt");
  std::smatch m;
  ASSERT_TRUE(std::regex_search(out, m, std::regex(R"(servo 1 turned uncommanded (\d+) times, rested misplaced (\d+) times; servo 2 (\d+) and (\d+))")))
      << out;
  EXPECT_EQ(m[1].str(), "0");
  EXPECT_EQ(m[2].str(), "0");
  EXPECT_GE(std::stoi(m[3].str()) + std::stoi(m[4].str()), 1) << out;
  // Without the fault, nothing.
  ASSERT_EQ(run_tool(DRIFTLESS_FIRMWARE_EXE " --uncalibrated --duration 45 --quiet", dir), 0);
  EXPECT_NE(read_text(dir / "stdout.txt").find("servo 1 turned uncommanded 0 times, rested misplaced 0 times; servo 2 0 and 0"),
            std::string::npos);
}

// The configuration's [[fault]] tables reach the simulated unit with their parameters; a wrong
// one stops the program before it starts, with the file, the line and the field.
TEST(ToolsFaultOption, FaultTablesInTheConfigurationAreInjectedAndTheirMistakesRefused) {
  const fs::path dir = scratch_dir();
  const fs::path config = dir / "unit.toml";
  {
    std::ofstream out(config);
    out << "[[fault]]\nkind = \"drdy_spurious\"\nat_s = 2\nduration_s = 2\nrate_hz = 100\n";
  }
  ASSERT_EQ(run_tool(DRIFTLESS_FIRMWARE_EXE " --uncalibrated --duration 6 --quiet --config " + quoted(config), dir), 0)
      << read_text(dir / "stderr.txt");
  const std::string out = read_text(dir / "stdout.txt");
  std::smatch m;
  ASSERT_TRUE(std::regex_search(out, m, std::regex(R"((\d+) spurious data-ready edges)"))) << out;
  EXPECT_GT(std::stoi(m[1].str()), 100) << out;  // ~200 injected, those near the sample grid pass
  EXPECT_LT(std::stoi(m[1].str()), 300) << out;
  {
    std::ofstream out_file(config);
    out_file << "[[fault]]\nkind = \"drdy_spurious\"\nat_s = 2\ncount = 4\n";
  }
  EXPECT_EQ(run_tool(DRIFTLESS_FIRMWARE_EXE " --uncalibrated --duration 6 --quiet --config " + quoted(config), dir), 2);
  EXPECT_NE(read_text(dir / "stderr.txt").find("unit.toml:4: fault[1].count: drdy_spurious takes no count"), std::string::npos)
      << read_text(dir / "stderr.txt");
  // On hardware a configuration with fault tables, well formed or not, is refused before any chip is opened.
  EXPECT_EQ(run_tool(DRIFTLESS_FIRMWARE_EXE " --hal linux --uncalibrated --config " + quoted(config), dir), 2);
  EXPECT_NE(read_text(dir / "stderr.txt").find("[[fault]] tables exist only for the simulated unit"), std::string::npos)
      << read_text(dir / "stderr.txt");
}

}  // namespace
}  // namespace driftless::tools_test
