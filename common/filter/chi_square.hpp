#pragma once
// Chi-square tail probabilities and quantiles for small integer degrees of freedom: the
// Mahalanobis gate of a measurement whose dimension changes from update to update (a
// pose measured in all three directions, or only in the ones the map constrains) keeps
// one rejection probability.
namespace umbra::filter {

/// P(X > x) for X ~ chi-square with `dof` >= 1 degrees of freedom (closed forms of the
/// regularised upper incomplete gamma function Q(dof/2, x/2)). 1 for x <= 0.
double chi_square_survival(double x, int dof);

/// The x with chi_square_survival(x, dof) = tail, for tail in (0, 1]; +infinity for
/// tail <= 0 (nothing is ever rejected).
double chi_square_quantile(double tail, int dof);

/// The gate for a `dof`-dimensional innovation that rejects as often as `gate_3dof` does
/// for a three-dimensional one (the UKF's configured gate). Exactly `gate_3dof` for dof 3.
double equivalent_gate(double gate_3dof, int dof);

}  // namespace umbra::filter
