#include "output_flag_names.hpp"

#include <array>
#include <utility>

#include "driftless/estimator/estimator.hpp"

namespace driftless::recv {

std::string notable_flag_names(std::uint16_t flags) {
  namespace f = est::output_flags;
  constexpr std::array<std::pair<std::uint16_t, const char*>, 7> kNotable{{{f::degraded, "DEGRADED"},
                                                                           {f::servo_fault, "SERVO-FAULT"},
                                                                           {f::timing_anomaly, "TIMING"},
                                                                           {f::gyro_rejected, "gyro-rejected"},
                                                                           {f::accel_rejected, "accel-rejected"},
                                                                           {f::filter_recovered, "recovered"},
                                                                           {f::bias_step, "BIAS-STEP"}}};
  std::string out;
  for (const auto& [bit, name] : kNotable) {
    if ((flags & bit) == 0) continue;
    if (!out.empty()) out += ",";
    out += name;
  }
  return out.empty() ? "ok" : out;
}

}  // namespace driftless::recv
