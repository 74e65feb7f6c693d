// Every program keeps the same command-line promise: --help answers with status 0, and a bad
// command line (an unknown option, a missing or malformed value) is refused with status 2, the
// status every program documents, whatever CLI11's own code for the error.
#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <string>
#include <vector>

#include "tools_test_support.hpp"

namespace driftless::tools_test {
namespace {

using Program = ToolProgram;

const std::vector<Program>& programs() { return tool_programs(); }

// Options whose default is a value show it in the help; those whose default is a situation
// ("the scenario's length") say it in words and show no misleading number.
TEST(ToolsCommandLine, HelpShowsTheDefaults) {
  const fs::path dir = scratch_dir();
  const auto help_of = [&](const char* exe) {
    EXPECT_EQ(run_tool(std::string(exe) + " --help", dir), 0);
    return read_text(dir / "stdout.txt");
  };
  const std::string firmware = help_of(DRIFTLESS_FIRMWARE_EXE);
  for (const char* shown : {"--scenario TEXT=lab", "--preset TEXT=datasheet", "--seed UINT=1", "--serial TEXT=none"}) {
    EXPECT_NE(firmware.find(shown), std::string::npos) << shown << "\n" << firmware;
  }
  EXPECT_EQ(firmware.find("=-1"), std::string::npos) << firmware;
  EXPECT_EQ(firmware.find("=[]"), std::string::npos) << firmware;
  const std::string bench = help_of(DRIFTLESS_BENCH_EXE);
  EXPECT_NE(bench.find("--seeds INT:INT in [1 - 1000]=10"), std::string::npos) << bench;
  EXPECT_NE(bench.find("--out TEXT=bench-out"), std::string::npos) << bench;
  EXPECT_NE(help_of(DRIFTLESS_RECV_EXE).find("--baud INT=921600"), std::string::npos);
  EXPECT_NE(help_of(DRIFTLESS_REPLAY_EXE).find("--out TEXT=replay"), std::string::npos);
  const std::string allan = help_of(DRIFTLESS_ALLAN_EXE);
  EXPECT_EQ(allan.find("=[]"), std::string::npos) << allan;
  EXPECT_EQ(help_of(DRIFTLESS_CALIBRATE_EXE).find("=0 REQUIRED"), std::string::npos);
}

TEST(ToolsCommandLine, HelpAnswersWithStatusZero) {
  const fs::path dir = scratch_dir();
  for (const Program& p : programs()) {
    EXPECT_EQ(run_tool(std::string(p.exe) + " --help", dir), 0) << p.name << ": " << read_text(dir / "stderr.txt");
    EXPECT_NE(read_text(dir / "stdout.txt").find("Usage"), std::string::npos) << p.name;
  }
}

// "driftless-allan 0.1.0 (commit 1a2b3c4d5e6f)": the commit is what a bug report needs.
TEST(ToolsCommandLine, VersionNamesTheProgramTheVersionAndTheCommit) {
  const fs::path dir = scratch_dir();
  for (const Program& p : programs()) {
    EXPECT_EQ(run_tool(std::string(p.exe) + " --version", dir), 0) << p.name << ": " << read_text(dir / "stderr.txt");
    const std::string out = read_text(dir / "stdout.txt");
    const std::string expected_start = std::string(p.name) + " " + DRIFTLESS_PROJECT_VERSION + " (commit ";
    EXPECT_EQ(out.rfind(expected_start, 0), 0u) << p.name << ": " << out;
    const std::string commit = out.substr(std::min(out.size(), expected_start.size()), 12);
    const bool is_hash = commit.size() == 12 && commit.find_first_not_of("0123456789abcdef") == std::string::npos;
    EXPECT_TRUE(is_hash || commit.rfind("unknown", 0) == 0) << p.name << ": " << out;
  }
}

TEST(ToolsCommandLine, ABadCommandLineIsRefusedWithStatusTwo) {
  const fs::path dir = scratch_dir();
  for (const Program& p : programs()) {
    EXPECT_EQ(run_tool(std::string(p.exe) + " --no-such-option", dir), 2) << p.name << ": " << read_text(dir / "stderr.txt");
    EXPECT_NE(read_text(dir / "stderr.txt").find("--help"), std::string::npos) << p.name << ": " << read_text(dir / "stderr.txt");
  }
  // A value that is not a number, and a required argument left out.
  EXPECT_EQ(run_tool(std::string(DRIFTLESS_FIRMWARE_EXE) + " --duration ten", dir), 2) << read_text(dir / "stderr.txt");
  EXPECT_EQ(run_tool(std::string(DRIFTLESS_BENCH_EXE) + " --seeds 0", dir), 2) << read_text(dir / "stderr.txt");
  EXPECT_EQ(run_tool(std::string(DRIFTLESS_REPLAY_EXE), dir), 2) << read_text(dir / "stderr.txt");
  EXPECT_EQ(run_tool(std::string(DRIFTLESS_RECV_EXE), dir), 2) << read_text(dir / "stderr.txt");
}

// NaN passes every "greater than" check by failing the comparison; infinity is "positive"; a range
// error once printed the largest double in 309 digits. Each is refused with status 2, readably.
TEST(ToolsCommandLine, NonFiniteAndOutOfRangeNumbersAreRefusedReadably) {
  const fs::path dir = scratch_dir();
  // Inputs that exist, so that the number is the only thing wrong.
  std::ofstream(dir / "x.tlog") << "";
  std::ofstream(dir / "x.csv") << "t_s,a\n0,1\n";
  fs::create_directories(dir / "run");
  const std::string tlog = quoted(dir / "x.tlog");
  const std::string csv = quoted(dir / "x.csv");
  const std::string run = quoted(dir / "run");
  const std::vector<std::string> command_lines{
      std::string(DRIFTLESS_FIRMWARE_EXE) + " --uncalibrated --duration inf",
      std::string(DRIFTLESS_FIRMWARE_EXE) + " --uncalibrated --duration nan",
      std::string(DRIFTLESS_FIRMWARE_EXE) + " --uncalibrated --duration -5",
      std::string(DRIFTLESS_FIRMWARE_EXE) + " --uncalibrated --duration 0",
      std::string(DRIFTLESS_RECV_EXE) + " " + tlog + " --idle-timeout nan",
      std::string(DRIFTLESS_RECV_EXE) + " " + tlog + " --duration -1",
      std::string(DRIFTLESS_REPORT_EXE) + " " + run + " --coast-s inf",
      std::string(DRIFTLESS_ALLAN_EXE) + " " + csv + " --columns a --rate nan",
      std::string(DRIFTLESS_CALIBRATE_EXE) + " " + tlog + " --latitude-deg nan",
      std::string(DRIFTLESS_BENCH_EXE) + " --duration-scale 1e300",
      std::string(DRIFTLESS_BENCH_EXE) + " --converged-after nan",
  };
  for (const std::string& command : command_lines) {
    EXPECT_EQ(run_tool(command, dir), 2) << command << ": " << read_text(dir / "stderr.txt");
    const std::string err = read_text(dir / "stderr.txt");
    EXPECT_NE(err.find("is not a"), std::string::npos) << command << ": " << err;
    EXPECT_LT(err.size(), 400u) << command << ": " << err;
  }
}

}  // namespace
}  // namespace driftless::tools_test
