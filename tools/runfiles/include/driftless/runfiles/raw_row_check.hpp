#pragma once
// What a raw sample must be before the estimator may see it, whether it comes from raw.csv or
// from a recorded DRIFTLESS_RAW_SAMPLE: a finite time after the previous sample's (and not a
// jump no run lives through), finite commands, and each sensor either whole (gyro and accel
// finite; the temperature finite or nan, for no temperature reading) or wholly missing (gyro and
// accel all NaN, the firmware's mark for a sensor that delivered nothing). Anything else would reach the filter as NaN or a time jump and ruin it for the rest
// of the run, silently. A step longer than the estimator's est::kMaxPredictGapS is a damaged stamp.
#include <cstddef>
#include <optional>
#include <string>

#include "driftless/recording/run_rows.hpp"

namespace driftless::run {

struct RawRowProblem {
  std::size_t column = 0;  // index into raw_columns()
  std::string message;
};

std::optional<RawRowProblem> check_raw_row(const RawRow& row, std::optional<double> previous_t_s);

}  // namespace driftless::run
