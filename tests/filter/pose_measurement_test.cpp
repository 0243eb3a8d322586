// A pose measurement reduced to the directions its covariance constrains
// (filter/pose_measurement.hpp).
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "filter/pose_measurement.hpp"

namespace umbra::filter {
namespace {

Eigen::Matrix3d rotated(double along2, double across2, double heading2, double axis_rad) {
  Eigen::Matrix3d G = Eigen::Matrix3d::Identity();
  G(0, 0) = std::cos(axis_rad), G(0, 1) = -std::sin(axis_rad), G(1, 0) = std::sin(axis_rad), G(1, 1) = std::cos(axis_rad);
  return G * Eigen::Vector3d(along2, across2, heading2).asDiagonal() * G.transpose();
}

TEST(PoseMeasurement, AnUnconstrainedAxisIsLeftOut) {
  // A tunnel along 30 degrees: 100 m along the axis, 2 cm across, 2 mrad in heading.
  const double axis = kPi / 6;
  const ObservedPose o = observed_part(Pose2(1, 2, 0.5), rotated(1e4, 4e-4, 4e-6, axis), 10.0);
  ASSERT_TRUE(o.ok);
  EXPECT_EQ(o.dimensions, 2);
  // Observed first, smallest variance first: heading, then across; the axis last.
  EXPECT_NEAR(o.variances(0), 4e-6, 1e-15);
  EXPECT_NEAR(o.variances(1), 4e-4, 1e-12);
  EXPECT_NEAR(o.variances(2), 1e4, 1e-6);
  EXPECT_NEAR(std::abs(o.directions(2, 0) * std::cos(axis) + o.directions(2, 1) * std::sin(axis)), 1.0, 1e-12);
  EXPECT_NEAR(std::abs(o.directions(1, 0) * -std::sin(axis) + o.directions(1, 1) * std::cos(axis)), 1.0, 1e-12);
  EXPECT_NEAR(std::abs(o.directions(0, 2)), 1.0, 1e-12);
}

TEST(PoseMeasurement, ResidualIsTheDeviationInTheObservedBasis) {
  const double axis = kPi / 6;
  const ObservedPose o = observed_part(Pose2(1, 2, 3.1), rotated(1e4, 4e-4, 4e-6, axis), 10.0);
  // 0.3 m along the axis, 0.1 m across it, heading 0.05 rad across +-pi.
  const Eigen::Vector2d along(std::cos(axis), std::sin(axis)), across(-std::sin(axis), std::cos(axis));
  const Eigen::Vector2d p = Eigen::Vector2d(1, 2) + 0.3 * along + 0.1 * across;
  const Eigen::Vector3d r = observed_residual(o, Pose2(p.x(), p.y(), wrap_angle(3.15)));
  EXPECT_NEAR(std::abs(r(0)), 0.05, 1e-9);
  EXPECT_NEAR(std::abs(r(1)), 0.1, 1e-9);
  EXPECT_NEAR(std::abs(r(2)), 0.3, 1e-9);
}

TEST(PoseMeasurement, FullAndEmptyMeasurements) {
  const ObservedPose full = observed_part(Pose2(), Eigen::Vector3d(0.01, 0.04, 1e-4).asDiagonal(), 10.0);
  EXPECT_EQ(full.dimensions, 3);
  // An untrusted match (1000 m, 1000 rad): nothing observed.
  const ObservedPose none = observed_part(Pose2(), Eigen::Vector3d(1e6, 1e6, 1e6).asDiagonal(), 10.0);
  EXPECT_TRUE(none.ok);
  EXPECT_EQ(none.dimensions, 0);
  // Not a covariance: nothing observed either.
  const ObservedPose bad = observed_part(Pose2(), Eigen::Vector3d(-1.0, 0.01, 0.01).asDiagonal(), 10.0);
  EXPECT_EQ(bad.dimensions, 0);
  Eigen::Matrix3d nan = Eigen::Matrix3d::Identity();
  nan(0, 0) = std::numeric_limits<double>::quiet_NaN();
  EXPECT_FALSE(observed_part(Pose2(), nan, 10.0).ok);
}

TEST(PoseMeasurement, ObservedPositionSigmaLeavesOutTheUnconstrainedAxis) {
  const ObservedPose tunnel = observed_part(Pose2(), rotated(1e4, 4e-4, 4e-6, 0.0), 10.0);
  const Eigen::Matrix3d P = Eigen::Vector3d(9.0, 0.01, 1e-4).asDiagonal();  // 3 m along, 0.1 m across
  EXPECT_NEAR(observed_position_sigma(P, tunnel), 0.1, 1e-9);
  EXPECT_NEAR(observed_position_sigma(P, ObservedPose{}), 3.0, 1e-9);
  const ObservedPose full = observed_part(Pose2(), Eigen::Matrix3d::Identity() * 0.01, 10.0);
  EXPECT_NEAR(observed_position_sigma(P, full), 3.0, 1e-9);
}

}  // namespace
}  // namespace umbra::filter
