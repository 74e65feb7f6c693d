#include "unit.hpp"

#include <cstdio>

#include "driftless/cli/cli.hpp"
#include "driftless/csv/csv_error.hpp"

namespace driftless::app {

fw::Board Unit::board(hal::ByteStream* link) {
  fw::Board b = sim_ ? sim_->board() : hardware_->board();
  b.link = link;
  return b;
}

void Unit::loop_started(const fw::Superloop& loop, double window_from_s) {
  if (!sim_) return;
  if (truth_csv_) truth_csv_->set_boot_time(loop.boot_time());
  window_->set_boot_time(loop.boot_time());
  window_->start_at(window_from_s);
}

void Unit::close_truth() {
  if (truth_csv_) truth_csv_->close();
}

Unit open_unit(const Options& o, const std::optional<sim::Scenario>& scenario, const fw::UnitConfig& config) {
  Unit unit;
  if (scenario) {
    unit.sim_ = std::make_unique<simboard::SimBoard>(scenario->unit, config, o.seed);
    unit.window_ = std::make_unique<TruthWindow>();
    TruthWindow* window = unit.window_.get();  // heap-held: the sinks keep its address when Unit moves
    window->set_filter_bias_truth(simboard::FilterBiasTruth(config.estimator, unit.sim_->unit().calibration_truth()));
    if (!o.truth_path.empty()) {
      try {
        unit.truth_csv_ = std::make_unique<simboard::TruthRecorder>(
            o.truth_path, simboard::FilterBiasTruth(config.estimator, unit.sim_->unit().calibration_truth()));
      } catch (const csv::CsvError& e) {
        throw cli::Stop{cli::kBadInput, e.what()};
      }
      simboard::TruthRecorder* csv = unit.truth_csv_.get();
      unit.sim_->add_truth_sink([csv](const sim::TruthSample& t) { csv->write(t); });
    }
    unit.sim_->add_truth_sink([window](const sim::TruthSample& t) { window->add(t); });
    unit.clock_ = &unit.sim_->unit().clock();
    return unit;
  }
  std::string error;
  unit.hardware_ = open_hardware_board(o.hal, config, error);
  // A build without the backends refuses the option (2); hardware that does not answer is bad input (1).
  if (!unit.hardware_) throw cli::Stop{hardware_backends_built() ? cli::kBadInput : cli::kBadCommandLine, error};
  std::fprintf(stderr, "driftless: %s\n", unit.hardware_->describe().c_str());
  unit.clock_ = unit.hardware_->board().clock;
  return unit;
}

}  // namespace driftless::app
