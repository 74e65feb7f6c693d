// The unit configuration loader, and the driftless program's [[fault]] reader of the same file, on
// arbitrary text. Checked: a configuration comes back exactly when there is no issue, it passes its
// own validation (and the estimator's) again, faults come back only without issues and each one is
// one the simulated unit takes, and every issue names its source and field and says something.
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "driftless/estimator/estimator.hpp"
#include "driftless/estimator/estimator_config.hpp"
#include "driftless/firmware/config_file.hpp"
#include "fault_table.hpp"
#include "fuzz_check.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  const std::string source = "fuzz/driftless.toml";
  const driftless::fw::ConfigLoad load = driftless::fw::load_config_text(text, source);
  FUZZ_CHECK(load.config.has_value() == load.issues.empty(), "a configuration exactly when there is no issue");
  const driftless::app::FaultTableLoad faults = driftless::app::load_fault_tables(text, source);
  FUZZ_CHECK(faults.issues.empty() || faults.faults.empty(), "no faults when there is an issue");
  for (const auto& fault : faults.faults) driftless::sim::validate(fault);  // throws (and so crashes) if not
  std::vector<driftless::fw::ConfigIssue> issues = load.issues;
  issues.insert(issues.end(), faults.issues.begin(), faults.issues.end());
  for (const auto& issue : issues) {
    FUZZ_CHECK(issue.file == source, "an issue names the source");
    FUZZ_CHECK(!issue.field.empty() && !issue.message.empty(), "an issue names a field and says what is wrong");
    FUZZ_CHECK(issue.line >= 0, "line numbers are not negative");
    FUZZ_CHECK(!driftless::fw::format_issue(issue).empty(), "an issue can be printed");
  }
  if (load.config) {
    FUZZ_CHECK(driftless::fw::validate_unit_config(*load.config, source).empty(), "a loaded configuration is valid");
    FUZZ_CHECK(driftless::est::validate(load.config->estimator).empty(), "and valid for the estimator");
    const driftless::est::Estimator<double> estimator(load.config->estimator);  // what the firmware does next
  }
  return 0;
}
