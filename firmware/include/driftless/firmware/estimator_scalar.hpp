#pragma once
// The scalar the unit's estimator computes in: double on a host, float on a microcontroller whose
// FPU is single precision (the MCU build defines DRIFTLESS_ESTIMATOR_FLOAT for every target that
// sees the firmware core, so that no two translation units disagree on the loop's layout).
#include "driftless/estimator/estimator.hpp"

namespace driftless::fw {

#if defined(DRIFTLESS_ESTIMATOR_FLOAT)
using EstimatorScalar = float;
#else
using EstimatorScalar = double;
#endif

using UnitEstimator = est::Estimator<EstimatorScalar>;
using UnitEstimatorOutput = est::EstimatorOutputT<EstimatorScalar>;

}  // namespace driftless::fw
