#pragma once
// The localizer's UKF (Yang et al. 2011, section 4.3) over the pose and the odometry's
// systematic errors (filter/odometry_calibration.hpp): the state is (x, y, heading),
// (x, y, heading, s) or (x, y, heading, s, b), the generic filter of
// filter/unscented.hpp with N = 3, 4 or 5 and the heading an angle.
//  - Process model eq. (7): each sigma point moves by the odometry's relative motion of
//    the step corrected by its own s and b; the noise is the increment's (in the vehicle
//    frame, rotated to the map at the mean heading) plus the random walks of s and b.
//  - Measurement model eq. (8): the pose, reduced to the directions its covariance
//    constrains (filter/pose_measurement.hpp), gated at the configured rejection
//    probability for that many dimensions.
#include <Eigen/Core>
#include <variant>

#include "core/pose2.hpp"
#include "filter/odometry_calibration.hpp"
#include "filter/pose_measurement.hpp"
#include "filter/unscented.hpp"

namespace umbra::filter {

/// The largest state, (x, y, heading, s, b); absent states read as zero.
using FullState = Vector<5>;
using FullCovariance = Matrix<5>;

struct CalibratedPredictResult {
  bool ok = false;  ///< false: no Cholesky factor; the mean moved alone and the covariance was rebuilt
};

struct CalibratedUpdateResult {
  bool accepted = false;
  bool gated = false;
  bool numerical_failure = false;
  double mahalanobis2 = 0.0;
  double gate_chi2 = 0.0;   ///< for observed.dimensions degrees of freedom
  ObservedPose observed;   ///< the part of the measurement that was used (0 dimensions: none)
};

class CalibratedUkf {
 public:
  /// A measurement direction with a 1-sigma above `unobserved_sigma_m` is left out.
  CalibratedUkf(const UkfConfig& ukf, const OdometryCalibrationConfig& calibration, double unobserved_sigma_m);

  /// The pose and its covariance; the calibration back to its prior, uncorrelated.
  void reset(const Pose2& pose, const Eigen::Matrix3d& pose_covariance);
  /// A new pose and covariance (a re-acquisition jump); the calibration keeps its
  /// estimate and variance, its correlation with the old pose is dropped.
  void reset_pose(const Pose2& pose, const Eigen::Matrix3d& pose_covariance);

  int dimension() const;
  Pose2 pose() const;
  Eigen::Matrix3d pose_covariance() const;
  OdometryCalibration calibration() const;
  /// The state and covariance padded to five (zero where a state is not estimated).
  FullState state() const;
  FullCovariance covariance() const;
  const OdometryCalibrationConfig& calibration_config() const { return calibration_; }

  /// eq. (7) for one step: `motion` is the odometry's relative motion (vehicle frame
  /// at the start of the step), `distance_m` its signed distance, `motion_covariance`
  /// its covariance in that frame. On a numerical failure the mean still moves (with
  /// the current calibration) and the covariance becomes its own diagonal plus the
  /// process noise.
  CalibratedPredictResult predict(const Pose2& motion, double distance_m, const Eigen::Matrix3d& motion_covariance);

  /// The part of a measured pose that update() fuses (filter/pose_measurement.hpp).
  ObservedPose observe(const Pose2& measured, const Eigen::Matrix3d& measurement_noise) const;
  /// eq. (8): fuses the observed part of a measured pose, unless beyond the gate. With
  /// no observed direction nothing changes (accepted stays false).
  CalibratedUpdateResult update(const Pose2& measured, const Eigen::Matrix3d& measurement_noise);
  CalibratedUpdateResult update(const ObservedPose& observed);
  /// The same without fusing.
  CalibratedUpdateResult innovation(const Pose2& measured, const Eigen::Matrix3d& measurement_noise) const;

 private:
  using Filters = std::variant<UnscentedFilter<3>, UnscentedFilter<4>, UnscentedFilter<5>>;

  OdometryCalibrationConfig calibration_;
  double unobserved_sigma_m_;
  Filters filter_;
};

}  // namespace umbra::filter
