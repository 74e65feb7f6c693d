// The simulated unit on a pseudo-terminal waits for a slow reader, but not for an absent one: a
// run with nobody reading ends in about its own time and counts what it dropped (it used to
// wait 5 s on every write: a 5 s run took 9 minutes, SIGTERM minutes to act).
#include <gtest/gtest.h>

#include <regex>
#include <string>

#include "tools_test_support.hpp"

namespace driftless::tools_test {
namespace {

TEST(ToolsFirmwareLink, ARunWithNobodyReadingThePtyEndsAndCountsTheDroppedFrames) {
  const fs::path dir = scratch_dir();
  // The bound is a hang detector, far above the ~10 s this takes: the unfixed firmware needs ~30 min.
  const int status = run_tool("timeout 300 " DRIFTLESS_FIRMWARE_EXE " --uncalibrated --serial pty --duration 20 --quiet", dir);
  ASSERT_EQ(status, 0) << "124 means it hung: " << read_text(dir / "stderr.txt");
  const std::string out = read_text(dir / "stdout.txt");
  std::smatch m;
  ASSERT_TRUE(std::regex_search(out, m, std::regex(R"((\d+) encoded, \d+ recorded, (\d+) dropped by a full link)"))) << out;
  EXPECT_GT(std::stoull(m[2].str()), std::stoull(m[1].str()) / 2) << out;  // most of a 20 s stream had nowhere to go
}

}  // namespace
}  // namespace driftless::tools_test
