// Yang et al. 2011, section 2: the weighted closed-form solution of E_ICP, and the
// point-to-line alternative's normal equations.
#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>

#include "registration/icp_steps.hpp"

namespace umbra::registration {

bool solve_point_to_point(const ReferenceScan& reference, const ScanPoints& source,
                          const std::vector<Correspondence>& pairs, Pose2* pose) {
  const auto& ref = reference.scan().points;
  double w_sum = 0.0;
  Eigen::Vector2d p_bar = Eigen::Vector2d::Zero(), c_bar = Eigen::Vector2d::Zero();
  for (const auto& c : pairs) {
    if (c.weight <= 0.0) continue;
    w_sum += c.weight;
    p_bar += c.weight * source.points[static_cast<std::size_t>(c.source)];
    c_bar += c.weight * ref[static_cast<std::size_t>(c.reference)];
  }
  if (w_sum <= 0.0) return false;
  p_bar /= w_sum, c_bar /= w_sum;
  double num = 0.0, den = 0.0;
  for (const auto& c : pairs) {
    if (c.weight <= 0.0) continue;
    const Eigen::Vector2d dp = source.points[static_cast<std::size_t>(c.source)] - p_bar;
    const Eigen::Vector2d dc = ref[static_cast<std::size_t>(c.reference)] - c_bar;
    num += c.weight * (dp.x() * dc.y() - dp.y() * dc.x());
    den += c.weight * (dp.x() * dc.x() + dp.y() * dc.y());
  }
  if (num == 0.0 && den == 0.0) return false;
  const double tr = std::atan2(num, den);  // tr = arctan(...)
  const double ct = std::cos(tr), st = std::sin(tr);
  // tx = c_x - (x cos tr - y sin tr), ty = c_y - (x sin tr + y cos tr)
  *pose = Pose2(c_bar.x() - (p_bar.x() * ct - p_bar.y() * st), c_bar.y() - (p_bar.x() * st + p_bar.y() * ct), tr);
  return true;
}

Information accumulate(const ReferenceScan& reference, const ScanPoints& source,
                       const std::vector<Correspondence>& pairs, const Pose2& pose, IcpMetric metric) {
  Information info;
  info.residual_dims = metric == IcpMetric::kPointToLine ? 1 : 2;
  const double c = std::cos(pose.heading), s = std::sin(pose.heading);
  const auto& ref_pts = reference.scan().points;
  const auto& ref_nrm = reference.scan().normals;
  for (const auto& k : pairs) {
    if (k.weight <= 0.0) continue;
    const Eigen::Vector2d& p = source.points[static_cast<std::size_t>(k.source)];
    const Eigen::Vector2d rp(c * p.x() - s * p.y(), s * p.x() + c * p.y());
    const Eigen::Vector2d drp(-rp.y(), rp.x());  // d(R p)/d heading
    const Eigen::Vector2d r = rp + pose.translation() - ref_pts[static_cast<std::size_t>(k.reference)];
    info.weight_sum += k.weight;
    info.lambda_sum += k.weight * k.sigma * k.sigma;
    if (metric == IcpMetric::kPointToLine) {
      const Eigen::Vector2d& n = ref_nrm[static_cast<std::size_t>(k.reference)];
      const Eigen::Vector3d J(n.x(), n.y(), n.dot(drp));
      const double e = n.dot(r);
      info.H.noalias() += k.weight * J * J.transpose();
      info.g.noalias() += k.weight * e * J;
      info.weighted_sq_sum += k.weight * e * e;
    } else {
      Eigen::Matrix<double, 2, 3> J;
      J << 1.0, 0.0, drp.x(), 0.0, 1.0, drp.y();
      info.H.noalias() += k.weight * J.transpose() * J;
      info.g.noalias() += k.weight * J.transpose() * r;
      info.weighted_sq_sum += k.weight * r.squaredNorm();
    }
  }
  return info;
}

Eigen::Matrix3d lever_scaling(double lever_m) {
  return Eigen::Vector3d(1.0, 1.0, 1.0 / std::max(lever_m, 1e-3)).asDiagonal();
}

double residual_variance(const Information& info) {
  const double dof = info.lambda_sum * info.residual_dims - 3.0;
  return dof > 0.0 ? info.weighted_sq_sum / dof : 1.0;
}

bool solve_constrained_step(const Information& info, double lever_m, double degeneracy_ratio,
                            Eigen::Vector3d* delta) {
  const Eigen::Matrix3d S = lever_scaling(lever_m);
  const Eigen::Matrix3d Hs = S * info.H * S;
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(Hs);
  if (eig.info() != Eigen::Success) return false;
  const Eigen::Vector3d lambda = eig.eigenvalues();
  if (!(lambda(2) > 0.0) || !std::isfinite(lambda(2))) return false;
  const Eigen::Vector3d gs = S * info.g;
  Eigen::Vector3d step_s = Eigen::Vector3d::Zero();
  for (int k = 0; k < 3; ++k) {
    if (lambda(k) < degeneracy_ratio * lambda(2)) continue;  // unconstrained direction: no step
    const Eigen::Vector3d v = eig.eigenvectors().col(k);
    step_s -= v * (v.dot(gs) / lambda(k));
  }
  *delta = S * step_s;
  return delta->allFinite();
}

CovarianceResult estimate_covariance(const Information& info, double lever_m, const IcpConfig& config,
                                     double weakest_cap) {
  CovarianceResult out;
  const double sigma2 = residual_variance(info);
  const Eigen::Matrix3d S = lever_scaling(lever_m);
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(S * info.H * S);
  Eigen::Vector3d lambda = eig.eigenvalues().cwiseMax(0.0);
  lambda(0) = std::min(lambda(0), std::max(0.0, weakest_cap));
  out.information_ratio = lambda(2) > 0.0 ? lambda(0) / lambda(2) : 0.0;
  const double unconstrained_var = config.unconstrained_sigma_m * config.unconstrained_sigma_m;
  Eigen::Matrix3d cov_s = Eigen::Matrix3d::Zero();
  for (int k = 0; k < 3; ++k) {
    const Eigen::Vector3d v = eig.eigenvectors().col(k);
    const bool weak = !(lambda(k) > config.degeneracy_ratio * lambda(2)) || eig.info() != Eigen::Success;
    if (weak) out.degenerate = true;
    const double var = weak ? unconstrained_var : std::min(unconstrained_var, sigma2 / lambda(k));
    cov_s += var * v * v.transpose();
  }
  out.weakest_direction = eig.eigenvectors().col(0);
  out.covariance = config.covariance_scale * (S * cov_s * S);
  const double t2 = config.min_sigma_translation_m * config.min_sigma_translation_m;
  const double r2 = config.min_sigma_rotation_rad * config.min_sigma_rotation_rad;
  out.covariance(0, 0) += t2, out.covariance(1, 1) += t2, out.covariance(2, 2) += r2;
  return out;
}

}  // namespace umbra::registration
