#pragma once
// The driftless program's options, as a person types them.
#include <CLI/CLI.hpp>

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace driftless::app {

struct Options {
  std::string hal = "sim";
  std::string config_path;
  std::string scenario = "lab";
  std::string preset = "datasheet";
  double duration_s = -1.0;  // negative: the scenario's length (simulated), for ever (hardware)
  std::uint64_t seed = 1;
  std::optional<std::uint64_t> unit_seed;
  std::string serial = "none";
  int baud = 0;
  std::string record_path;
  std::string truth_path;
  std::string calibration_path;
  std::string signing_key_path;
  bool uncalibrated = false;
  bool quiet = false;
  std::vector<std::string> faults;  // --fault KIND@T[:D[:TARGET]], simulated unit only
  double loop_deadline_s = 0.0;      // 0: the default for the HAL (loop_deadline())
  std::string state_dir;             // empty: $STATE_DIRECTORY, else none

  bool simulated() const { return hal == "sim"; }
};

// Declares every option of `options` on `cli`, with the help text and examples.
void describe_command_line(CLI::App& cli, Options& options);

}  // namespace driftless::app
