// driftless-calibrate as a program: reads raw.csv, prints the summary, writes a file that loads;
// refuses a recording that does not follow the procedure with exit status 1 and writes nothing.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <sys/wait.h>

#include "common/program_launcher.hpp"
#include "driftless/firmware/calibration_file.hpp"
#include "driftless/firmware/unit_config.hpp"
#include "driftless/recording/run_writers.hpp"
#include "procedure_simulator.hpp"

namespace driftless::cal {
namespace {

namespace fs = std::filesystem;

struct Result {
  int status = -1;
  std::string output;
};

Result run_program(const std::string& arguments, const fs::path& folder) {
  const fs::path log = folder / "output.txt";
  const std::string command = driftless::test::shell_launcher_prefix() + DRIFTLESS_CALIBRATE_EXE + " " + arguments + " > " + log.string() + " 2>&1";
  const int raw = std::system(command.c_str());
  Result r;
  r.status = WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
  std::ifstream in(log);
  std::stringstream text;
  text << in.rdbuf();
  r.output = text.str();
  return r;
}

fs::path write_raw_csv(const test::SimulatorOptions& o, const fs::path& folder, const std::string& name) {
  const fw::UnitConfig config;
  const test::SimulatedProcedure sim = test::simulate_procedure(o, config.estimator);
  const fs::path path = folder / name;
  run::RawWriter writer(path);
  for (const run::RawRow& row : sim.recording.rows) writer.write(row);
  writer.close();
  return path;
}

class CalibrateProgram : public ::testing::Test {
 protected:
  void SetUp() override {
    folder_ = fs::temp_directory_path() / ("driftless_calibrate_" + std::to_string(::getpid()));
    fs::create_directories(folder_);
  }
  void TearDown() override { fs::remove_all(folder_); }
  fs::path folder_;
};

TEST_F(CalibrateProgram, FitsARawCsvAndWritesALoadableFile) {
  test::SimulatorOptions o;
  o.seed = 21;
  const fs::path raw = write_raw_csv(o, folder_, "raw.csv");
  const fs::path out = folder_ / "cal.toml";
  const Result r = run_program(raw.string() + " --latitude-deg 52 --out " + out.string(), folder_);
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find("gyro g-sensitivity G"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("wrote " + out.string()), std::string::npos) << r.output;
  const fw::CalibrationLoad load = fw::load_calibration_file(out.string());
  for (const auto& issue : load.issues) ADD_FAILURE() << fw::format_issue(issue);
  ASSERT_TRUE(load.file);
  EXPECT_EQ(load.file->latitude_deg, 52.0);
  EXPECT_EQ(load.file->recordings, std::vector<std::string>{raw.string()});
  EXPECT_NE(r.output.find(fw::format_calibration_id(load.file->calibration.id)), std::string::npos);
}

TEST_F(CalibrateProgram, RefusesAnIncompleteProcedureAndWritesNothing) {
  test::SimulatorOptions o;
  o.steps = {{0}, {1}, {2}, {3}, {4}};
  const fs::path raw = write_raw_csv(o, folder_, "raw.csv");
  const fs::path out = folder_ / "cal.toml";
  const Result r = run_program(raw.string() + " --latitude-deg 52 --out " + out.string(), folder_);
  EXPECT_EQ(r.status, 1) << r.output;
  EXPECT_NE(r.output.find("orientation '-y up' not found (found: +z, -z, +x, -x, +y)"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(out));
}

TEST_F(CalibrateProgram, LatitudeIsRequired) {
  test::SimulatorOptions o;
  o.steps = {{0}};
  const fs::path raw = write_raw_csv(o, folder_, "raw.csv");
  const Result r = run_program(raw.string(), folder_);
  EXPECT_EQ(r.status, 2) << r.output;  // a bad command line, as every program says it
  EXPECT_NE(r.output.find("--latitude-deg"), std::string::npos) << r.output;
}

}  // namespace
}  // namespace driftless::cal
