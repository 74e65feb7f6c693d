#pragma once
// Rows of the run files from decoded MAVLink messages and from the estimator, and the estimator
// input of a raw row. The firmware widens the float fields of DRIFTLESS_RAW_SAMPLE to double
// before its estimator step; estimator_input() does exactly the same, so a replay is bit-identical.
#include <cstdint>

#include "driftless/estimator/estimator.hpp"
#include "driftless/mavlink/dialect.hpp"
#include "driftless/recording/run_rows.hpp"

namespace driftless::run {

[[nodiscard]] RawRow raw_row(const mav::msg::DriftlessRawSample& m);
[[nodiscard]] BiasRow bias_row(const mav::msg::DriftlessBias& m);
[[nodiscard]] StatusRow status_row(const mav::msg::DriftlessStatus& m);
[[nodiscard]] CorrectedRow corrected_row(const mav::msg::HighresImu& m, std::uint16_t flags);

[[nodiscard]] est::DualImuSample estimator_input(const RawRow& row);
// For the double estimator and the float one of the microcontroller build alike.
template <typename Scalar>
[[nodiscard]] CorrectedRow corrected_row(const est::EstimatorOutputT<Scalar>& out);
// The estimates held by the estimator right now, stamped t_s.
template <typename Scalar>
[[nodiscard]] BiasRow bias_row(double t_s, const est::Estimator<Scalar>& estimator);

extern template CorrectedRow corrected_row(const est::EstimatorOutputT<double>&);
extern template CorrectedRow corrected_row(const est::EstimatorOutputT<float>&);
extern template BiasRow bias_row(double, const est::Estimator<double>&);
extern template BiasRow bias_row(double, const est::Estimator<float>&);

}  // namespace driftless::run
