#pragma once
// "Nice" axis ticks and lengths: steps of 1, 2 or 5 times a power of ten.
#include <string>
#include <vector>

namespace umbra::viz {

struct Ticks {
  std::vector<double> values;  ///< inside [lo, hi], ascending
  double step = 0.0;
  int decimals = 0;            ///< enough to tell neighbouring ticks apart
};

/// About `target_count` ticks over [lo, hi] (lo < hi; otherwise a single tick at lo).
Ticks nice_ticks(double lo, double hi, int target_count = 6);
/// The largest 1/2/5 x 10^k not above `length` (for scale bars); 0 for length <= 0.
double nice_length_at_most(double length);
/// Fixed-point text of `value` with `decimals` digits ("-0" printed as "0").
std::string format_number(double value, int decimals);
/// A length with its unit chosen for reading: "250 m", "1.5 km", "20 cm", "5 mm".
std::string format_length_m(double metres);

}  // namespace umbra::viz
