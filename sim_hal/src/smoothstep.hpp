#pragma once
// Quintic smoothstep on [0, 1]: value, slope and second derivative continuous at both ends, so
// a rate that follows it has a continuous angular acceleration. Shared by the motion profiles.

namespace driftless::sim::smooth {

inline double step(double x) { return x * x * x * (10.0 + x * (-15.0 + 6.0 * x)); }
inline double slope(double x) { return 30.0 * x * x * (1.0 - x) * (1.0 - x); }
inline double curvature(double x) { return 60.0 * x * (1.0 - x) * (1.0 - 2.0 * x); }
inline double integral(double x) { return x * x * x * x * (2.5 + x * (-3.0 + x)); }

}  // namespace driftless::sim::smooth
