// Every example every program prints under "Example(s):" in its --help runs as printed. Each
// program's examples run top to bottom in a folder of their own, as a user would type them; the
// inputs they name but do not make are made first. An example that needs hardware this machine
// has not (a serial device, a board's config in /etc) must fail on that, named, and not on its
// command line.
#include <gtest/gtest.h>

#include <algorithm>
#include <regex>
#include <sstream>
#include <thread>

#include "tools_test_support.hpp"

namespace driftless::tools_test {
namespace {

using Program = ToolProgram;

const std::vector<Program>& programs() { return tool_programs(); }

std::string exe_of(const std::string& name) {
  for (const Program& p : programs()) {
    if (name == p.name) return p.exe;
  }
  return "";
}

// The example lines of a --help text: those after "Example:"/"Examples:" that start with two
// spaces and a program's name, without the comment after "   #" or "   (".
std::vector<std::string> examples_in(const std::string& help) {
  std::vector<std::string> out;
  std::istringstream in(help);
  std::string line;
  bool in_examples = false;
  while (std::getline(in, line)) {
    if (line == "Example:" || line == "Examples:") {
      in_examples = true;
      continue;
    }
    if (!in_examples) continue;
    if (line.rfind("  driftless", 0) != 0) {
      in_examples = false;
      continue;
    }
    std::string command = line.substr(2);
    for (const char* comment : {"   #", "   ("}) {
      if (const auto at = command.find(comment); at != std::string::npos) command.resize(at);
    }
    while (!command.empty() && command.back() == ' ') command.pop_back();
    out.push_back(command);
  }
  return out;
}

std::vector<std::string> words_of(const std::string& command) {
  std::istringstream in(command);
  std::vector<std::string> words;
  for (std::string w; in >> w;) words.push_back(w);
  return words;
}

// The example with the program's name replaced by the built program.
std::string runnable(const std::string& example) {
  const auto space = example.find(' ');
  const std::string name = example.substr(0, space);
  const std::string exe = exe_of(name);
  return exe.empty() ? "" : exe + (space == std::string::npos ? "" : example.substr(space));
}

// What an example needs that this machine has not: a serial device, or a board's file in /etc.
std::optional<std::string> missing_hardware(const std::string& example) {
  for (const std::string& w : words_of(example)) {
    if ((w.rfind("/dev/", 0) == 0 || w.rfind("/etc/", 0) == 0) && !fs::exists(w)) return w;
  }
  return std::nullopt;
}

// The inputs an example reads that no earlier example of its program makes.
void make_inputs(const fs::path& dir) {
  fs::create_directories(dir / "run1");
  std::string error;
  ASSERT_TRUE(fw::write_calibration_file((dir / "calibration.toml").string(), test_calibration(), error)) << error;
  fs::copy_file(dir / "calibration.toml", dir / "cal.toml");
  // The unit's stream and its CSV files, from a short simulated run received as a user would.
  ASSERT_EQ(run_tool(DRIFTLESS_FIRMWARE_EXE " --scenario lab --uncalibrated --duration 90 --quiet --record " +
                         quoted(dir / "run1" / "stream.tlog"), dir),
            0)
      << read_text(dir / "stderr.txt");
  ASSERT_EQ(run_tool(DRIFTLESS_RECV_EXE " " + quoted(dir / "run1" / "stream.tlog") + " --out " + quoted(dir / "run1"), dir), 0);
  fs::copy(dir / "run1", dir / "run2");  // a second run to compare with
  // driftless-replay --config: the configuration the unit ran with (its built-in defaults here).
  std::ofstream(dir / "unit.toml") << "# the built-in defaults\n";
  // A logger's CSV in °/s and g at 99.317 Hz, as the Allan example reads it: white noise.
  std::ofstream mpu(dir / "mpu.csv");
  mpu << "time_s,gyro_x_dps,acc_x_g\n";
  Lcg noise(7);
  for (int k = 0; k < 20000; ++k) mpu << k / 99.317 << ',' << 0.05 * noise.uniform() << ',' << 0.002 * noise.uniform() << '\n';
  // driftless-pair-recording: a still IMU's recording, Z up reading -1 g, and the replay's 100 Hz config.
  std::ofstream still(dir / "mpu6050_static_10min.csv");
  still << "t_s,gyro_x_dps,gyro_y_dps,gyro_z_dps,acc_x_g,acc_y_g,acc_z_g,temp_C\n";
  for (int k = 0; k < 12000; ++k) {
    still << k / 99.317 << ',' << 4.5 + 0.05 * noise.uniform() << ',' << 0.05 + 0.05 * noise.uniform() << ',' << 1.1 + 0.05 * noise.uniform()
          << ',' << 0.04 + 0.002 * noise.uniform() << ',' << 0.07 + 0.002 * noise.uniform() << ',' << -1.03 + 0.002 * noise.uniform()
          << ",25.3\n";
  }
  std::ofstream(dir / "rate100.toml") << "sample_rate_hz = 100\n";
}

// "serial: pty /dev/pts/N" from a firmware started in the background, and the folder it runs in.
std::string wait_for_pty(const fs::path& stdout_path) {
  for (int k = 0; k < 600; ++k) {
    std::smatch m;
    const std::string text = read_text(stdout_path);
    if (std::regex_search(text, m, std::regex(R"(serial: pty (\S+))"))) return m[1].str();
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  return "";
}

class ToolsHelpExamples : public ::testing::TestWithParam<Program> {};

TEST_P(ToolsHelpExamples, EveryExampleRunsAsPrinted) {
  const Program& program = GetParam();
  const fs::path dir = scratch_dir();
  ASSERT_EQ(run_tool(std::string(program.exe) + " --help", dir), 0);
  const std::vector<std::string> examples = examples_in(read_text(dir / "stdout.txt"));
  if (std::string(program.name) == "driftless-bench") {
    EXPECT_TRUE(examples.empty());  // it prints none; were it to, they would run here
    return;
  }
  ASSERT_FALSE(examples.empty()) << program.name << " --help shows no example";
  make_inputs(dir);
  if (HasFatalFailure()) return;
  // The examples name their files relative to where they are typed. Each test is a process of
  // its own (ctest), so changing its working folder touches no other test.
  const fs::path previous = fs::current_path();
  fs::current_path(dir);
  struct Restore {
    fs::path to;
    ~Restore() { fs::current_path(to); }
  } restore{previous};

  for (const std::string& example : examples) {
    SCOPED_TRACE(example);
    const std::string command = runnable(example);
    ASSERT_FALSE(command.empty()) << "not a program of this project";
    if (const auto device = missing_hardware(example)) {
      // Refused for the absent device or file, by name, never for its command line's form.
      const int status = run_tool(command, dir);
      const std::string err = read_text(dir / "stderr.txt");
      EXPECT_NE(status, 0);
      EXPECT_NE(err.find(*device), std::string::npos) << err;
      EXPECT_EQ(err.find("--help"), std::string::npos) << "refused as a bad command line: " << err;
      continue;
    }
    if (example.find("--serial pty") != std::string::npos) {
      // The unit on a pseudo-terminal, and the receiver its comment names on the printed path.
      const std::string background = "(" + driftless::test::shell_launcher_prefix() + command +
                                     " >" + quoted(dir / "pty_unit.txt") + " 2>&1; echo $? >" +
                                     quoted(dir / "pty_unit_status.txt") + ") &";
      ASSERT_EQ(std::system(background.c_str()), 0);
      const std::string pty = wait_for_pty(dir / "pty_unit.txt");
      ASSERT_FALSE(pty.empty()) << read_text(dir / "pty_unit.txt");
      EXPECT_EQ(run_tool(DRIFTLESS_RECV_EXE " " + pty + " --out run/", dir), 0)
          << read_text(dir / "stderr.txt");
      for (int k = 0; k < 600 && !fs::exists(dir / "pty_unit_status.txt"); ++k)
        std::this_thread::sleep_for(std::chrono::milliseconds(50));
      EXPECT_EQ(read_text(dir / "pty_unit_status.txt"), "0\n") << read_text(dir / "pty_unit.txt");
      EXPECT_GT(read_text(dir / "run" / "corrected.csv").size(), 100000u);
      continue;
    }
    const int status = run_tool(command, dir);
    EXPECT_EQ(status, 0) << read_text(dir / "stdout.txt") << read_text(dir / "stderr.txt");
  }
}

INSTANTIATE_TEST_SUITE_P(ToolsHelp, ToolsHelpExamples, ::testing::ValuesIn(programs()),
                         [](const ::testing::TestParamInfo<Program>& param_info) {
                           std::string name = param_info.param.name;
                           std::replace(name.begin(), name.end(), '-', '_');
                           return name;
                         });

}  // namespace
}  // namespace driftless::tools_test
