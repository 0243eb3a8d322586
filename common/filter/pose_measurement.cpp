#include "filter/pose_measurement.hpp"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <limits>

namespace umbra::filter {
namespace {

const Eigen::DiagonalMatrix<double, 3> kScale(1.0, 1.0, kHeadingLeverM);

}  // namespace

ObservedPose observed_part(const Pose2& pose, const Eigen::Matrix3d& covariance, double unobserved_sigma_m) {
  ObservedPose out;
  out.pose = pose;
  const Eigen::Matrix3d c = kScale * (0.5 * (covariance + covariance.transpose())) * kScale;
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(c);
  if (eig.info() != Eigen::Success || !c.allFinite()) return out;
  const double limit = unobserved_sigma_m * unobserved_sigma_m;
  // Eigenvalues ascending: the observed directions come first.
  for (int k = 0; k < 3; ++k) {
    out.directions.row(k) = eig.eigenvectors().col(k).transpose();
    out.variances(k) = eig.eigenvalues()(k);
    if (out.variances(k) > 0.0 && out.variances(k) <= limit) out.dimensions = k + 1;
  }
  // A non-positive variance is not a measurement: nothing is observed then.
  if (!(out.variances(0) > 0.0)) out.dimensions = 0;
  out.ok = true;
  return out;
}

Eigen::Vector3d observed_residual(const ObservedPose& observed, const Pose2& predicted) {
  const Eigen::Vector3d d(predicted.x - observed.pose.x, predicted.y - observed.pose.y,
                          angle_diff(predicted.heading, observed.pose.heading));
  return observed.directions * (kScale * d);
}

double observed_position_sigma(const Eigen::Matrix3d& covariance, const ObservedPose& observed) {
  // Remove the left-out directions from the scaled covariance, then take the position block.
  Eigen::Matrix3d keep = Eigen::Matrix3d::Identity();
  if (observed.ok)
    for (int k = observed.dimensions; k < 3; ++k)
      keep -= observed.directions.row(k).transpose() * observed.directions.row(k);
  const Eigen::Matrix3d c = keep * (kScale * covariance * kScale) * keep;
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> eig(c.topLeftCorner<2, 2>(), Eigen::EigenvaluesOnly);
  if (eig.info() != Eigen::Success) return std::numeric_limits<double>::infinity();
  return std::sqrt(std::max(0.0, eig.eigenvalues()(1)));
}

}  // namespace umbra::filter
