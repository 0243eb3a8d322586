// The generic UKF of filter/unscented.hpp for other state and measurement dimensions
// than the pose filter's: exact against the Kalman filter in the linear case, angles
// wrapped, and the chi-square gates of chi_square.hpp against closed forms.
#include <gtest/gtest.h>

#include <Eigen/Cholesky>
#include <cmath>
#include <cstdlib>
#include <limits>

#include "filter/chi_square.hpp"
#include "filter/unscented.hpp"

namespace umbra::filter {
namespace {

template <int N>
Matrix<N> random_spd(unsigned seed) {
  std::srand(seed);
  const Matrix<N> a = Matrix<N>::Random();
  return a * a.transpose() + 0.1 * Matrix<N>::Identity();
}

template <int R, int C>
void expect_near(const Eigen::Matrix<double, R, C>& a, const Eigen::Matrix<double, R, C>& b, double tol) {
  for (int r = 0; r < R; ++r)
    for (int c = 0; c < C; ++c) EXPECT_NEAR(a(r, c), b(r, c), tol) << "(" << r << "," << c << ")";
}

TEST(ChiSquare, SurvivalMatchesClosedForms) {
  for (const double x : {0.3, 1.0, 4.0, 11.34, 16.27, 30.0}) {
    EXPECT_NEAR(chi_square_survival(x, 1), std::erfc(std::sqrt(x / 2.0)), 1e-15);
    EXPECT_NEAR(chi_square_survival(x, 2), std::exp(-x / 2.0), 1e-15);
    // Q(3/2, y) = erfc(sqrt(y)) + 2 sqrt(y / pi) e^-y with y = x / 2.
    EXPECT_NEAR(chi_square_survival(x, 3), std::erfc(std::sqrt(x / 2.0)) + std::sqrt(2.0 * x / kPi) * std::exp(-x / 2.0),
                1e-15);
    // Q(2, y) = (1 + y) e^-y.
    EXPECT_NEAR(chi_square_survival(x, 4), (1.0 + x / 2.0) * std::exp(-x / 2.0), 1e-15);
  }
  EXPECT_NEAR(chi_square_survival(0.0, 3), 1.0, 1e-15);
  // Textbook quantiles: 99.9 % at 1, 2, 3 dof.
  EXPECT_NEAR(chi_square_survival(10.828, 1), 0.001, 1e-6);
  EXPECT_NEAR(chi_square_survival(13.816, 2), 0.001, 1e-6);
  EXPECT_NEAR(chi_square_survival(16.266, 3), 0.001, 1e-6);
}

TEST(ChiSquare, QuantileInvertsTheSurvival) {
  for (int dof = 1; dof <= 5; ++dof)
    for (const double tail : {0.5, 0.01, 0.001, 1e-6}) {
      const double x = chi_square_quantile(tail, dof);
      EXPECT_NEAR(chi_square_survival(x, dof) / tail, 1.0, 1e-9) << dof << " " << tail;
    }
  EXPECT_NEAR(chi_square_quantile(0.001, 2), -2.0 * std::log(0.001), 1e-9);
  EXPECT_TRUE(std::isinf(chi_square_quantile(0.0, 2)));
}

TEST(ChiSquare, EquivalentGateKeepsTheRejectionProbability) {
  EXPECT_NEAR(equivalent_gate(16.27, 3), 16.27, 1e-15);
  const double tail = chi_square_survival(16.27, 3);
  EXPECT_NEAR(equivalent_gate(16.27, 2), -2.0 * std::log(tail), 1e-9);  // 13.82
  EXPECT_NEAR(equivalent_gate(16.27, 1), 10.83, 0.01);
  // A gate that rejects nothing stays so in every dimension.
  EXPECT_TRUE(std::isinf(equivalent_gate(1e9, 2)));
}

TEST(Unscented, LinearPredictionOfAFiveStateEqualsKalmanFilter) {
  const Matrix<5> A = Matrix<5>::Identity() + 0.1 * random_spd<5>(3);
  const Vector<5> b = (Vector<5>() << 0.5, -0.2, 0.05, 0.01, -0.002).finished();
  const Matrix<5> P = random_spd<5>(4), Q = 0.1 * random_spd<5>(5);
  const Vector<5> x0 = (Vector<5>() << 1.0, 2.0, 0.3, 0.01, 0.001).finished();
  for (const UkfConfig cfg : {UkfConfig{}, UkfConfig{0.5, 2.0, 1.0, 16.27}}) {
    UnscentedFilter<5> f(cfg, 0u);
    f.reset(x0, P);
    ASSERT_TRUE(f.predict([&](const Vector<5>& x) -> Vector<5> { return A * x + b; }, Q).ok);
    expect_near<5, 1>(f.mean(), A * x0 + b, 1e-9);
    expect_near<5, 5>(f.covariance(), A * P * A.transpose() + Q, 1e-9);
  }
}

TEST(Unscented, LinearTwoDimensionalUpdateOfAFiveStateEqualsKalmanFilter) {
  const Matrix<5> P = random_spd<5>(7);
  Eigen::Matrix<double, 2, 5> H;
  H << 1.0, 0.5, 0.0, 2.0, 0.0,  //
      0.0, -1.0, 0.3, 0.0, 4.0;
  const Matrix<2> R = (Matrix<2>() << 0.2, 0.05, 0.05, 0.1).finished();
  const Vector<5> x = (Vector<5>() << 1.0, -1.0, 0.2, 0.02, 0.001).finished();
  const Vector<2> z(1.5, -0.7);
  UnscentedFilter<5> f(UkfConfig{}, 0u);
  f.reset(x, P);
  const auto r = f.update<2>(z, R, [&](const Vector<5>& s) -> Vector<2> { return H * s; }, 0u);
  ASSERT_TRUE(r.accepted);
  const Matrix<2> S = H * P * H.transpose() + R;
  const Eigen::Matrix<double, 5, 2> K = S.llt().solve(H * P).transpose();
  expect_near<5, 1>(f.mean(), x + K * (z - H * x), 1e-9);
  expect_near<5, 5>(f.covariance(), P - K * S * K.transpose(), 1e-9);
  expect_near<2, 2>(r.innovation_covariance, S, 1e-9);
  const Vector<2> y = z - H * x;
  EXPECT_NEAR(r.mahalanobis2, y.dot(S.llt().solve(y)), 1e-9);
  EXPECT_NEAR(r.gate_chi2, equivalent_gate(16.27, 2), 1e-12);
}

TEST(Unscented, AnglesOfAnyComponentAreWrappedAndAveragedTheShortWay) {
  // Four states, component 2 an angle at +3.10 rad, measured at -3.10 rad.
  const AngleMask angles = 1u << 2;
  const Matrix<4> P = Vector<4>(0.01, 0.01, 0.01, 1e-4).asDiagonal();
  UnscentedFilter<4> f(UkfConfig{}, angles);
  f.reset(Vector<4>(0.0, 0.0, 3.10, 0.0), P);
  const auto r = f.update<1>(Vector<1>(-3.10), Matrix<1>::Constant(0.01),
                             [](const Vector<4>& s) { return Vector<1>(s(2)); }, 1u);
  ASSERT_TRUE(r.accepted);
  EXPECT_NEAR(r.innovation(0), 2.0 * kPi - 6.20, 1e-9);
  EXPECT_NEAR(angle_diff(f.mean()(2), kPi), 0.0, 1e-9);
  EXPECT_NEAR(f.covariance()(2, 2), 0.005, 1e-9);
  // A prediction across pi keeps the spread small (unwrapped it would be about pi^2).
  ASSERT_TRUE(f.predict([](Vector<4> s) { return s(2) += 0.2, s; }, Matrix<4>::Zero()).ok);
  EXPECT_NEAR(angle_diff(f.mean()(2), kPi + 0.2), 0.0, 1e-9);
  EXPECT_LE(f.mean()(2), kPi);
  EXPECT_NEAR(f.covariance()(2, 2), 0.005, 1e-9);
}

TEST(Unscented, NonPositiveCovarianceIsReported) {
  UnscentedFilter<4> f;
  Matrix<4> bad = Matrix<4>::Identity();
  bad(3, 3) = -1.0;
  f.reset(Vector<4>::Zero(), bad);
  EXPECT_FALSE(f.predict([](const Vector<4>& s) { return s; }, Matrix<4>::Zero()).ok);
  const auto r = f.update<1>(Vector<1>(0.0), Matrix<1>::Identity(), [](const Vector<4>& s) { return Vector<1>(s(0)); }, 0u);
  EXPECT_TRUE(r.numerical_failure);
  EXPECT_FALSE(r.accepted);
}

}  // namespace
}  // namespace umbra::filter
