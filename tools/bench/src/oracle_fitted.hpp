#pragma once
// An experiment on the oracle: in calibrated runs it may take some calibration terms from the
// unit's fitted calibration instead of the truth (`driftless-bench --oracle-fitted`). With a term
// taken from the fit, the oracle's distance from the firmware shows how much of the residual that
// term's calibration error is, everything else the oracle knows staying as it was.
#include <array>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "driftless/estimator/calibration.hpp"
#include "driftless/estimator/estimator_config.hpp"

namespace driftless::bench {

struct FittedTerm {
  std::string_view key;
  std::string_view description;
};

// The terms --oracle-fitted knows.
std::span<const FittedTerm> oracle_fitted_terms();
bool known_oracle_fitted_term(std::string_view key);

// With "landings" among the terms the oracle is fed the angle each servo lands at on average for its
// command (sim::TruthSample::theta_mean_landing_rad) instead of where it landed this move, and runs
// the landing states at the true per-move spread (take_landing_estimates): of a move it then knows
// no more than the firmware can, of everything else still the truth.
bool oracle_estimates_landings(const std::vector<std::string>& terms);
// The landing states of each servo at σ = r/√3, the true uniform ±r repeatability's.
void take_landing_estimates(const std::array<double, est::kSensorCount>& repeatability_rad, est::EstimatorConfig& oracle);

// `oracle` (built on the true calibration) with each of `terms` of both sensors replaced by the
// fitted calibration's.
void take_fitted_terms(const std::vector<std::string>& terms, const est::Calibration& fitted, est::EstimatorConfig& oracle);

}  // namespace driftless::bench
