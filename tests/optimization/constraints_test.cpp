// Residuals, exact Jacobians and robust kernels of the map optimisation constraints
// (Yang et al. 2011, section 3.4: eq. (2) linearised, eq. (3)-(4); Lu & Milios 1997).
#include "optimization/constraints.hpp"

#include <gtest/gtest.h>

#include <random>

#include "optimization/graph_fixtures.hpp"

namespace umbra::optimization {
namespace {

constexpr double kStep = 1e-6;

// Random poses; every third heading within 1e-3 rad of +-pi.
Pose2 random_pose(std::mt19937* rng, int k) {
  std::uniform_real_distribution<double> u(-20.0, 20.0), h(-kPi, kPi), near(-1e-3, 1e-3);
  const double heading = k % 3 == 0 ? wrap_angle(kPi + near(*rng)) : h(*rng);
  return {u(*rng), u(*rng), heading};
}

// Central differences; the heading component of a residual is differenced with angle_diff.
template <typename F>
Eigen::MatrixXd numeric_jacobian(F residual_of, const Pose2& at, bool angular_last) {
  Eigen::MatrixXd jac;
  for (int k = 0; k < 3; ++k) {
    Eigen::Vector3d step = Eigen::Vector3d::Zero();
    step[k] = kStep;
    const Eigen::VectorXd plus = residual_of(apply_update(at, step));
    const Eigen::VectorXd minus = residual_of(apply_update(at, -step));
    if (k == 0) jac = Eigen::MatrixXd::Zero(plus.size(), 3);
    Eigen::VectorXd diff = plus - minus;
    if (angular_last) diff[diff.size() - 1] = angle_diff(plus[plus.size() - 1], minus[minus.size() - 1]);
    jac.col(k) = diff / (2.0 * kStep);
  }
  return jac;
}

TEST(RelativeConstraint, ResidualIsPoseOfToSeenFromFromMinusMeasurement) {
  // eq. (3) by hand: from (1, 2, pi/2), to (1, 5, pi): g = (3, 0, pi/2).
  RelativePoseConstraint c;
  c.measurement = Pose2(2.5, 0.5, kPi / 2 - 0.1);
  const Eigen::Vector3d r = residual(c, Pose2(1, 2, kPi / 2), Pose2(1, 5, kPi));
  EXPECT_NEAR(r.x(), 0.5, 1e-12);
  EXPECT_NEAR(r.y(), -0.5, 1e-12);
  EXPECT_NEAR(r.z(), 0.1, 1e-12);
}

TEST(RelativeConstraint, HeadingResidualWrapsAcrossPi) {
  RelativePoseConstraint c;
  c.measurement = Pose2(0, 0, 0.0);
  const Eigen::Vector3d r = residual(c, Pose2(0, 0, kPi - 0.05), Pose2(0, 0, -kPi + 0.05));
  EXPECT_NEAR(r.z(), 0.1, 1e-12);
}

TEST(RelativeConstraint, JacobiansMatchCentralDifferences) {
  std::mt19937 rng(7);
  for (int k = 0; k < 200; ++k) {
    const Pose2 a = random_pose(&rng, k), b = random_pose(&rng, k + 1);
    RelativePoseConstraint c;
    c.measurement = testing::perturb(a.between(b), &rng, 0.5, 0.3);
    const RelativeLinearization lin = linearize(c, a, b);
    const Eigen::MatrixXd ja =
        numeric_jacobian([&](const Pose2& p) { return Eigen::VectorXd(residual(c, p, b)); }, a, true);
    const Eigen::MatrixXd jb =
        numeric_jacobian([&](const Pose2& p) { return Eigen::VectorXd(residual(c, a, p)); }, b, true);
    EXPECT_LT((ja - lin.jacobian_from).cwiseAbs().maxCoeff(), 1e-6) << "k=" << k << "\n"
                                                                    << ja << "\n"
                                                                    << lin.jacobian_from;
    EXPECT_LT((jb - lin.jacobian_to).cwiseAbs().maxCoeff(), 1e-6) << "k=" << k;
    EXPECT_LT((lin.residual - residual(c, a, b)).norm(), 1e-15);
  }
}

TEST(PosePrior, ResidualAndJacobian) {
  std::mt19937 rng(8);
  for (int k = 0; k < 100; ++k) {
    const Pose2 p = random_pose(&rng, k);
    PosePrior c;
    c.measurement = testing::perturb(p, &rng, 1.0, 0.5);
    const PriorLinearization lin = linearize(c, p);
    EXPECT_NEAR(lin.residual.z(), angle_diff(p.heading, c.measurement.heading), 1e-15);
    EXPECT_LT(std::abs(lin.residual.z()), kPi + 1e-12);
    const Eigen::MatrixXd j =
        numeric_jacobian([&](const Pose2& q) { return Eigen::VectorXd(residual(c, q)); }, p, true);
    EXPECT_LT((j - lin.jacobian).cwiseAbs().maxCoeff(), 1e-6) << "k=" << k;
  }
}

TEST(PositionConstraint, OffsetIsRotatedByTheHeading) {
  PositionConstraint c;
  c.offset_in_robot_m = {2.0, 1.0};
  c.position_m = {10.0, 20.0};
  // heading pi/2: forward is north, left is west: antenna at (10 - 1, 20 + 2).
  const Eigen::Vector2d r = residual(c, Pose2(10.0, 20.0, kPi / 2));
  EXPECT_NEAR(r.x(), -1.0, 1e-12);
  EXPECT_NEAR(r.y(), 2.0, 1e-12);
}

TEST(PositionConstraint, JacobianIncludesTheHeadingTerm) {
  std::mt19937 rng(9);
  std::uniform_real_distribution<double> o(-3.0, 3.0);
  for (int k = 0; k < 100; ++k) {
    const Pose2 p = random_pose(&rng, k);
    PositionConstraint c;
    c.offset_in_robot_m = {o(rng), o(rng)};
    c.position_m = {o(rng), o(rng)};
    const PositionLinearization lin = linearize(c, p);
    const Eigen::MatrixXd j =
        numeric_jacobian([&](const Pose2& q) { return Eigen::VectorXd(residual(c, q)); }, p, false);
    EXPECT_LT((j - lin.jacobian).cwiseAbs().maxCoeff(), 1e-6) << "k=" << k;
    EXPECT_GT(std::abs(lin.jacobian(0, 2)) + std::abs(lin.jacobian(1, 2)), 1e-6);  // the heading term is there
  }
}

TEST(RobustKernel, WeightIsTheDerivativeOfTheCostInSquaredDistance) {
  const RobustKernel kernels[] = {RobustKernel::none(), RobustKernel::huber(1.5), RobustKernel::cauchy(2.0)};
  for (const RobustKernel& k : kernels) {
    for (double d : {0.1, 0.9, 1.4, 1.6, 3.0, 10.0, 100.0}) {
      const double s = d * d, h = 1e-6 * s;
      const double derivative = (robust_cost(k, std::sqrt(s + h)) - robust_cost(k, std::sqrt(s - h))) / (2.0 * h);
      EXPECT_NEAR(robust_weight(k, d), derivative, 1e-6) << "d=" << d;
    }
  }
}

TEST(RobustKernel, KnownValues) {
  EXPECT_NEAR(robust_weight(RobustKernel::huber(2.0), 1.0), 1.0, 1e-15);
  EXPECT_NEAR(robust_weight(RobustKernel::huber(2.0), 8.0), 0.25, 1e-15);
  EXPECT_NEAR(robust_cost(RobustKernel::huber(2.0), 8.0), 28.0, 1e-12);
  EXPECT_NEAR(robust_weight(RobustKernel::cauchy(2.0), 2.0), 0.5, 1e-15);
  EXPECT_NEAR(robust_cost(RobustKernel::cauchy(2.0), 2.0), 4.0 * std::log(2.0), 1e-12);
  EXPECT_NEAR(robust_cost(RobustKernel::none(), 3.0), 9.0, 1e-12);
  EXPECT_FALSE(is_valid(RobustKernel::cauchy(0.0)));
  EXPECT_TRUE(is_valid(RobustKernel::huber(0.5)));
}

}  // namespace
}  // namespace umbra::optimization
