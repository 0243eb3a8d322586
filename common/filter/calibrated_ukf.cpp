// Yang et al. 2011, eqs. (7)-(8), with the odometry's scale and heading bias as states.
#include "filter/calibrated_ukf.hpp"

#include <algorithm>
#include <cmath>
#include <type_traits>
#include <utility>

#include "filter/ukf.hpp"

namespace umbra::filter {
namespace {

template <int N>
double scale_of(const Vector<N>& x) {
  if constexpr (N > 3) return x(3);
  return 0.0;
}

template <int N>
double bias_of(const Vector<N>& x) {
  if constexpr (N > 4) return x(4);
  return 0.0;
}

template <int N>
Pose2 pose_of(const Vector<N>& x) {
  return {x(0), x(1), wrap_angle(x(2))};
}

// The sigma point `x` after one step: the corrected odometry motion; s and b unchanged.
template <int N>
Vector<N> moved(const Vector<N>& x, const Pose2& motion, double distance_m) {
  const Pose2 p = pose_of<N>(x).compose(corrected_motion(motion, distance_m, scale_of<N>(x), bias_of<N>(x)));
  Vector<N> out = x;
  out(0) = p.x, out(1) = p.y, out(2) = p.heading;
  return out;
}

template <int N>
Matrix<N> process_noise(const Eigen::Matrix3d& motion_covariance, double heading_rad, double distance_m,
                        const OdometryCalibrationConfig& c) {
  Matrix<N> q = Matrix<N>::Zero();
  q.template topLeftCorner<3, 3>() = rotate_to_map(motion_covariance, heading_rad);
  const double km = std::abs(distance_m) / 1000.0;
  if constexpr (N > 3) q(3, 3) = c.scale_random_walk_per_sqrt_km * c.scale_random_walk_per_sqrt_km * km;
  if constexpr (N > 4)
    q(4, 4) = c.heading_bias_random_walk_rad_per_m_per_sqrt_km * c.heading_bias_random_walk_rad_per_m_per_sqrt_km * km;
  return q;
}

template <int N>
void reset_filter(UnscentedFilter<N>* f, const Pose2& pose, const Eigen::Matrix3d& pose_covariance,
                  const Vector<N>& calibration_mean, const Matrix<N>& calibration_block) {
  Vector<N> x = calibration_mean;
  x.template head<3>() = Eigen::Vector3d(pose.x, pose.y, pose.heading);
  Matrix<N> P = calibration_block;
  P.template topLeftCorner<3, 3>() = pose_covariance;
  f->reset(x, P);
}

// The prior of the calibration states (pose entries zero).
template <int N>
std::pair<Vector<N>, Matrix<N>> calibration_prior(const OdometryCalibrationConfig& c) {
  Vector<N> x = Vector<N>::Zero();
  Matrix<N> P = Matrix<N>::Zero();
  if constexpr (N > 3) x(3) = c.initial_scale, P(3, 3) = c.scale_sigma * c.scale_sigma;
  if constexpr (N > 4)
    x(4) = c.initial_heading_bias_rad_per_m, P(4, 4) = c.heading_bias_sigma_rad_per_m * c.heading_bias_sigma_rad_per_m;
  return {x, P};
}

template <int N>
CalibratedPredictResult predict_step(UnscentedFilter<N>* f, const Pose2& motion, double distance_m,
                                     const Eigen::Matrix3d& motion_covariance, const OdometryCalibrationConfig& c) {
  const Matrix<N> q = process_noise<N>(motion_covariance, f->mean()(2), distance_m, c);
  const auto model = [&](const Vector<N>& x) { return moved<N>(x, motion, distance_m); };
  CalibratedPredictResult r;
  if (f->predict(model, q).ok) return r.ok = true, r;
  Matrix<N> cov = f->covariance().diagonal().cwiseAbs().asDiagonal();
  f->reset(moved<N>(f->mean(), motion, distance_m), cov + q);
  return r;
}

// eq. (8) on the observed part: h(x) = its M residual components, measured as zero.
template <bool Fuse, int M, class Filter>
CalibratedUpdateResult measure_dimensions(Filter& f, const ObservedPose& observed) {
  const auto h = [&observed](const auto& x) {
    return Vector<M>(observed_residual(observed, Pose2(x(0), x(1), x(2))).template head<M>());
  };
  const Vector<M> zero = Vector<M>::Zero();
  const Matrix<M> noise = observed.variances.template head<M>().asDiagonal();
  UnscentedUpdate<M> u;
  if constexpr (Fuse) u = f.template update<M>(zero, noise, h, 0u);
  else u = f.template innovation<M>(zero, noise, h, 0u);
  CalibratedUpdateResult r;
  r.accepted = u.accepted, r.gated = u.gated, r.numerical_failure = u.numerical_failure;
  r.mahalanobis2 = u.mahalanobis2, r.gate_chi2 = u.gate_chi2;
  r.observed = observed;
  return r;
}

template <bool Fuse, class Filter>
CalibratedUpdateResult measure_observed(Filter& f, const ObservedPose& observed) {
  switch (observed.dimensions) {
    case 1: return measure_dimensions<Fuse, 1>(f, observed);
    case 2: return measure_dimensions<Fuse, 2>(f, observed);
    case 3: return measure_dimensions<Fuse, 3>(f, observed);
    default: break;
  }
  CalibratedUpdateResult r;
  r.numerical_failure = !observed.ok;
  r.observed = observed;
  return r;
}

}  // namespace

CalibratedUkf::CalibratedUkf(const UkfConfig& ukf, const OdometryCalibrationConfig& calibration,
                             double unobserved_sigma_m)
    : calibration_(calibration), unobserved_sigma_m_(unobserved_sigma_m) {
  // The heading (component 2) is the only angle; s and b are not.
  switch (calibration.states) {
    case CalibrationStates::kNone: filter_.emplace<UnscentedFilter<3>>(ukf, kPoseAngles); break;
    case CalibrationStates::kScale: filter_.emplace<UnscentedFilter<4>>(ukf, kPoseAngles); break;
    case CalibrationStates::kScaleAndHeadingBias: filter_.emplace<UnscentedFilter<5>>(ukf, kPoseAngles); break;
  }
}

void CalibratedUkf::reset(const Pose2& pose, const Eigen::Matrix3d& pose_covariance) {
  std::visit(
      [&](auto& f) {
        constexpr int n = std::decay_t<decltype(f.mean())>::RowsAtCompileTime;
        const auto prior = calibration_prior<n>(calibration_);
        reset_filter<n>(&f, pose, pose_covariance, prior.first, prior.second);
      },
      filter_);
}

void CalibratedUkf::reset_pose(const Pose2& pose, const Eigen::Matrix3d& pose_covariance) {
  std::visit(
      [&](auto& f) {
        constexpr int n = std::decay_t<decltype(f.mean())>::RowsAtCompileTime;
        Matrix<n> block = Matrix<n>::Zero();
        if constexpr (n > 3)
          block.template bottomRightCorner<n - 3, n - 3>() = f.covariance().template bottomRightCorner<n - 3, n - 3>();
        reset_filter<n>(&f, pose, pose_covariance, Vector<n>(f.mean()), block);
      },
      filter_);
}

int CalibratedUkf::dimension() const { return state_dimension(calibration_.states); }

FullState CalibratedUkf::state() const {
  return std::visit(
      [](const auto& f) {
        constexpr int n = std::decay_t<decltype(f.mean())>::RowsAtCompileTime;
        FullState x = FullState::Zero();
        x.head<n>() = f.mean();
        return x;
      },
      filter_);
}

FullCovariance CalibratedUkf::covariance() const {
  return std::visit(
      [](const auto& f) {
        constexpr int n = std::decay_t<decltype(f.mean())>::RowsAtCompileTime;
        FullCovariance P = FullCovariance::Zero();
        P.topLeftCorner<n, n>() = f.covariance();
        return P;
      },
      filter_);
}

Pose2 CalibratedUkf::pose() const {
  const FullState x = state();
  return {x(0), x(1), x(2)};
}

Eigen::Matrix3d CalibratedUkf::pose_covariance() const { return covariance().topLeftCorner<3, 3>(); }

OdometryCalibration CalibratedUkf::calibration() const {
  const FullState x = state();
  const FullCovariance P = covariance();
  return {x(3), std::sqrt(std::max(0.0, P(3, 3))), x(4), std::sqrt(std::max(0.0, P(4, 4)))};
}

CalibratedPredictResult CalibratedUkf::predict(const Pose2& motion, double distance_m,
                                               const Eigen::Matrix3d& motion_covariance) {
  return std::visit(
      [&](auto& f) {
        constexpr int n = std::decay_t<decltype(f.mean())>::RowsAtCompileTime;
        return predict_step<n>(&f, motion, distance_m, motion_covariance, calibration_);
      },
      filter_);
}

ObservedPose CalibratedUkf::observe(const Pose2& measured, const Eigen::Matrix3d& measurement_noise) const {
  return observed_part(measured, measurement_noise, unobserved_sigma_m_);
}

CalibratedUpdateResult CalibratedUkf::update(const Pose2& measured, const Eigen::Matrix3d& measurement_noise) {
  return update(observe(measured, measurement_noise));
}

CalibratedUpdateResult CalibratedUkf::update(const ObservedPose& observed) {
  return std::visit([&](auto& f) { return measure_observed<true>(f, observed); }, filter_);
}

CalibratedUpdateResult CalibratedUkf::innovation(const Pose2& measured, const Eigen::Matrix3d& measurement_noise) const {
  const ObservedPose observed = observe(measured, measurement_noise);
  return std::visit([&](const auto& f) { return measure_observed<false>(f, observed); }, filter_);
}

}  // namespace umbra::filter
