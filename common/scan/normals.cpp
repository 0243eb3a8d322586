#include "scan/normals.hpp"

#include <algorithm>
#include <cmath>

namespace umbra::scan {

PointNormal fit_line_normal(const std::vector<Eigen::Vector2d>& points) {
  PointNormal out;
  const std::size_t n = points.size();
  if (n < 2) return out;
  Eigen::Vector2d mean = Eigen::Vector2d::Zero();
  for (const auto& p : points) mean += p;
  mean /= static_cast<double>(n);
  double sxx = 0, sxy = 0, syy = 0;
  for (const auto& p : points) {
    const Eigen::Vector2d d = p - mean;
    sxx += d.x() * d.x(), sxy += d.x() * d.y(), syy += d.y() * d.y();
  }
  // Closed-form eigen decomposition of the symmetric 2x2 scatter matrix.
  const double half_trace = 0.5 * (sxx + syy);
  const double radius = std::hypot(0.5 * (sxx - syy), sxy);
  const double lambda_min = std::max(0.0, half_trace - radius);
  if (radius <= 1e-15 * std::max(1.0, half_trace)) return out;  // isotropic: no direction
  // Eigenvector of lambda_min: (sxy, lambda_min - sxx) or (lambda_min - syy, sxy).
  Eigen::Vector2d v(sxy, lambda_min - sxx);
  const Eigen::Vector2d w(lambda_min - syy, sxy);
  if (w.squaredNorm() > v.squaredNorm()) v = w;
  const double norm = v.norm();
  if (norm <= 0.0) return out;
  out.normal = v / norm;
  out.fit_error_m = std::sqrt(lambda_min / static_cast<double>(n));
  out.valid = true;
  return out;
}

std::vector<PointNormal> estimate_normals(const ProjectedScan& scan, const std::vector<Cluster>& clusters,
                                          const NormalConfig& config) {
  std::vector<PointNormal> out(scan.points.size());
  std::vector<Eigen::Vector2d> hood;
  hood.reserve(static_cast<std::size_t>(2 * config.half_window + 1));
  const double max_d2 = config.max_neighbour_distance_m * config.max_neighbour_distance_m;
  for (const Cluster& c : clusters) {
    for (std::size_t k = c.begin; k < c.end; ++k) {
      hood.clear();
      const Eigen::Vector2d& p = scan.points[k];
      const std::size_t lo = k >= c.begin + static_cast<std::size_t>(config.half_window)
                                 ? k - static_cast<std::size_t>(config.half_window)
                                 : c.begin;
      const std::size_t hi = std::min(c.end, k + static_cast<std::size_t>(config.half_window) + 1);
      for (std::size_t j = lo; j < hi; ++j)
        if ((scan.points[j] - p).squaredNorm() <= max_d2) hood.push_back(scan.points[j]);
      if (static_cast<int>(hood.size()) < config.min_neighbours + 1) continue;
      PointNormal pn = fit_line_normal(hood);
      if (!pn.valid) continue;
      if (pn.normal.dot(scan.sensor_in_robot - p) < 0.0) pn.normal = -pn.normal;
      out[k] = pn;
    }
  }
  return out;
}

}  // namespace umbra::scan
