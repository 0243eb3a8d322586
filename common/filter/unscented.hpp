#pragma once
// The unscented Kalman filter of Yang et al. 2011, eqs. (7)-(8), for a state of any
// fixed dimension N: the scaled unscented transform of Julier & Uhlmann 2004 (the
// paper's ref. 17), 2N+1 sigma points from the Cholesky factor of the covariance, with
// alpha / beta / kappa. Any components may be angles (AngleMask): they are wrapped in
// every sigma point, averaged as circular means, and every residual of them entering a
// covariance sum or an update is a wrapped difference. Process and measurement models
// are callables; the noise is additive. A measurement may have any dimension M <= N;
// its Mahalanobis gate keeps the rejection probability that UkfConfig::gate_chi2 gives
// a three-dimensional one (chi_square.hpp).
#include <Eigen/Cholesky>
#include <Eigen/Core>
#include <array>
#include <cmath>

#include "core/angles.hpp"
#include "filter/chi_square.hpp"

namespace umbra::filter {

struct UkfConfig {
  double alpha = 1.0;   ///< sigma point spread (scaled UT), (0, 1]
  double beta = 2.0;    ///< prior knowledge of the distribution (2 = Gaussian)
  double kappa = 0.0;   ///< secondary scaling; N + kappa > 0
  /// Innovations with a squared Mahalanobis distance above this are rejected
  /// (chi-square, 3 degrees of freedom: 11.34 = 99 %, 16.27 = 99.9 %); a measurement of
  /// another dimension is gated at the same rejection probability.
  double gate_chi2 = 16.27;
};

template <int N>
using Vector = Eigen::Matrix<double, N, 1>;
template <int N>
using Matrix = Eigen::Matrix<double, N, N>;

/// Which components of a vector are angles in rad: bit k set = component k.
using AngleMask = unsigned;

inline bool is_angle(AngleMask angles, int k) { return (angles >> k) & 1u; }

/// `v` with its angle components wrapped to (-pi, pi].
template <int N>
Vector<N> wrap_angles(Vector<N> v, AngleMask angles) {
  for (int k = 0; k < N; ++k)
    if (is_angle(angles, k)) v(k) = wrap_angle(v(k));
  return v;
}

/// a - b, angle components by angle_diff().
template <int N>
Vector<N> residual(const Vector<N>& a, const Vector<N>& b, AngleMask angles) {
  Vector<N> d = a - b;
  for (int k = 0; k < N; ++k)
    if (is_angle(angles, k)) d(k) = angle_diff(a(k), b(k));
  return d;
}

/// b + d, angle components wrapped.
template <int N>
Vector<N> add_residual(const Vector<N>& b, const Vector<N>& d, AngleMask angles) {
  return wrap_angles<N>(b + d, angles);
}

template <int N>
struct SigmaSet {
  static constexpr int kPoints = 2 * N + 1;
  bool ok = false;  ///< false when the covariance has no Cholesky factor
  Eigen::Matrix<double, N, kPoints> points = Eigen::Matrix<double, N, kPoints>::Zero();
  Eigen::Matrix<double, kPoints, 1> mean_weights = Eigen::Matrix<double, kPoints, 1>::Zero();
  Eigen::Matrix<double, kPoints, 1> covariance_weights = Eigen::Matrix<double, kPoints, 1>::Zero();
};

template <int N>
Matrix<N> symmetric(const Matrix<N>& m) {
  return 0.5 * (m + m.transpose());
}

/// The 2N+1 sigma points of N(mean, covariance) and their weights (angles wrapped).
template <int N>
SigmaSet<N> unscented_points(const Vector<N>& mean, const Matrix<N>& covariance, const UkfConfig& config,
                             AngleMask angles) {
  SigmaSet<N> s;
  const double n = N;
  const double lambda = config.alpha * config.alpha * (n + config.kappa) - n;
  const double scale = n + lambda;
  if (!(scale > 0.0)) return s;
  const Eigen::LLT<Matrix<N>> llt(scale * symmetric<N>(covariance));
  if (llt.info() != Eigen::Success) return s;
  const Matrix<N> L = llt.matrixL();
  s.points.col(0) = mean;
  for (int k = 0; k < N; ++k) {
    s.points.col(1 + k) = wrap_angles<N>(mean + L.col(k), angles);
    s.points.col(1 + N + k) = wrap_angles<N>(mean - L.col(k), angles);
  }
  s.mean_weights.setConstant(0.5 / scale);
  s.covariance_weights.setConstant(0.5 / scale);
  s.mean_weights(0) = lambda / scale;
  s.covariance_weights(0) = lambda / scale + (1.0 - config.alpha * config.alpha + config.beta);
  s.ok = true;
  return s;
}

/// Weighted mean of columns: arithmetic, circular for angle components (when the
/// angles cancel out, the first column, the central point, decides).
template <int M, int P>
Vector<M> weighted_mean(const Eigen::Matrix<double, M, P>& points, const Eigen::Matrix<double, P, 1>& weights,
                        AngleMask angles) {
  Vector<M> m = points * weights;
  for (int k = 0; k < M; ++k) {
    if (!is_angle(angles, k)) continue;
    double s = 0.0, c = 0.0;
    for (int i = 0; i < P; ++i) s += weights(i) * std::sin(points(k, i)), c += weights(i) * std::cos(points(k, i));
    m(k) = wrap_angle(std::hypot(s, c) > 1e-12 ? std::atan2(s, c) : points(k, 0));
  }
  return m;
}

struct UkfPredictResult {
  bool ok = false;  ///< false: the covariance had no Cholesky factor; the state is unchanged
};

template <int M>
struct UnscentedUpdate {
  bool accepted = false;           ///< the measurement was fused
  bool gated = false;              ///< rejected by the Mahalanobis gate
  bool numerical_failure = false;  ///< a factorisation failed; the state is unchanged
  double mahalanobis2 = 0.0;       ///< squared Mahalanobis distance of the innovation
  double gate_chi2 = 0.0;          ///< the gate it was compared with (M degrees of freedom)
  Vector<M> innovation = Vector<M>::Zero();  ///< z - predicted z, angles wrapped
  Matrix<M> innovation_covariance = Matrix<M>::Zero();
};

template <int N>
class UnscentedFilter {
 public:
  explicit UnscentedFilter(const UkfConfig& config = {}, AngleMask angles = 0) : config_(config), angles_(angles) {
    for (int m = 1; m <= N; ++m) gates_[static_cast<std::size_t>(m)] = equivalent_gate(config.gate_chi2, m);
  }

  void reset(const Vector<N>& mean, const Matrix<N>& covariance) {
    mean_ = wrap_angles<N>(mean, angles_);
    covariance_ = symmetric<N>(covariance);
  }
  const Vector<N>& mean() const { return mean_; }
  const Matrix<N>& covariance() const { return covariance_; }
  const UkfConfig& config() const { return config_; }
  AngleMask angles() const { return angles_; }
  /// The gate for an M-dimensional innovation.
  double gate(int m) const { return gates_[static_cast<std::size_t>(m)]; }

  /// Propagates the sigma points through `model` (Vector<N> -> Vector<N>);
  /// covariance += process_noise.
  template <class Model>
  UkfPredictResult predict(const Model& model, const Matrix<N>& process_noise) {
    UkfPredictResult r;
    SigmaSet<N> s = unscented_points<N>(mean_, covariance_, config_, angles_);
    if (!s.ok) return r;
    for (int i = 0; i < SigmaSet<N>::kPoints; ++i)
      s.points.col(i) = wrap_angles<N>(model(Vector<N>(s.points.col(i))), angles_);
    const Vector<N> mean = weighted_mean<N, SigmaSet<N>::kPoints>(s.points, s.mean_weights, angles_);
    Matrix<N> cov = process_noise;
    for (int i = 0; i < SigmaSet<N>::kPoints; ++i) {
      const Vector<N> d = residual<N>(s.points.col(i), mean, angles_);
      cov += s.covariance_weights(i) * d * d.transpose();
    }
    mean_ = mean;
    covariance_ = symmetric<N>(cov);
    r.ok = true;
    return r;
  }

  /// Fuses measurement `z` (angle components `z_angles`) of `measure` (Vector<N> ->
  /// Vector<M>) with noise `measurement_noise`, unless its innovation is beyond the gate.
  template <int M, class Measure>
  UnscentedUpdate<M> update(const Vector<M>& z, const Matrix<M>& measurement_noise, const Measure& measure,
                            AngleMask z_angles) {
    Moments<M> m;
    UnscentedUpdate<M> r = moments<M>(z, measurement_noise, measure, z_angles, &m);
    if (r.numerical_failure || r.gated) return r;
    // K = Pxz S^-1, solved: S K^T = Pxz^T (S symmetric).
    const Eigen::Matrix<double, N, M> K = m.llt.solve(m.Pxz.transpose()).transpose();
    const Matrix<N> cov = symmetric<N>(covariance_ - K * m.S * K.transpose());
    if (Eigen::LLT<Matrix<N>>(cov).info() != Eigen::Success) return r.numerical_failure = true, r;
    mean_ = add_residual<N>(mean_, K * r.innovation, angles_);
    covariance_ = cov;
    r.accepted = true;
    return r;
  }

  /// What update() would see, without fusing (diagnostics, tests).
  template <int M, class Measure>
  UnscentedUpdate<M> innovation(const Vector<M>& z, const Matrix<M>& measurement_noise, const Measure& measure,
                                AngleMask z_angles) const {
    Moments<M> m;
    return moments<M>(z, measurement_noise, measure, z_angles, &m);
  }

 private:
  template <int M>
  struct Moments {
    Matrix<M> S = Matrix<M>::Zero();                                   ///< innovation covariance
    Eigen::Matrix<double, N, M> Pxz = Eigen::Matrix<double, N, M>::Zero();  ///< state-measurement cross covariance
    Eigen::LLT<Matrix<M>> llt;
  };

  // eq. (8) in general: Z_i = h(X_i); the innovation, its covariance and the gate.
  template <int M, class Measure>
  UnscentedUpdate<M> moments(const Vector<M>& z, const Matrix<M>& measurement_noise, const Measure& measure,
                             AngleMask z_angles, Moments<M>* out) const {
    UnscentedUpdate<M> r;
    r.gate_chi2 = M <= N ? gate(M) : equivalent_gate(config_.gate_chi2, M);
    const SigmaSet<N> s = unscented_points<N>(mean_, covariance_, config_, angles_);
    if (!s.ok) return r.numerical_failure = true, r;
    Eigen::Matrix<double, M, SigmaSet<N>::kPoints> zs;
    for (int i = 0; i < SigmaSet<N>::kPoints; ++i)
      zs.col(i) = wrap_angles<M>(measure(Vector<N>(s.points.col(i))), z_angles);
    const Vector<M> predicted = weighted_mean<M, SigmaSet<N>::kPoints>(zs, s.mean_weights, z_angles);
    out->S = measurement_noise;
    out->Pxz.setZero();
    for (int i = 0; i < SigmaSet<N>::kPoints; ++i) {
      const Vector<N> dx = residual<N>(s.points.col(i), mean_, angles_);
      const Vector<M> dz = residual<M>(zs.col(i), predicted, z_angles);
      out->S += s.covariance_weights(i) * dz * dz.transpose();
      out->Pxz += s.covariance_weights(i) * dx * dz.transpose();
    }
    out->S = symmetric<M>(out->S);
    r.innovation = residual<M>(z, predicted, z_angles);
    r.innovation_covariance = out->S;
    out->llt.compute(out->S);
    if (out->llt.info() != Eigen::Success) return r.numerical_failure = true, r;
    r.mahalanobis2 = r.innovation.dot(out->llt.solve(r.innovation));
    r.gated = !(r.mahalanobis2 <= r.gate_chi2);
    return r;
  }

  UkfConfig config_;
  AngleMask angles_ = 0;
  std::array<double, N + 1> gates_{};
  Vector<N> mean_ = Vector<N>::Zero();
  Matrix<N> covariance_ = Matrix<N>::Identity();
};

}  // namespace umbra::filter
