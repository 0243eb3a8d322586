#pragma once
// Best 2D rigid transform (rotation + translation, no scale) in the least-squares
// sense, closed form (Umeyama 1991 / Kabsch in 2D): target_i ~= R(theta) source_i + t.
#include <Eigen/Core>
#include <cstddef>
#include <vector>

#include "core/pose2.hpp"

namespace umbra::eval {

enum class RigidFitStatus {
  kOk,
  kEmpty,         ///< no points
  kSizeMismatch,  ///< source and target differ in length
  kDegenerate,    ///< rotation undetermined (fewer than 2 distinct points): translation only
};

const char* to_string(RigidFitStatus status);

struct RigidFitResult {
  bool ok = false;                  ///< rotation and translation both determined
  RigidFitStatus status = RigidFitStatus::kEmpty;
  Pose2 transform;                  ///< maps source into target: (x, y) = t, heading = theta
  std::size_t count = 0;            ///< point pairs used
  double rms_before_m = 0.0;        ///< RMS |target - source|
  double rms_after_m = 0.0;         ///< RMS |target - transform(source)|
  /// The best similarity instead (Umeyama 1991: the same rotation, a scale about the
  /// source's centroid): target ~= t' + scale R (source - c_s). 1 and rms_after_m when
  /// the rotation is undetermined. A map whose error this takes out is too large or small
  /// as a whole (a scale error, e.g. odometry's leaking in), not bent.
  double scale = 1.0;
  double rms_after_scaled_m = 0.0;  ///< RMS |target - similarity(source)|
};

struct RigidFitConfig {
  /// Relative size below which the point spread or the cross-covariance counts as zero.
  double degenerate_tolerance = 1e-12;
};

/// Fits target ~= transform(source). With kDegenerate the transform is the pure
/// translation between the centroids (heading 0) and rms_after_m is measured with it;
/// with kEmpty / kSizeMismatch the transform is the identity and both RMS are 0.
RigidFitResult fit_rigid_2d(const std::vector<Eigen::Vector2d>& source, const std::vector<Eigen::Vector2d>& target,
                            const RigidFitConfig& config = {});

/// RMS of |target_i - transform(source_i)| (0 for no points; sizes must match).
double rms_residual(const std::vector<Eigen::Vector2d>& source, const std::vector<Eigen::Vector2d>& target,
                    const Pose2& transform);

}  // namespace umbra::eval
