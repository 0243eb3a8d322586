// Scan adjustment internals: a cell's line and its tests (scan_line_fit.hpp).
#include "optimization/scan_line_fit.hpp"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <array>
#include <cmath>

namespace umbra::optimization::scan_detail {

bool rms_test(const ScanAdjustmentConfig& c) { return !(c.max_cell_size_m > c.cell_size_m) && !c.use_returns; }

double mean_chi2(const std::vector<Eigen::Vector2d>& q, const std::vector<double>& variance, const Eigen::Vector2d& mu,
                 const Eigen::Vector2d& n) {
  double sum = 0.0;
  for (std::size_t i = 0; i < q.size(); ++i) sum += std::pow(n.dot(q[i] - mu), 2) / variance[i];
  return q.empty() ? 0.0 : sum / static_cast<double>(q.size());
}

bool fit_line(const std::vector<Eigen::Vector2d>& q, const std::vector<Eigen::Vector2d>& normals,
              const std::vector<double>& variance, const ScanAdjustmentConfig& c, Eigen::Vector2d* centroid,
              Eigen::Vector2d* normal, bool check_rms) {
  Eigen::Vector2d mean = Eigen::Vector2d::Zero(), nsum = Eigen::Vector2d::Zero();
  double wsum = 0.0;
  for (std::size_t i = 0; i < q.size(); ++i) mean += q[i] / variance[i], wsum += 1.0 / variance[i];
  mean /= wsum;
  Eigen::Matrix2d scatter = Eigen::Matrix2d::Zero();
  for (std::size_t i = 0; i < q.size(); ++i) scatter += (q[i] - mean) * (q[i] - mean).transpose() / variance[i];
  scatter /= wsum;
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> eig(scatter);
  if (eig.info() != Eigen::Success) return false;
  if (check_rms && std::sqrt(std::max(0.0, eig.eigenvalues()(0))) > c.max_line_rms_m) return false;
  if (std::sqrt(std::max(0.0, eig.eigenvalues()(1))) < 2.0 * c.point_sigma_m) return false;  // a spot, no line
  Eigen::Vector2d n = eig.eigenvectors().col(0);
  for (const auto& m : normals) nsum += m;
  if (n.dot(nsum) < 0.0) n = -n;
  double turn2 = 0.0;
  for (const auto& m : normals) {
    const double a = std::atan2(n.x() * m.y() - n.y() * m.x(), n.dot(m));
    turn2 += a * a;
  }
  if (std::sqrt(turn2 / static_cast<double>(normals.size())) > c.max_normal_rms_deg * M_PI / 180.0) return false;
  *centroid = mean, *normal = n;
  return true;
}

bool refit_by_line(const std::vector<WorldScan>& world, const std::vector<Observation>& used,
                   const std::vector<Eigen::Vector2d>& q, const std::vector<Eigen::Vector2d>& normals,
                   std::vector<double>* variance, const ScanAdjustmentConfig& c, Eigen::Vector2d* mu, Eigen::Vector2d* n,
                   bool check_rms) {
  if (!c.variance_from_line) return true;
  for (std::size_t i = 0; i < used.size(); ++i) {
    const WorldScan& ws = world[static_cast<std::size_t>(used[i].frame)];
    (*variance)[i] = point_variance(ws.local[static_cast<std::size_t>(used[i].point)], ws.pose.inverse().rotate(*n), c);
  }
  return fit_line(q, normals, *variance, c, mu, n, check_rms);
}

bool lacks_fit(const CellPoints& p, const Eigen::Vector2d& mu, const Eigen::Vector2d& n, int pieces, double sigmas,
               double floor_m, bool trend) {
  if (pieces < 2) return false;
  const Eigen::Vector2d t = perp(n);
  double t0 = 1e300, t1 = -1e300;
  for (const auto& q : p.q) t0 = std::min(t0, t.dot(q - mu)), t1 = std::max(t1, t.dot(q - mu));
  if (!(t1 > t0)) return false;
  // Per piece, weights 1 / variance: sums of w, w s, w r, w s^2, w s r (s along, r across).
  std::vector<std::array<double, 5>> sums(static_cast<std::size_t>(pieces), {0.0, 0.0, 0.0, 0.0, 0.0});
  for (std::size_t i = 0; i < p.q.size(); ++i) {
    const double along = t.dot(p.q[i] - mu), r = n.dot(p.q[i] - mu), w = 1.0 / p.variance[i];
    const auto b = static_cast<std::size_t>(std::min(pieces - 1, static_cast<int>((along - t0) / (t1 - t0) * pieces)));
    auto& a = sums[b];
    a[0] += w, a[1] += w * along, a[2] += w * r, a[3] += w * along * along, a[4] += w * along * r;
  }
  const double half_piece = 0.5 * (t1 - t0) / pieces;
  for (const auto& a : sums) {
    if (!(a[0] > 0.0)) continue;
    if (std::abs(a[2] / a[0]) > sigmas / std::sqrt(a[0]) + floor_m) return true;  // the piece is off the line
    if (!trend) continue;
    // The piece's own trend (weighted least squares slope of r on s): the line tilts
    // through it, as one line through two parallel walls tilts through both.
    const double sss = a[3] - a[1] * a[1] / a[0], ssr = a[4] - a[1] * a[2] / a[0];
    if (!(sss > 0.0)) continue;
    const double slope = ssr / sss, se = 1.0 / std::sqrt(sss);
    if (std::abs(slope) * half_piece > sigmas * se * half_piece + floor_m) return true;
  }
  return false;
}

}  // namespace umbra::optimization::scan_detail
