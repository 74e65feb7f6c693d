// driftless-allan's input path on arbitrary text: the CSV table read as the program reads it (the
// time column and a rate column, non-finite cells rejected), the sample interval from the time
// stamps, then the overlapping Allan deviation. Checked: only the documented exceptions escape
// (csv::CsvError, std::invalid_argument); every value read is finite and the columns are equally
// long; a sample interval is positive; the curve has ascending averaging times and each point's
// deviation lies inside its confidence interval.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

#include "driftless/allan/allan_deviation.hpp"
#include "driftless/allan/sample_interval.hpp"
#include "driftless/csv/csv_error.hpp"
#include "driftless/csv/csv_reader.hpp"
#include "fuzz_check.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace driftless;
  const csv::CsvText table{std::string(reinterpret_cast<const char*>(data), size), "fuzz/corrected.csv"};
  csv::NumericColumns columns;
  try {
    columns = csv::read_numeric_columns(table, {"gyro_x", "t_s"});
  } catch (const csv::CsvError&) {
    return 0;
  }
  const std::vector<double>& rate = columns.column("gyro_x");
  const std::vector<double>& t_s = columns.column("t_s");
  FUZZ_CHECK(rate.size() == t_s.size() && !rate.empty(), "columns of one table are equally long and not empty");
  for (std::size_t i = 0; i < rate.size(); ++i)
    FUZZ_CHECK(std::isfinite(rate[i]) && std::isfinite(t_s[i]), "non-finite cells are rejected");

  allan::SampleSpacing spacing;
  try {
    spacing = allan::analyse_sample_spacing(t_s);
  } catch (const std::invalid_argument&) {
    return 0;
  }
  FUZZ_CHECK(spacing.median_s > 0.0 && spacing.intervals == t_s.size() - 1, "a positive interval from every pair");
  FUZZ_CHECK(spacing.min_s <= spacing.median_s && spacing.median_s <= spacing.max_s, "the median lies in the range");

  allan::AllanCurve curve;
  try {
    curve = allan::overlapping_allan_deviation(rate, spacing.median_s);
  } catch (const std::invalid_argument&) {
    return 0;
  }
  FUZZ_CHECK(curve.samples == rate.size(), "the curve counts the samples");
  for (std::size_t i = 0; i < curve.points.size(); ++i) {
    const allan::AllanPoint& p = curve.points[i];
    FUZZ_CHECK(p.m >= 1 && p.m <= rate.size() / 2, "averaging factors within 1..N/2");
    if (i > 0) FUZZ_CHECK(p.tau_s > curve.points[i - 1].tau_s, "ascending averaging times");
    FUZZ_CHECK(!(p.adev < 0.0), "a deviation is not negative");
    if (std::isfinite(p.adev) && std::isfinite(p.adev_lo) && std::isfinite(p.adev_hi))
      FUZZ_CHECK(p.adev_lo <= p.adev && p.adev <= p.adev_hi, "the deviation lies inside its confidence interval");
  }
  return 0;
}
