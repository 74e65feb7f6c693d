#pragma once
// Checks for numeric options. CLI11's own (PositiveNumber, NonNegativeNumber, Range) let NaN
// through, since every comparison with NaN is false, accept infinity as a positive number, and
// print their bounds with std::to_string (309 digits for the largest double). These refuse both
// and name their bounds as a person writes them.
#include <CLI/CLI.hpp>

namespace driftless::cli {

CLI::Validator positive_number();                     // finite and > 0
CLI::Validator non_negative_number();                 // finite and >= 0
CLI::Validator number_between(double min, double max);  // finite and in [min, max]

}  // namespace driftless::cli
