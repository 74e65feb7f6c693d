// driftless-calibration-page: the page it writes is the one the board reads, and a calibration
// file it cannot use leaves no page behind.
#include <gtest/gtest.h>

#include <fstream>
#include <iterator>
#include <vector>

#include "driftless/firmware/calibration_file.hpp"
#include "driftless/firmware/calibration_page.hpp"
#include "tools_test_support.hpp"

namespace driftless::tools_test {
namespace {

TEST(ToolsCalibrationPage, WritesThePageTheBoardReads) {
  const fs::path dir = scratch_dir();
  std::string error;
  const fw::CalibrationFile file = test_calibration();
  ASSERT_TRUE(fw::write_calibration_file((dir / "cal.toml").string(), file, error)) << error;
  ASSERT_EQ(run_tool(std::string(DRIFTLESS_CALIBRATION_PAGE_EXE) + " " + quoted(dir / "cal.toml") + " --out " + quoted(dir / "page.bin"), dir), 0)
      << read_text(dir / "stderr.txt");
  EXPECT_NE(read_text(dir / "stdout.txt").find("0x08004000"), std::string::npos) << "says where the page goes";
  std::ifstream in(dir / "page.bin", std::ios::binary);
  const std::vector<std::uint8_t> page((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  ASSERT_EQ(page.size(), fw::kCalibrationPageBytes);
  const fw::CalibrationPageRead read = fw::read_calibration_page(page);
  ASSERT_EQ(read.state, fw::CalibrationPageState::loaded) << fw::to_string(read.state);
  EXPECT_EQ(read.calibration.id, est::calibration_id(file.calibration));
  EXPECT_EQ(read.calibration.sensors[1].gyro_scale_misalignment, file.calibration.sensors[1].gyro_scale_misalignment);
}

TEST(ToolsCalibrationPage, RefusesAFileItCannotUseAndWritesNothing) {
  const fs::path dir = scratch_dir();
  std::ofstream(dir / "broken.toml") << "format_version = 1\n[sensor1]\naccel_scale_misalignment = \"not a matrix\"\n";
  EXPECT_EQ(run_tool(std::string(DRIFTLESS_CALIBRATION_PAGE_EXE) + " " + quoted(dir / "broken.toml") + " --out " + quoted(dir / "page.bin"), dir), 1);
  EXPECT_NE(read_text(dir / "stderr.txt").find("no page written"), std::string::npos) << read_text(dir / "stderr.txt");
  EXPECT_FALSE(fs::exists(dir / "page.bin"));
}

}  // namespace
}  // namespace driftless::tools_test
