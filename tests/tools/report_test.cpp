// driftless-report builds every figure and the summary from a short run, with and without truth.
#include <gtest/gtest.h>

#include "driftless/recording/tlog.hpp"
#include "driftless/runfiles/mavlink_rows.hpp"
#include "driftless/recording/run_writers.hpp"
#include "tools_test_support.hpp"

namespace driftless::tools_test {
namespace {

run::Vec3 arr(const Eigen::Vector3d& v) { return {v.x(), v.y(), v.z()}; }

// A run folder (via driftless-recv of a synthetic tlog) and the matching truth.csv.
// `filter_truth`: truth.csv also has the filters' truth (here the raw bias again, as for a unit
// without calibration errors); without it the file is one from before those columns.
fs::path make_run(const fs::path& dir, bool filter_truth = false) {
  const SyntheticStream s = make_stream(4000, 31);
  {
    std::ofstream out(dir / "unit.tlog", std::ios::binary);
    mav::TlogWriter writer(out);
    for (const auto& frame : s.frames) writer.write(1, frame.bytes);
  }
  EXPECT_EQ(run_tool(DRIFTLESS_RECV_EXE " " + quoted(dir / "unit.tlog") + " --out " + quoted(dir / "run"), dir), 0);
  run::TruthWriter truth(dir / "truth.csv");
  for (const auto& m : s.raw) {
    run::TruthRow t;
    t.t_s = static_cast<double>(m.time_usec) / 1e6;
    t.omega_radps = arr(kOmegaB);
    t.force_mps2 = arr(kForceB);
    t.theta_rad = {static_cast<double>(m.cmd_angle1), static_cast<double>(m.cmd_angle2)};
    t.gyro_bias_radps = {arr(kGyroBias[0]), arr(kGyroBias[1])};
    t.accel_bias_mps2 = {arr(kAccelBias[0]), arr(kAccelBias[1])};
    t.temp_c = {static_cast<double>(m.temp1), static_cast<double>(m.temp2)};
    if (filter_truth) {
      t.filter_gyro_bias_radps = t.gyro_bias_radps;
      t.filter_accel_bias_mps2 = t.accel_bias_mps2;
    }
    truth.write(t);
  }
  truth.close();
  return dir / "run";
}

void expect_png(const fs::path& path) {
  ASSERT_TRUE(fs::exists(path)) << path;
  ASSERT_GT(fs::file_size(path), 2000u) << path;
  const std::string head = read_text(path).substr(0, 8);
  EXPECT_EQ(head, std::string("\x89PNG\r\n\x1a\n", 8)) << path;
}

TEST(ToolsReport, BuildsEveryFigureAndTheSummaryWithTruth) {
  const fs::path dir = scratch_dir();
  const fs::path run_dir = make_run(dir);
  ASSERT_EQ(run_tool(DRIFTLESS_REPORT_EXE " " + quoted(run_dir) + " --truth " + quoted(dir / "truth.csv") + " --out " +
                         quoted(dir / "report") + " --coast-start 5 --coast-s 10", dir), 0)
      << read_text(dir / "stderr.txt");
  for (const char* png : {"gyro_lowpass.png", "allan.png", "bias_estimates.png", "bias_error.png", "coast_attitude.png"}) {
    expect_png(dir / "report" / png);
  }
  const std::string md = read_text(dir / "report" / "summary.md");
  EXPECT_NE(md.find("Final bias estimates vs truth"), std::string::npos);
  // An old truth.csv: the table says its truth is the raw bias, which a calibrated filter does not hold.
  EXPECT_NE(md.find("truth = the raw sensor bias"), std::string::npos) << md;
  EXPECT_NE(md.find("Largest |error| / σ"), std::string::npos) << md;
  EXPECT_NE(md.find("| duration | "), std::string::npos);
  EXPECT_NE(md.find("Angle random walk"), std::string::npos);
  EXPECT_NE(md.find("t = 5.0 … 15.0 s"), std::string::npos) << md;
  EXPECT_EQ(md.find("not drawn"), std::string::npos) << md;
  EXPECT_NE(read_text(dir / "stdout.txt").find("Residual bias"), std::string::npos);
}

TEST(ToolsReport, TheFiltersTruthIsUsedWhenTruthCsvHasIt) {
  const fs::path dir = scratch_dir();
  const fs::path run_dir = make_run(dir, true);
  ASSERT_EQ(run_tool(DRIFTLESS_REPORT_EXE " " + quoted(run_dir) + " --truth " + quoted(dir / "truth.csv") + " --out " +
                         quoted(dir / "report") + " --coast-start 5 --coast-s 10", dir), 0)
      << read_text(dir / "stderr.txt");
  const std::string md = read_text(dir / "report" / "summary.md");
  EXPECT_NE(md.find("truth = the bias each filter should hold"), std::string::npos) << md;
  EXPECT_NE(read_text(dir / "report" / "bias_error.gp").find("the bias each filter should hold"), std::string::npos);
}

TEST(ToolsReport, WithoutTruthSaysTheResidualIsNotKnowable) {
  const fs::path dir = scratch_dir();
  const fs::path run_dir = make_run(dir);
  ASSERT_EQ(run_tool(DRIFTLESS_REPORT_EXE " " + quoted(run_dir), dir), 0) << read_text(dir / "stderr.txt");
  for (const char* png : {"gyro_lowpass.png", "allan.png", "bias_estimates.png", "coast_attitude.png"}) expect_png(run_dir / png);
  EXPECT_FALSE(fs::exists(run_dir / "bias_error.png"));
  EXPECT_NE(read_text(run_dir / "summary.md").find("not knowable"), std::string::npos);
}

// The raw gyros are de-rotated with the calibration's end points, as the firmware does; without
// one, with the nominal geometry; a file that cannot be used stops the report.
TEST(ToolsReport, RawGyrosAreDeRotatedWithTheCalibrationGiven) {
  const fs::path dir = scratch_dir();
  const fs::path run_dir = make_run(dir);
  std::string error;
  const fw::CalibrationFile calibration = test_calibration();
  ASSERT_TRUE(fw::write_calibration_file((dir / "cal.toml").string(), calibration, error)) << error;
  // With the truth: only the true rate, mapped into each sensor's frame, depends on the geometry.
  const std::string truth = " --truth " + quoted(dir / "truth.csv");
  ASSERT_EQ(run_tool(DRIFTLESS_REPORT_EXE " " + quoted(run_dir) + truth + " --out " + quoted(dir / "nominal"), dir), 0)
      << read_text(dir / "stderr.txt");
  EXPECT_NE(read_text(dir / "stdout.txt").find("geometry of: uncalibrated"), std::string::npos) << read_text(dir / "stdout.txt");
  ASSERT_EQ(run_tool(DRIFTLESS_REPORT_EXE " " + quoted(run_dir) + truth + " --calibration " + quoted(dir / "cal.toml") +
                         " --out " + quoted(dir / "calibrated"), dir), 0)
      << read_text(dir / "stderr.txt");
  EXPECT_NE(read_text(dir / "stdout.txt").find("geometry of: calibration " + fw::format_calibration_id(calibration.calibration.id)),
            std::string::npos)
      << read_text(dir / "stdout.txt");
  // A figure's script without its "set output" line (which names the folder): data and layout.
  const auto script = [&](const char* folder, const char* name) {
    std::istringstream in(read_text(dir / folder / name));
    std::string kept;
    for (std::string line; std::getline(in, line);)
      if (line.rfind("set output", 0) != 0) kept += line + "\n";
    return kept;
  };
  EXPECT_NE(script("nominal", "gyro_lowpass.gp"), script("calibrated", "gyro_lowpass.gp"));
  // The bias estimates come from the unit's stream and do not depend on it.
  EXPECT_EQ(script("nominal", "bias_estimates.gp"), script("calibrated", "bias_estimates.gp"));

  std::ofstream(dir / "broken.toml") << "format = \"driftless-calibration\"\n";
  EXPECT_EQ(run_tool(DRIFTLESS_REPORT_EXE " " + quoted(run_dir) + " --calibration " + quoted(dir / "broken.toml") + " --out " +
                         quoted(dir / "broken"), dir), 2);
  EXPECT_NE(read_text(dir / "stderr.txt").find("broken.toml"), std::string::npos) << read_text(dir / "stderr.txt");
}

// Whether the unit ran calibrated, and with which calibration, is what the unit said (status.csv);
// a report given another calibration says so; a run folder without status.csv says it cannot know.
TEST(ToolsReport, TheSummarySaysWhetherAndWithWhichCalibrationTheUnitRan) {
  const fs::path dir = scratch_dir();
  const fs::path run_dir = make_run(dir);
  ASSERT_TRUE(fs::exists(run_dir / "status.csv"));
  const auto report = [&](const std::string& extra) {
    EXPECT_EQ(run_tool(DRIFTLESS_REPORT_EXE " " + quoted(run_dir) + " --out " + quoted(dir / "report") + extra, dir), 0)
        << read_text(dir / "stderr.txt");
    return read_text(dir / "report" / "summary.md");
  };
  std::string md = report("");
  EXPECT_NE(md.find("| the unit ran | uncalibrated (the unit's DRIFTLESS_STATUS, "), std::string::npos) << md;
  EXPECT_NE(md.find("| raw gyros de-rotated with | uncalibrated"), std::string::npos) << md;

  std::string error;
  const fw::CalibrationFile calibration = test_calibration();
  ASSERT_TRUE(fw::write_calibration_file((dir / "cal.toml").string(), calibration, error)) << error;
  md = report(" --calibration " + quoted(dir / "cal.toml"));
  EXPECT_NE(md.find("**not the calibration this report was given (" + fw::format_calibration_id(calibration.calibration.id) +
                    ")**"),
            std::string::npos)
      << md;

  // The unit's own id, as a calibrated unit sends it: the summary names it.
  std::string status = read_text(run_dir / "status.csv");
  std::string rewritten;
  std::istringstream lines(status);
  for (std::string line; std::getline(lines, line);) {
    if (rewritten.empty()) {
      rewritten = line + "\n";
      continue;
    }
    std::vector<std::string> cells;
    std::istringstream row(line);
    for (std::string cell; std::getline(row, cell, ',');) cells.push_back(cell);
    cells[3] = std::to_string(calibration.calibration.id);
    for (std::size_t k = 0; k < cells.size(); ++k) rewritten += (k == 0 ? "" : ",") + cells[k];
    rewritten += "\n";
  }
  std::ofstream(run_dir / "status.csv") << rewritten;
  md = report(" --calibration " + quoted(dir / "cal.toml"));
  EXPECT_NE(md.find("| the unit ran | calibrated, calibration " + fw::format_calibration_id(calibration.calibration.id) + " ("),
            std::string::npos)
      << md;
  EXPECT_EQ(md.find("not the calibration"), std::string::npos) << md;

  fs::remove(run_dir / "status.csv");
  md = report("");
  EXPECT_NE(md.find("| the unit ran | not known from this run folder (no status.csv"), std::string::npos) << md;
}

TEST(ToolsReport, MissingRunFileIsAnErrorNamingIt) {
  const fs::path dir = scratch_dir();
  fs::create_directories(dir / "empty");
  EXPECT_EQ(run_tool(DRIFTLESS_REPORT_EXE " " + quoted(dir / "empty"), dir), 1);
  EXPECT_NE(read_text(dir / "stderr.txt").find("corrected.csv: missing"), std::string::npos) << read_text(dir / "stderr.txt");
}

}  // namespace
}  // namespace driftless::tools_test
