#include "driftless/cli/number_checks.hpp"

#include <fmt/format.h>

#include <cmath>
#include <string>

namespace driftless::cli {
namespace {

// An empty string when `input` is a finite number for which `accept` holds, else why not.
template <typename Accept>
CLI::Validator finite_number_check(std::string description, Accept accept) {
  return CLI::Validator(
      [description, accept](std::string& input) -> std::string {
        double value = 0.0;
        if (!CLI::detail::lexical_cast(input, value)) return fmt::format("'{}' is not a number", input);
        if (!std::isfinite(value) || !accept(value)) return fmt::format("{} is not {}", input, description);
        return {};
      },
      description);
}

}  // namespace

CLI::Validator positive_number() {
  return finite_number_check("a finite number above 0", [](double v) { return v > 0.0; });
}

CLI::Validator non_negative_number() {
  return finite_number_check("a finite number, 0 or above", [](double v) { return v >= 0.0; });
}

CLI::Validator number_between(double min, double max) {
  return finite_number_check(fmt::format("a number from {:g} to {:g}", min, max),
                             [min, max](double v) { return v >= min && v <= max; });
}

}  // namespace driftless::cli
