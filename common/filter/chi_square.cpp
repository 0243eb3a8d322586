#include "filter/chi_square.hpp"

#include <cmath>
#include <limits>

namespace umbra::filter {

double chi_square_survival(double x, int dof) {
  if (!(x > 0.0)) return 1.0;
  const double y = 0.5 * x;
  // Q(a + 1, y) = Q(a, y) + y^a e^-y / Gamma(a + 1), from Q(1, y) = e^-y (even dof) or
  // Q(1/2, y) = erfc(sqrt(y)) (odd dof).
  double a = dof % 2 == 0 ? 1.0 : 0.5;
  double q = dof % 2 == 0 ? std::exp(-y) : std::erfc(std::sqrt(y));
  for (; a < 0.5 * dof - 1e-9; a += 1.0) q += std::exp(a * std::log(y) - y - std::lgamma(a + 1.0));
  return q;
}

double chi_square_quantile(double tail, int dof) {
  if (!(tail > 0.0)) return std::numeric_limits<double>::infinity();
  if (tail >= 1.0) return 0.0;
  // Bisection on the monotone survival function: bracket, then halve to double precision.
  double lo = 0.0, hi = 1.0;
  while (chi_square_survival(hi, dof) > tail && hi < 1e12) hi *= 2.0;
  for (int i = 0; i < 200 && hi - lo > 1e-13 * hi; ++i) {
    const double mid = 0.5 * (lo + hi);
    (chi_square_survival(mid, dof) > tail ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

double equivalent_gate(double gate_3dof, int dof) {
  if (dof == 3) return gate_3dof;
  return chi_square_quantile(chi_square_survival(gate_3dof, 3), dof);
}

}  // namespace umbra::filter
