// End-to-end runs of the driftless-allan program on small generated recordings.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <sstream>
#include <string>

#include "driftless/allan/allan_plot.hpp"
#include "driftless/csv/csv_reader.hpp"
#include "driftless/csv/csv_writer.hpp"
#include "common/program_launcher.hpp"
#include "test_noise.hpp"

namespace driftless::allan {
namespace {

namespace fs = std::filesystem;

constexpr double kGyroDensity = 1e-3;   // rad/√s  -> 3.438 °/√h
constexpr double kAccelDensity = 4e-3;  // (m/s²)/√Hz -> 407.9 µg/√Hz

class AllanCli : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("driftless_allan_cli_" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  // 200 s at 100 Hz of white gyro and accelerometer noise, time stamps jittered by `jitter_s`.
  fs::path recording(const std::string& name, double jitter_s = 0.0) {
    const fs::path path = dir_ / name;
    const auto gyro = testing::white_rate_noise(20'000, kGyroDensity, 0.01, 1);
    const auto accel = testing::white_rate_noise(20'000, kAccelDensity, 0.01, 2);
    csv::CsvWriter writer(path, {"t_s", "gyro_x", "acc_y"});
    for (std::size_t i = 0; i < gyro.size(); ++i) {
      const double jitter = (i % 3 == 1) ? jitter_s : 0.0;
      writer.write_row({0.01 * static_cast<double>(i) + jitter, gyro[i], accel[i]});
    }
    writer.close();
    return path;
  }

  // Runs the program with `args` (shell words); returns its exit status.
  int run(const std::string& args, const std::string& env = "") {
    const std::string command = env + " " + driftless::test::shell_launcher_prefix() + "'" DRIFTLESS_ALLAN_EXE "' " + args + " >'" + (dir_ / "stdout").string() +
                                "' 2>'" + (dir_ / "stderr").string() + "'";
    const int status = std::system(command.c_str());
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  }
  std::string read(const fs::path& path) {
    std::ifstream in(path);
    std::stringstream text;
    text << in.rdbuf();
    return text.str();
  }
  std::string err() { return read(dir_ / "stderr"); }
  std::string out() { return read(dir_ / "stdout"); }

  fs::path dir_;
};

TEST_F(AllanCli, WritesCurveAndReadoutTablesWithExactHeaders) {
  const fs::path input = recording("rec.csv");
  const fs::path out_dir = dir_ / "out";
  ASSERT_EQ(run("'" + input.string() + "' --columns gyro_x,acc_y --no-plot --out '" + out_dir.string() + "'"), 0) << err();
  std::ifstream allan(out_dir / "allan.csv");
  std::string header;
  std::getline(allan, header);
  EXPECT_EQ(header, "column,tau_s,adev,adev_lo,adev_hi,n_terms");
  EXPECT_FALSE(fs::exists(out_dir / "allan.png"));

  csv::CsvReader noise(out_dir / "noise.csv");
  EXPECT_EQ(noise.header(), (std::vector<std::string>{"column", "kind", "arw", "arw_unit", "bias_instability", "bi_unit",
                                                      "tau_bi_s", "rrw", "rrw_unit"}));
  ASSERT_TRUE(noise.next_row());
  EXPECT_EQ(noise.text(0), "gyro_x");
  EXPECT_EQ(noise.text(1), "gyro");
  EXPECT_NEAR(noise.number(2) / (kGyroDensity * 180.0 / std::numbers::pi * 60.0), 1.0, 0.05);
  EXPECT_EQ(noise.text(3), "°/√h");
  EXPECT_EQ(noise.text(4), "");  // white noise has no bias-instability floor: left empty, not invented
  ASSERT_TRUE(noise.next_row());
  EXPECT_EQ(noise.text(1), "accel");
  EXPECT_NEAR(noise.number(2) / (kAccelDensity / 9.80665 * 1e6), 1.0, 0.05);
  EXPECT_EQ(noise.text(3), "µg/√Hz");
  EXPECT_FALSE(noise.next_row());
  EXPECT_NE(out().find("ARW N"), std::string::npos);  // the table is printed too
}

TEST_F(AllanCli, DrawsThePlotWhenGnuplotExistsAndFailsWithStatus3WhenItDoesNot) {
  const fs::path input = recording("rec.csv");
  const std::string args = "'" + input.string() + "' --columns gyro_x,acc_y --out '" + (dir_ / "out").string() + "'";
  if (find_on_path("gnuplot")) {
    ASSERT_EQ(run(args), 0) << err();
    EXPECT_GT(fs::file_size(dir_ / "out" / "allan.png"), 10'000u);
  }
  fs::remove_all(dir_ / "out");
  EXPECT_EQ(run(args, "PATH=/nonexistent"), 3);
  EXPECT_NE(err().find("gnuplot"), std::string::npos);
  EXPECT_TRUE(fs::exists(dir_ / "out" / "allan.csv"));  // the CSVs are the product
  EXPECT_TRUE(fs::exists(dir_ / "out" / "noise.csv"));
}

TEST_F(AllanCli, SeveralFilesAreLabelledFileColon) {
  const fs::path a = recording("raw.csv");
  const fs::path b = recording("corrected.csv");
  ASSERT_EQ(run("'" + a.string() + "' '" + b.string() + "' --columns gyro_x --no-plot --out '" + dir_.string() + "'"), 0)
      << err();
  const std::string noise = read(dir_ / "noise.csv");
  EXPECT_NE(noise.find("raw.csv:gyro_x,gyro"), std::string::npos) << noise;
  EXPECT_NE(noise.find("corrected.csv:gyro_x,gyro"), std::string::npos) << noise;
}

TEST_F(AllanCli, BadInputNamesFileLineAndColumnAndExits1) {
  const fs::path input = dir_ / "bad.csv";
  std::ofstream(input) << "t_s,gyro_x\n0,1\n0.01,2\n0.02,oops\n0.03,4\n";
  EXPECT_EQ(run("'" + input.string() + "' --columns gyro_x --no-plot --out '" + dir_.string() + "'"), 1);
  EXPECT_NE(err().find("bad.csv:4: column 'gyro_x' (field 2): not a number 'oops'"), std::string::npos) << err();

  EXPECT_EQ(run("'" + input.string() + "' --columns gyro_q --no-plot --out '" + dir_.string() + "'"), 1);
  EXPECT_NE(err().find("column 'gyro_q'"), std::string::npos) << err();

  const fs::path untimed = dir_ / "untimed.csv";
  std::ofstream(untimed) << "gyro_x\n1\n2\n3\n4\n5\n";
  EXPECT_EQ(run("'" + untimed.string() + "' --columns gyro_x --no-plot --out '" + dir_.string() + "'"), 1);
  EXPECT_NE(err().find("--rate"), std::string::npos) << err();
  EXPECT_EQ(run("'" + untimed.string() + "' --columns gyro_x --rate 100 --no-plot --out '" + dir_.string() + "'"), 0)
      << err();

  const fs::path unnamed = dir_ / "unnamed.csv";
  std::ofstream(unnamed) << "t_s,temp\n0,1\n0.01,2\n0.02,3\n0.03,4\n0.04,5\n";
  EXPECT_EQ(run("'" + unnamed.string() + "' --columns temp --no-plot --out '" + dir_.string() + "'"), 1);
  EXPECT_NE(err().find("--kind"), std::string::npos) << err();
  EXPECT_EQ(run("'" + unnamed.string() + "' --columns temp --kind accel --no-plot --out '" + dir_.string() + "'"), 0)
      << err();
}

TEST_F(AllanCli, UsageErrorsExit2AndHelpShowsAnExample) {
  EXPECT_EQ(run("--columns gyro_x"), 2);
  EXPECT_EQ(run("'" + (dir_ / "missing.csv").string() + "' --columns gyro_x"), 2);
  EXPECT_EQ(run("--help"), 0);
  EXPECT_NE(out().find("Example"), std::string::npos);
}

TEST_F(AllanCli, IrregularSpacingIsReportedWithHowMuch) {
  const fs::path input = recording("jitter.csv", 0.004);  // every third stamp 4 ms late
  ASSERT_EQ(run("'" + input.string() + "' --columns gyro_x --no-plot --out '" + dir_.string() + "'"), 0) << err();
  EXPECT_NE(err().find("irregular sample spacing: 66.7 % of 19999 intervals"), std::string::npos) << err();
  ASSERT_EQ(run("'" + input.string() + "' --columns gyro_x --rate 100 --no-plot --out '" + dir_.string() + "'"), 0);
  EXPECT_EQ(err().find("irregular"), std::string::npos) << err();
}

// A filter's start-up at the head of corrected.csv: --from-s leaves it out, and the white noise
// after it reads out as it was made.
TEST_F(AllanCli, FromSecondsAnalysesOnlyTheRowsFromThatTime) {
  const fs::path input = dir_ / "startup.csv";
  {
    const auto gyro = testing::white_rate_noise(20'000, kGyroDensity, 0.01, 1);
    csv::CsvWriter writer(input, {"t_s", "gyro_x"});
    for (std::size_t i = 0; i < gyro.size(); ++i) {
      const double t = 0.01 * static_cast<double>(i);
      const double startup = t < 50.0 ? 0.05 * std::exp(-t / 5.0) : 0.0;  // 10 000 °/h decaying
      writer.write_row({t, gyro[i] + startup});
    }
    writer.close();
  }
  const auto first_n_terms = [&] {
    csv::CsvReader curve(dir_ / "allan.csv");
    EXPECT_TRUE(curve.next_row());
    return curve.number(5);
  };
  const std::string args = "'" + input.string() + "' --columns gyro_x --rate 100 --no-plot --out '" + dir_.string() + "'";
  ASSERT_EQ(run(args), 0) << err();
  const double all_rows = first_n_terms();
  ASSERT_EQ(run(args + " --from-s 50"), 0) << err();
  EXPECT_EQ(all_rows - first_n_terms(), 5000.0);  // the 5 000 rows before t = 50 s are gone
  csv::CsvReader noise(dir_ / "noise.csv");
  ASSERT_TRUE(noise.next_row());
  EXPECT_NEAR(noise.number(2) / (kGyroDensity * 180.0 / std::numbers::pi * 60.0), 1.0, 0.05);
  EXPECT_EQ(noise.text(4), "");  // no start-up hump read as a bias-instability floor

  EXPECT_EQ(run(args + " --from-s 500"), 1);
  EXPECT_NE(err().find("no row has t_s >= 500"), std::string::npos) << err();
  EXPECT_EQ(run(args + " --from-s -1"), 2);
}

TEST_F(AllanCli, ScaleConvertsDegreesPerSecondToSi) {
  const fs::path input = dir_ / "dps.csv";
  {
    const auto gyro = testing::white_rate_noise(20'000, kGyroDensity, 0.01, 1);
    csv::CsvWriter writer(input, {"gyro_x_dps"});
    for (double v : gyro) writer.write_row({v * 180.0 / std::numbers::pi});
    writer.close();
  }
  ASSERT_EQ(run("'" + input.string() + "' --columns gyro_x_dps --scale deg --rate 100 --no-plot --out '" +
                dir_.string() + "'"),
            0)
      << err();
  csv::CsvReader noise(dir_ / "noise.csv");
  ASSERT_TRUE(noise.next_row());
  EXPECT_NEAR(noise.number(2) / (kGyroDensity * 180.0 / std::numbers::pi * 60.0), 1.0, 0.05);
}

}  // namespace
}  // namespace driftless::allan
