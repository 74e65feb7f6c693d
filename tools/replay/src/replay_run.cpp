#include "replay_run.hpp"

#include "driftless/runfiles/mavlink_rows.hpp"

namespace driftless::replay {

ReplayRun::ReplayRun(const est::EstimatorConfig& config, int bias_every, const std::filesystem::path& out_dir,
                     bool write_raw)
    : estimator_(config),
      bias_every_(static_cast<std::uint64_t>(bias_every)),
      corrected_(out_dir / run::kCorrectedFile),
      bias_(out_dir / run::kBiasFile) {
  if (write_raw) raw_ = std::make_unique<run::RawWriter>(out_dir / run::kRawFile);
}

void ReplayRun::step(const run::RawRow& row, std::uint64_t sample_index) {
  // As the firmware did: a sample only one sensor delivered goes through step_single.
  const int single = run::single_sensor(row);
  const fw::UnitEstimator::Sample input = est::cast_sample<fw::EstimatorScalar>(run::estimator_input(row));
  const fw::UnitEstimatorOutput& out = single < 0 ? estimator_.step(input) : estimator_.step_single(single, input);
  corrected_.write(run::corrected_row(out));
  if (sample_index % bias_every_ == 0) bias_.write(run::bias_row(row.t_s, estimator_));
  if (raw_) raw_->write(row);
  ++samples_;
  if (!first_t_s_) first_t_s_ = row.t_s;
  if (!first_commands_) first_commands_ = row.command_rad;
  commands_moved_ = commands_moved_ || row.command_rad != *first_commands_;
  last_t_s_ = row.t_s;
}

void ReplayRun::finish() {
  corrected_.close();
  bias_.close();
  if (raw_) raw_->close();
}

}  // namespace driftless::replay
