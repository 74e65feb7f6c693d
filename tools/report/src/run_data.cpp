#include "run_data.hpp"

#include <cmath>

#include <algorithm>
#include <stdexcept>

#include "driftless/estimator/estimator.hpp"
#include "driftless/runfiles/run_readers.hpp"

namespace driftless::report {
namespace {

template <typename Row>
void require_increasing_time(const std::vector<Row>& rows, const std::filesystem::path& path) {
  for (std::size_t k = 1; k < rows.size(); ++k) {
    if (!(rows[k].t_s > rows[k - 1].t_s)) {
      // Data row k is on file line k + 2 (line 1 is the header).
      throw std::runtime_error(path.string() + ":" + std::to_string(k + 2) + ": column 't_s' (field 1): time " +
                               std::to_string(rows[k].t_s) + " s does not increase (previous row " +
                               std::to_string(rows[k - 1].t_s) + " s)");
    }
  }
}

}  // namespace

bool sensor_settled(std::uint16_t flags, int sensor) {
  const std::uint16_t used = sensor == 0 ? est::output_flags::sensor1_used : est::output_flags::sensor2_used;
  return (flags & used) != 0 && (flags & est::output_flags::degraded) == 0;
}

bool output_valid(std::uint16_t flags) { return (flags & est::output_flags::degraded) == 0; }

double RunData::converged_t_s() const {
  if (bias.empty()) return t_begin();
  const run::BiasRow& last = bias.back();
  for (const run::BiasRow& row : bias) {
    bool converged = true;
    for (std::size_t i = 0; i < 2; ++i) {
      for (std::size_t a = 0; a < 3; ++a) converged = converged && row.gyro_sigma_radps[i][a] <= 2.0 * last.gyro_sigma_radps[i][a];
    }
    if (converged) return row.t_s;
  }
  return last.t_s;
}

std::size_t RunData::truth_index(double t_s) const {
  const auto it = std::lower_bound(truth.begin(), truth.end(), t_s,
                                   [](const run::TruthRow& row, double t) { return row.t_s < t; });
  if (it == truth.end()) return truth.size() - 1;
  if (it == truth.begin()) return 0;
  const auto before = it - 1;
  return static_cast<std::size_t>(((t_s - before->t_s) <= (it->t_s - t_s) ? before : it) - truth.begin());
}

const run::TruthRow* RunData::bias_truth_row(double t_s) const {
  if (truth.empty()) return nullptr;
  const std::size_t nearest = truth_index(t_s);
  if (!filter_truth) return &truth[nearest];
  for (std::size_t i = nearest + 1; i-- > 0;) {
    if (truth[i].t_s < t_s - 10.0) break;
    if (std::isfinite(truth[i].filter_gyro_bias_radps[0][0])) return &truth[i];
  }
  return nullptr;
}

const run::Vec3& RunData::bias_truth(const run::TruthRow& row, bool filter, bool gyro, std::size_t sensor) {
  if (filter) return gyro ? row.filter_gyro_bias_radps[sensor] : row.filter_accel_bias_mps2[sensor];
  return gyro ? row.gyro_bias_radps[sensor] : row.accel_bias_mps2[sensor];
}

std::string RunData::bias_truth_description(bool markdown) const {
  if (truth.empty()) return "no truth given";
  // gnuplot's enhanced text takes '_' for a subscript: figures name the columns without it.
  const std::string columns = markdown ? "truth.csv's `*_filter` columns" : "truth.csv's filter columns";
  if (filter_truth) {
    return "truth = the bias each filter should hold: the true bias after the calibration's correction, g-sensitivity "
           "compensated (" + columns + ")";
  }
  return "truth = the raw sensor bias (" + columns + " are missing: written by an older driftless); with a calibration "
         "loaded the filters estimate the bias after its correction, so the difference is not their error";
}

RunData load_run(const std::filesystem::path& dir, const std::optional<std::filesystem::path>& truth_file) {
  RunData data;
  data.dir = dir;
  if (!std::filesystem::is_directory(dir)) throw std::runtime_error(dir.string() + ": not a folder");
  const auto corrected_path = dir / run::kCorrectedFile;
  const auto bias_path = dir / run::kBiasFile;
  const auto raw_path = dir / run::kRawFile;
  for (const auto& required : {corrected_path, bias_path}) {
    if (!std::filesystem::exists(required)) {
      throw std::runtime_error(required.string() + ": missing (a run folder from driftless-recv or driftless-replay has it)");
    }
  }
  data.corrected = run::read_corrected_file(corrected_path, &data.notes);
  if (data.corrected.size() < 2) throw std::runtime_error(corrected_path.string() + ": fewer than 2 data rows");
  require_increasing_time(data.corrected, corrected_path);
  data.bias = run::read_bias_file(bias_path, &data.notes);
  require_increasing_time(data.bias, bias_path);

  if (std::filesystem::exists(raw_path)) {
    data.raw = run::read_raw_file(raw_path, &data.notes);
    require_increasing_time(data.raw, raw_path);
    data.raw_flags.assign(data.raw.size(), 0);
    std::size_t c = 0;
    std::size_t unmatched = 0;
    for (std::size_t r = 0; r < data.raw.size(); ++r) {
      while (c < data.corrected.size() && data.corrected[c].t_s < data.raw[r].t_s) ++c;
      if (c < data.corrected.size() && data.corrected[c].t_s == data.raw[r].t_s) {
        data.raw_flags[r] = data.corrected[c].flags;
      } else {
        ++unmatched;
      }
    }
    if (unmatched > 0) {
      data.notes.push_back(std::to_string(unmatched) + " raw samples have no corrected row with the same t_s; they count as unsettled");
    }
  } else {
    data.notes.push_back(raw_path.string() + " is missing: the raw-gyro curves are left out");
  }

  if (std::filesystem::exists(dir / run::kStatusFile)) data.status = run::read_status_file(dir / run::kStatusFile, &data.notes);

  std::optional<std::filesystem::path> truth_path = truth_file;
  if (!truth_path && std::filesystem::exists(dir / run::kTruthFile)) truth_path = dir / run::kTruthFile;
  if (truth_path) {
    data.truth = run::read_truth_file(*truth_path, &data.notes);
    require_increasing_time(data.truth, *truth_path);
    if (data.truth.empty()) throw std::runtime_error(truth_path->string() + ": no data rows");
    data.truth_path = truth_path;
    for (const run::TruthRow& row : data.truth) {
      if (std::isfinite(row.filter_gyro_bias_radps[0][0])) {
        data.filter_truth = true;
        break;
      }
    }
  }
  return data;
}

}  // namespace driftless::report
