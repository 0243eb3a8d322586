#include <algorithm>
#include <cmath>

#include "core/angles.hpp"
#include "core/laser_noise.hpp"
#include "registration/icp_steps.hpp"

namespace umbra::registration {

namespace {

// Sigma of the point-to-line residual of a source point (its ray `source_ray`, rotated
// into the reference frame) against reference point r with normal n: both points' noise
// (rays start at the robot origin: scans are in the robot frame; the laser's mounting
// offset is neglected), and at least one range sigma (at grazing incidence the range
// noise alone would claim a line known exactly).
double residual_sigma(const Eigen::Vector2d& source_ray, const Eigen::Vector2d& r, const Eigen::Vector2d& n,
                      double sr, double sb) {
  const double var = laser_point_variance(source_ray, n, sr, sb) + laser_point_variance(r, n, sr, sb);
  return std::sqrt(std::max({var, sr * sr, 1e-12}));
}

}  // namespace

void find_correspondences(const ReferenceScan& reference, const ScanPoints& source, const Pose2& pose,
                          const IcpPrior& prior, const IcpConfig& config, std::vector<Correspondence>* out) {
  out->clear();
  const double cos_max = std::cos(deg_to_rad(config.max_normal_angle_deg));
  const double st2 = prior.sigma_translation_m * prior.sigma_translation_m;
  const double sr2 = prior.sigma_rotation_rad * prior.sigma_rotation_rad;
  const double c = std::cos(pose.heading), s = std::sin(pose.heading);
  const auto& ref_pts = reference.scan().points;
  const auto& ref_nrm = reference.scan().normals;
  const bool point_to_line = config.metric == IcpMetric::kPointToLine;
  const double sr = config.point_range_noise_m, sb = deg_to_rad(config.point_bearing_noise_deg);
  const bool noise_model = sr > 0.0 || sb > 0.0;
  for (std::size_t i = 0; i < source.points.size(); ++i) {
    const Eigen::Vector2d& p = source.points[i];
    const Eigen::Vector2d q(c * p.x() - s * p.y() + pose.x, s * p.x() + c * p.y() + pose.y);
    // Gate: the prediction's uncertainty at this point's lever arm.
    const double gate = std::clamp(config.gate_sigmas * std::sqrt(st2 + p.squaredNorm() * sr2), config.min_gate_m,
                                   config.max_gate_m);
    double d2 = 0.0;
    const int j = reference.tree().nearest(q, gate, &d2);
    if (j < 0) continue;
    const Eigen::Vector2d& n_src = source.normals[i];
    const Eigen::Vector2d n_rot(c * n_src.x() - s * n_src.y(), s * n_src.x() + c * n_src.y());
    const Eigen::Vector2d& n_ref = ref_nrm[static_cast<std::size_t>(j)];
    if (n_rot.dot(n_ref) < cos_max) continue;  // normals must agree (both face their sensor)
    const Eigen::Vector2d& r = ref_pts[static_cast<std::size_t>(j)];
    const double e = point_to_line ? std::abs(n_ref.dot(q - r)) : std::sqrt(d2);
    const double sigma = point_to_line && noise_model ? residual_sigma(q - pose.translation(), r, n_ref, sr, sb) : 1.0;
    out->push_back({static_cast<int>(i), j, e, 1.0, sigma});
  }
}

double m_estimator_weight(double e, double mean, double sigma) {
  const double full = mean + sigma;
  if (e <= full) return 1.0;
  if (e <= mean + 3.0 * sigma) return full / e;
  return 0.0;
}

int weigh_correspondences(std::vector<Correspondence>* pairs, bool m_estimator) {
  if (pairs->empty()) return 0;
  if (!m_estimator) {
    for (auto& c : *pairs) c.weight = 1.0 / (c.sigma * c.sigma);
    return static_cast<int>(pairs->size());
  }
  double sum = 0.0, sum2 = 0.0;
  for (const auto& c : *pairs) {
    const double e = c.residual / c.sigma;
    sum += e, sum2 += e * e;
  }
  const double n = static_cast<double>(pairs->size());
  const double mean = sum / n;
  const double sigma = std::sqrt(std::max(0.0, sum2 / n - mean * mean));
  int kept = 0;
  for (auto& c : *pairs) {
    c.weight = m_estimator_weight(c.residual / c.sigma, mean, sigma) / (c.sigma * c.sigma);
    if (c.weight > 0.0) ++kept;
  }
  return kept;
}

}  // namespace umbra::registration
