#pragma once
// Angle helpers. Every angle difference in umbra goes through angle_diff().
#include <cmath>

namespace umbra {

inline constexpr double kPi = 3.14159265358979323846;

/// Wraps an angle to (-pi, pi].
inline double wrap_angle(double a_rad) {
  if (a_rad > -kPi && a_rad <= kPi) return a_rad;
  double w = std::fmod(a_rad + kPi, 2.0 * kPi);
  if (w <= 0.0) w += 2.0 * kPi;
  return w - kPi;
}

/// Wrapped difference a - b in (-pi, pi].
inline double angle_diff(double a_rad, double b_rad) { return wrap_angle(a_rad - b_rad); }

inline constexpr double deg_to_rad(double deg) { return deg * kPi / 180.0; }
inline constexpr double rad_to_deg(double rad) { return rad * 180.0 / kPi; }

}  // namespace umbra
