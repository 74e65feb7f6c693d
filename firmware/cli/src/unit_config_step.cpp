#include "driftless/cli/unit_config_step.hpp"

#include <fmt/format.h>

#include "driftless/cli/cli.hpp"
#include "driftless/firmware/config_file.hpp"

namespace driftless::cli {

fw::UnitConfig unit_config_or_stop(std::string_view program, const std::string& path) {
  fw::ConfigLoad load;
  if (path.empty()) {
    load.config = fw::UnitConfig{};
    load.issues = fw::validate_unit_config(*load.config, "built-in defaults");
  } else {
    load = fw::load_config_file(path);
  }
  for (const fw::ConfigIssue& issue : load.issues) report(program, fw::format_issue(issue));
  if (!load.issues.empty() || !load.config) {
    throw Stop{kBadCommandLine, fmt::format("{} has {} problem(s); nothing was done", path.empty() ? "the built-in configuration" : path,
                                            load.issues.size())};
  }
  return *load.config;
}

}  // namespace driftless::cli
