// Every program keeps the same command-line promise: --help answers with status 0, and a bad
// command line (an unknown option, a missing or malformed value) is refused with status 2, the
// status every program documents, whatever CLI11's own code for the error.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "tools_test_support.hpp"

namespace driftless::tools_test {
namespace {

struct Program {
  const char* name;
  const char* exe;
};

const std::vector<Program>& programs() {
  static const std::vector<Program> all{{"driftless", DRIFTLESS_FIRMWARE_EXE},      {"driftless-recv", DRIFTLESS_RECV_EXE},
                                        {"driftless-replay", DRIFTLESS_REPLAY_EXE}, {"driftless-report", DRIFTLESS_REPORT_EXE},
                                        {"driftless-allan", DRIFTLESS_ALLAN_EXE},   {"driftless-calibrate", DRIFTLESS_CALIBRATE_EXE},
                                        {"driftless-bench", DRIFTLESS_BENCH_EXE}};
  return all;
}

TEST(ToolsCommandLine, HelpAnswersWithStatusZero) {
  const fs::path dir = scratch_dir();
  for (const Program& p : programs()) {
    EXPECT_EQ(run_tool(std::string(p.exe) + " --help", dir), 0) << p.name << ": " << read_text(dir / "stderr.txt");
    EXPECT_NE(read_text(dir / "stdout.txt").find("Usage"), std::string::npos) << p.name;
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

}  // namespace
}  // namespace driftless::tools_test
