// Cramer-Rao bound of a simulated drive's poses (sensor model of Yang et al. 2011, section 5.1).
#include "sim/pose_bound.hpp"

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <map>
#include <utility>

#include "core/laser_noise.hpp"

namespace umbra::sim {
namespace {

Eigen::Vector2d perp(const Eigen::Vector2d& v) { return {-v.y(), v.x()}; }

// Pseudo-inverse of a small symmetric positive semi-definite matrix.
template <int K>
Eigen::Matrix<double, K, K> pseudo_inverse(const Eigen::Matrix<double, K, K>& m, double tolerance) {
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix<double, K, K>> es(m);
  const auto& ev = es.eigenvalues();
  const double largest = ev.cwiseAbs().maxCoeff();
  Eigen::Matrix<double, K, 1> inv = Eigen::Matrix<double, K, 1>::Zero();
  for (int k = 0; k < K; ++k)
    if (largest > 0.0 && ev(k) > tolerance * largest) inv(k) = 1.0 / ev(k);
  return es.eigenvectors() * inv.asDiagonal() * es.eigenvectors().transpose();
}

// One return's Jacobians: pose (x, y, heading) and its surface's parameters.
template <int K>
struct Observation {
  std::size_t pose = 0;
  Eigen::Vector3d jp;
  Eigen::Matrix<double, K, 1> jl;
  double weight = 0.0;
};

// A surface's returns, eliminated: information[i][j] -= B_i Hl^+ B_j^T.
template <int K>
void eliminate(const std::vector<Observation<K>>& obs, double tolerance, Eigen::MatrixXd* info) {
  Eigen::Matrix<double, K, K> hl = Eigen::Matrix<double, K, K>::Zero();
  std::map<std::size_t, Eigen::Matrix<double, 3, K>> b;
  for (const auto& o : obs) {
    hl += o.weight * o.jl * o.jl.transpose();
    auto it = b.try_emplace(o.pose, Eigen::Matrix<double, 3, K>::Zero()).first;
    it->second += o.weight * o.jp * o.jl.transpose();
  }
  const Eigen::Matrix<double, K, K> hinv = pseudo_inverse<K>(hl, tolerance);
  for (const auto& [i, bi] : b) {
    const Eigen::Matrix<double, 3, K> bh = bi * hinv;
    for (const auto& [j, bj] : b) {
      if (j < i) continue;
      const Eigen::Matrix3d s = bh * bj.transpose();
      const auto r = static_cast<Eigen::Index>(3 * i), c = static_cast<Eigen::Index>(3 * j);
      info->block<3, 3>(r, c) -= s;
      if (j != i) info->block<3, 3>(c, r) -= s.transpose();
    }
  }
}

// The scans' returns: the poses' own terms added to `info`, the surfaces' terms collected.
void add_scans(const Raycaster& world, const std::vector<BoundScan>& scans, const PoseBoundConfig& config,
               Eigen::MatrixXd* info, PoseInformation* out) {
  std::vector<std::vector<Observation<2>>> lines(world.segments().size());
  std::vector<std::vector<Observation<3>>> circles(world.circles().size());
  for (std::size_t i = 0; i < scans.size(); ++i) {
    const Pose2 laser = scans[i].robot_pose * config.laser_in_robot;
    const Eigen::Vector2d origin = laser.translation(), robot = scans[i].robot_pose.translation();
    for (std::size_t k = 0; k < scans[i].beams; ++k) {
      const double angle = laser.heading + scans[i].angle_min_rad + static_cast<double>(k) * scans[i].angle_increment_rad;
      const Eigen::Vector2d u = direction_of(angle);
      const RayHit hit = world.cast(origin, u, config.max_range_m);
      if (!hit.hit || hit.range_m < config.min_range_m || hit.range_m >= config.max_range_m) continue;
      if (hit.surface != RayHit::Surface::kSegment && hit.surface != RayHit::Surface::kCircle) continue;
      const Eigen::Vector2d x = origin + hit.range_m * u;
      Eigen::Vector2d n;
      if (hit.surface == RayHit::Surface::kSegment) {
        const Segment& s = world.segments()[hit.index];
        n = perp(s.b - s.a).normalized();
      } else {
        n = (x - world.circles()[hit.index].center).normalized();
      }
      const double var = laser_point_variance(hit.range_m * u, n, config.range_sigma_m, config.bearing_sigma_rad);
      const double w = 1.0 / std::max(var, 1e-12);
      const Eigen::Vector3d jp(n.x(), n.y(), n.dot(perp(x - robot)));
      const auto r = static_cast<Eigen::Index>(3 * i);
      info->block<3, 3>(r, r) += w * jp * jp.transpose();
      ++out->returns;
      if (hit.surface == RayHit::Surface::kSegment) {  // line n.x = d, n = (cos phi, sin phi)
        lines[hit.index].push_back({i, jp, Eigen::Vector2d(perp(n).dot(x), -1.0), w});
      } else {  // circle |x - c| = rho
        circles[hit.index].push_back({i, jp, Eigen::Vector3d(-n.x(), -n.y(), -1.0), w});
      }
    }
  }
  for (const auto& l : lines)
    if (!l.empty()) eliminate<2>(l, config.surface_rank_tolerance, info), ++out->surfaces;
  for (const auto& c : circles)
    if (!c.empty()) eliminate<3>(c, config.surface_rank_tolerance, info), ++out->surfaces;
}

// The scans in pairs (config.pairwise_gaps): each pair's 6 x 6 information from its two
// scans alone, added to the pair's blocks.
void add_pairs(const Raycaster& world, const std::vector<BoundScan>& scans, const PoseBoundConfig& config,
               Eigen::MatrixXd* info, PoseInformation* out) {
  for (std::size_t i = 0; i < scans.size(); ++i)
    for (int gap : config.pairwise_gaps) {
      if (gap < 1) continue;
      const std::size_t j = i + static_cast<std::size_t>(gap);
      if (j >= scans.size()) continue;
      Eigen::MatrixXd pair = Eigen::MatrixXd::Zero(6, 6);
      PoseInformation counts;
      add_scans(world, {scans[i], scans[j]}, config, &pair, &counts);
      out->returns += counts.returns;
      const auto a = static_cast<Eigen::Index>(3 * i), b = static_cast<Eigen::Index>(3 * j);
      info->block<3, 3>(a, a) += pair.block<3, 3>(0, 0);
      info->block<3, 3>(a, b) += pair.block<3, 3>(0, 3);
      info->block<3, 3>(b, a) += pair.block<3, 3>(3, 0);
      info->block<3, 3>(b, b) += pair.block<3, 3>(3, 3);
    }
}

// Relative pose a^-1 b: Jacobians with respect to a and b (x, y, heading each).
void between_jacobians(const Pose2& a, const Pose2& b, Eigen::Matrix3d* ja, Eigen::Matrix3d* jb) {
  const Eigen::Matrix2d rt = a.rotation().transpose();
  const Eigen::Vector2d d = b.translation() - a.translation();
  ja->setZero(), jb->setZero();
  ja->topLeftCorner<2, 2>() = -rt;
  ja->block<2, 1>(0, 2) = -perp(rt * d);  // d/dtheta R(theta)^T d = -J R^T d
  (*ja)(2, 2) = -1.0;
  jb->topLeftCorner<2, 2>() = rt;
  (*jb)(2, 2) = 1.0;
}

void add_odometry(const std::vector<BoundScan>& scans, const PoseBoundConfig& config, Eigen::MatrixXd* info) {
  for (std::size_t i = 0; i + 1 < scans.size(); ++i) {
    const Pose2& a = scans[i].robot_pose;
    const Pose2& b = scans[i + 1].robot_pose;
    const Eigen::Matrix3d w = pseudo_inverse<3>(odometry_increment_covariance(a, b, config.odometry), 1e-12);
    Eigen::Matrix3d ja, jb;
    between_jacobians(a, b, &ja, &jb);
    const auto ri = static_cast<Eigen::Index>(3 * i), rj = static_cast<Eigen::Index>(3 * (i + 1));
    info->block<3, 3>(ri, ri) += ja.transpose() * w * ja;
    info->block<3, 3>(rj, rj) += jb.transpose() * w * jb;
    info->block<3, 3>(ri, rj) += ja.transpose() * w * jb;
    info->block<3, 3>(rj, ri) += jb.transpose() * w * ja;
  }
}

}  // namespace

std::vector<Segment> split_segments(const std::vector<Segment>& segments, double max_length_m) {
  if (!(max_length_m > 0.0)) return segments;
  std::vector<Segment> out;
  for (const auto& s : segments) {
    const double length = (s.b - s.a).norm();
    const auto n = std::max<std::size_t>(1, static_cast<std::size_t>(std::ceil(length / max_length_m)));
    for (std::size_t k = 0; k < n; ++k) {
      const double t0 = static_cast<double>(k) / static_cast<double>(n), t1 = static_cast<double>(k + 1) / static_cast<double>(n);
      out.push_back({s.a + t0 * (s.b - s.a), s.a + t1 * (s.b - s.a)});
    }
  }
  return out;
}

Eigen::Matrix3d odometry_increment_covariance(const Pose2& a, const Pose2& b, const OdometryConfig& config) {
  const OdometryIncrement total = true_increment(a, b);
  const double step = config.step_m > 0.0 ? config.step_m : 0.05;
  const auto n = std::max<std::size_t>(1, static_cast<std::size_t>(std::ceil(std::abs(total.ds_m) / step)));
  const OdometryIncrement inc{total.ds_m / static_cast<double>(n), total.dr_rad / static_cast<double>(n)};
  const double ads = std::abs(inc.ds_m), adr = std::abs(inc.dr_rad);
  Eigen::Matrix2d q = Eigen::Matrix2d::Zero();
  q(0, 0) = config.ds_variance_m2_per_m * ads + config.ds_variance_m2_per_rad * adr;
  q(1, 1) = config.dr_variance_rad2_per_m * ads + config.dr_variance_rad2_per_rad * adr;
  Pose2 p;
  Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
  for (std::size_t k = 0; k < n; ++k) {  // eq. (5), linearised step by step
    const double mid = p.heading + 0.5 * inc.dr_rad, c = std::cos(mid), s = std::sin(mid);
    Eigen::Matrix3d f = Eigen::Matrix3d::Identity();
    f(0, 2) = -inc.ds_m * s, f(1, 2) = inc.ds_m * c;
    Eigen::Matrix<double, 3, 2> g;
    g << c, -0.5 * inc.ds_m * s, s, 0.5 * inc.ds_m * c, 0.0, 1.0;
    cov = f * cov * f.transpose() + g * q * g.transpose();
    p = apply_increment(p, inc);
  }
  return 0.5 * (cov + cov.transpose());
}

PoseInformation pose_information(const Raycaster& world, const std::vector<BoundScan>& scans,
                                 const std::vector<BoundFix>& fixes, const PoseBoundConfig& config) {
  PoseInformation out;
  const auto dim = static_cast<Eigen::Index>(3 * scans.size());
  out.matrix = Eigen::MatrixXd::Zero(dim, dim);
  if (config.use_scans && config.pairwise_gaps.empty()) add_scans(world, scans, config, &out.matrix, &out);
  if (config.use_scans && !config.pairwise_gaps.empty()) add_pairs(world, scans, config, &out.matrix, &out);
  if (config.use_odometry) add_odometry(scans, config, &out.matrix);
  if (config.anchor_first && !scans.empty()) out.matrix.topLeftCorner<3, 3>() += 1e12 * Eigen::Matrix3d::Identity();
  for (const auto& f : fixes) {
    if (f.scan >= scans.size() || !(f.sigma_m > 0.0)) continue;
    const auto r = static_cast<Eigen::Index>(3 * f.scan);
    out.matrix.block<2, 2>(r, r) += Eigen::Matrix2d::Identity() / (f.sigma_m * f.sigma_m);
  }
  return out;
}

PoseBoundResult pose_bound(const Raycaster& world, const std::vector<BoundScan>& scans,
                           const std::vector<BoundFix>& fixes, const PoseBoundConfig& config) {
  PoseBoundResult result;
  PoseInformation info = pose_information(world, scans, fixes, config);
  result.returns = info.returns, result.surfaces = info.surfaces;
  if (scans.empty()) return result;
  // Symmetric by construction up to rounding; LLT reads the lower triangle.
  const Eigen::LLT<Eigen::MatrixXd> llt(info.matrix);
  if (llt.info() != Eigen::Success) return result;
  const Eigen::MatrixXd cov = llt.solve(Eigen::MatrixXd::Identity(info.matrix.rows(), info.matrix.cols()));
  if (!cov.allFinite()) return result;
  double sum = 0.0;
  result.covariances.reserve(scans.size());
  for (std::size_t i = 0; i < scans.size(); ++i) {
    const auto r = static_cast<Eigen::Index>(3 * i);
    const Eigen::Matrix3d c = cov.block<3, 3>(r, r);
    if (!(c(0, 0) > 0.0 && c(1, 1) > 0.0 && c(2, 2) > 0.0)) return PoseBoundResult{};
    result.covariances.push_back(0.5 * (c + c.transpose()));
    sum += c(0, 0) + c(1, 1);
  }
  result.position_rmse_bound_m = std::sqrt(sum / static_cast<double>(scans.size()));
  result.ok = true;
  return result;
}

}  // namespace umbra::sim
