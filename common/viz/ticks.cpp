#include "viz/ticks.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace umbra::viz {
namespace {

/// 1, 2 or 5 x 10^k nearest above (round_up) or below `x` > 0.
double nice_step(double x, bool round_up) {
  const double power = std::pow(10.0, std::floor(std::log10(x)));
  const double f = x / power;
  const double candidates[] = {1.0, 2.0, 5.0, 10.0};
  if (round_up) {
    for (double c : candidates)
      if (f <= c * (1.0 + 1e-9)) return c * power;
    return 10.0 * power;
  }
  double best = 1.0;
  for (double c : candidates)
    if (c <= f * (1.0 + 1e-9)) best = c;
  return best * power;
}

int decimals_for(double step) { return std::max(0, static_cast<int>(-std::floor(std::log10(step) + 1e-9))); }

}  // namespace

Ticks nice_ticks(double lo, double hi, int target_count) {
  Ticks t;
  if (!std::isfinite(lo) || !std::isfinite(hi)) return t;
  if (!(hi > lo)) {
    t.values = {lo};
    return t;
  }
  t.step = nice_step((hi - lo) / std::max(1, target_count), true);
  t.decimals = decimals_for(t.step);
  const double first = std::ceil(lo / t.step - 1e-9) * t.step;
  for (double v = first; v <= hi + 1e-9 * t.step; v += t.step) {
    const double snapped = std::round(v / t.step) * t.step;  // no 0.30000000000000004
    t.values.push_back(std::abs(snapped) < 1e-12 * t.step ? 0.0 : snapped);
    if (t.values.size() > 1000) break;
  }
  return t;
}

double nice_length_at_most(double length) {
  if (!(length > 0.0) || !std::isfinite(length)) return 0.0;
  return nice_step(length, false);
}

std::string format_number(double value, int decimals) {
  std::ostringstream out;
  out.setf(std::ios::fixed);
  out.precision(std::max(0, decimals));
  out << value;
  std::string s = out.str();
  if (s.find_first_not_of("-0.") == std::string::npos && s.front() == '-') s.erase(0, 1);
  return s;
}

std::string format_length_m(double metres) {
  const double a = std::abs(metres);
  const auto text = [](double v, const char* unit) {
    const double r = std::round(v);
    return (std::abs(v - r) < 1e-9 ? format_number(r, 0) : format_number(v, 1)) + " " + unit;
  };
  if (a >= 1000.0) return text(metres / 1000.0, "km");
  if (a >= 1.0 || a == 0.0) return text(metres, "m");
  if (a >= 0.01) return text(metres * 100.0, "cm");
  return text(metres * 1000.0, "mm");
}

}  // namespace umbra::viz
