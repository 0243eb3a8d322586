// The Cramer-Rao bound of a drive's poses (sim/pose_bound.hpp): the odometry's increment
// covariance against a Monte Carlo of eq. (5), the scans' information against a
// numerical Jacobian of the range model with the surfaces eliminated by dense algebra,
// and exact answers in a corridor (its walls say nothing along it).
#include <gtest/gtest.h>

#include <Eigen/Cholesky>
#include <cmath>
#include <functional>
#include <vector>

#include "core/angles.hpp"
#include "sim/noise.hpp"
#include "sim/pose_bound.hpp"

namespace umbra::sim {
namespace {

OdometryConfig noisy_odometry() {
  OdometryConfig c;
  c.scale_error = 0.0, c.turn_bias_rad_per_m = 0.0;
  c.ds_variance_m2_per_m = 4e-4, c.ds_variance_m2_per_rad = 1e-4;
  c.dr_variance_rad2_per_m = 1e-4, c.dr_variance_rad2_per_rad = 1e-3;
  c.step_m = 0.25;
  return c;
}

TEST(PoseBound, OdometryCovarianceMatchesMonteCarloOfEq5) {
  const OdometryConfig c = noisy_odometry();
  const Pose2 a(1.0, 2.0, 0.3), b = a * Pose2(1.9, 0.25, 0.26);
  const Eigen::Matrix3d model = odometry_increment_covariance(a, b, c);
  // The same steps, each measured with noise (measure_increment), composed.
  const OdometryIncrement total = true_increment(a, b);
  const int n = static_cast<int>(std::ceil(std::abs(total.ds_m) / c.step_m));
  NoiseStream noise(7, 0, NoiseSource::kOdometry);
  const int trials = 20000;
  std::vector<Eigen::Vector3d> samples;
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  for (int t = 0; t < trials; ++t) {
    Pose2 p;
    for (int k = 0; k < n; ++k) p = apply_increment(p, measure_increment({total.ds_m / n, total.dr_rad / n}, c, noise));
    samples.push_back(p.vector()), mean += p.vector();
  }
  mean /= trials;
  Eigen::Matrix3d sample = Eigen::Matrix3d::Zero();
  for (const auto& s : samples) sample += (s - mean) * (s - mean).transpose();
  sample /= trials - 1;
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(sample(i, i) / model(i, i), 1.0, 0.05) << "entry " << i;
  const double corr = model(1, 2) / std::sqrt(model(1, 1) * model(2, 2));
  EXPECT_GT(std::abs(corr), 0.5);  // cross-track follows the heading error
  EXPECT_NEAR(sample(1, 2) / std::sqrt(sample(1, 1) * sample(2, 2)), corr, 0.03);
}

// A room: two long walls, an end wall and a trunk; three poses looking along it.
struct Room {
  std::vector<Segment> walls{{{-20, 5}, {20, 5}}, {{-20, -5}, {20, -5}}, {{20, -5}, {20, 5}}};
  std::vector<Circle> trunks{{{6.0, 2.0}, 0.5}};
  std::vector<BoundScan> scans;
  Room() {
    for (const Pose2& p : {Pose2(0.0, 0.0, 0.0), Pose2(1.0, 0.3, 0.08), Pose2(2.2, -0.2, -0.05)})
      scans.push_back({p, -kPi / 2, deg_to_rad(1.0), 181});
  }
};

PoseBoundConfig scan_config() {
  PoseBoundConfig c;
  c.range_sigma_m = 0.03;
  c.bearing_sigma_rad = deg_to_rad(0.2);
  c.laser_in_robot = Pose2(0.4, 0.1, 0.02);
  c.use_odometry = false;
  return c;
}

// Fisher information of the same returns by numerical Jacobians of the range model,
// poses and surfaces together, the surfaces eliminated by a dense Schur complement.
Eigen::MatrixXd reference_information(const Room& room, const PoseBoundConfig& c) {
  const Raycaster world(room.walls, room.trunks);
  const int np = 3 * static_cast<int>(room.scans.size());
  const int nl = 2 * static_cast<int>(room.walls.size()) + 3 * static_cast<int>(room.trunks.size());
  Eigen::VectorXd theta(np + nl);  // poses, then (phi, d) per wall, (cx, cy, rho) per trunk
  for (std::size_t i = 0; i < room.scans.size(); ++i) theta.segment<3>(3 * static_cast<int>(i)) = room.scans[i].robot_pose.vector();
  for (std::size_t w = 0; w < room.walls.size(); ++w) {
    const Eigen::Vector2d d = room.walls[w].b - room.walls[w].a;
    const Eigen::Vector2d n = Eigen::Vector2d(-d.y(), d.x()).normalized();
    theta.segment<2>(np + 2 * static_cast<int>(w)) << std::atan2(n.y(), n.x()), n.dot(room.walls[w].a);
  }
  for (std::size_t t = 0; t < room.trunks.size(); ++t)
    theta.segment<3>(np + 2 * static_cast<int>(room.walls.size()) + 3 * static_cast<int>(t))
        << room.trunks[t].center, room.trunks[t].radius_m;
  Eigen::MatrixXd h = Eigen::MatrixXd::Zero(np + nl, np + nl);
  for (std::size_t i = 0; i < room.scans.size(); ++i) {
    const BoundScan& s = room.scans[i];
    const Pose2 laser = s.robot_pose * c.laser_in_robot;
    for (std::size_t k = 0; k < s.beams; ++k) {
      const double local = s.angle_min_rad + static_cast<double>(k) * s.angle_increment_rad;
      const Eigen::Vector2d u = direction_of(laser.heading + local);
      const RayHit hit = world.cast(laser.translation(), u, c.max_range_m);
      if (!hit.hit) continue;
      const Eigen::Vector2d in_laser = hit.range_m * direction_of(local);
      const bool wall = hit.surface == RayHit::Surface::kSegment;
      const int l = wall ? np + 2 * static_cast<int>(hit.index)
                         : np + 2 * static_cast<int>(room.walls.size()) + 3 * static_cast<int>(hit.index);
      const std::function<double(const Eigen::VectorXd&)> residual = [&](const Eigen::VectorXd& v) {
        const Pose2 robot(v(3 * static_cast<int>(i)), v(3 * static_cast<int>(i) + 1), v(3 * static_cast<int>(i) + 2));
        const Eigen::Vector2d x = (robot * c.laser_in_robot).transform(in_laser);
        if (wall) return Eigen::Vector2d(std::cos(v(l)), std::sin(v(l))).dot(x) - v(l + 1);
        return (x - Eigen::Vector2d(v(l), v(l + 1))).norm() - v(l + 2);
      };
      Eigen::VectorXd j = Eigen::VectorXd::Zero(np + nl);
      for (int p = 0; p < np + nl; ++p) {
        Eigen::VectorXd up = theta, down = theta;
        up(p) += 1e-6, down(p) -= 1e-6;
        j(p) = (residual(up) - residual(down)) / 2e-6;
      }
      const Eigen::Vector2d x = laser.translation() + hit.range_m * u;
      const Eigen::Vector2d n = wall ? Eigen::Vector2d(std::cos(theta(l)), std::sin(theta(l)))
                                     : Eigen::Vector2d((x - theta.segment<2>(l)).normalized());
      const double along = n.dot(u), across = n.x() * -u.y() + n.y() * u.x();
      const double var = c.range_sigma_m * c.range_sigma_m * along * along +
                         hit.range_m * hit.range_m * c.bearing_sigma_rad * c.bearing_sigma_rad * across * across;
      h += j * j.transpose() / var;
    }
  }
  const Eigen::MatrixXd hll = h.bottomRightCorner(nl, nl), hpl = h.topRightCorner(np, nl);
  const Eigen::LDLT<Eigen::MatrixXd> ldlt(hll);
  EXPECT_EQ(ldlt.info(), Eigen::Success);
  return h.topLeftCorner(np, np) - hpl * ldlt.solve(hpl.transpose());
}

TEST(PoseBound, ScanInformationMatchesNumericalJacobiansWithSurfacesEliminated) {
  const Room room;
  const PoseBoundConfig c = scan_config();
  const PoseInformation info = pose_information(Raycaster(room.walls, room.trunks), room.scans, {}, c);
  EXPECT_EQ(info.surfaces, 4u);
  EXPECT_GT(info.returns, 400u);
  const Eigen::MatrixXd ref = reference_information(room, c);
  ASSERT_EQ(info.matrix.rows(), ref.rows());
  const double scale = ref.cwiseAbs().maxCoeff();
  EXPECT_LT((info.matrix - ref).cwiseAbs().maxCoeff(), 1e-5 * scale);
  // Eliminating the surfaces costs information: the poses' own terms alone are larger.
  PoseBoundConfig known = c;
  known.surface_rank_tolerance = 2.0;  // every surface direction unobserved: nothing eliminated
  const PoseInformation all = pose_information(Raycaster(room.walls, room.trunks), room.scans, {}, known);
  EXPECT_GT(all.matrix.trace(), info.matrix.trace() * 1.01);
}

TEST(PoseBound, CorridorWallsSayNothingAlongIt) {
  // Two long parallel walls: along the corridor only the fixes hold a pose, exactly.
  const std::vector<Segment> walls{{{-1000, 3}, {1000, 3}}, {{-1000, -3}, {1000, -3}}};
  std::vector<BoundScan> scans;
  std::vector<BoundFix> fixes;
  for (int i = 0; i < 6; ++i) {
    scans.push_back({Pose2(1.5 * i, 0.1 * std::sin(i), 0.02 * i), -kPi / 2, deg_to_rad(1.0), 181});
    fixes.push_back({static_cast<std::size_t>(i), 0.05});
  }
  PoseBoundConfig c = scan_config();
  c.laser_in_robot = Pose2();
  const PoseBoundResult r = pose_bound(Raycaster(walls, {}), scans, fixes, c);
  ASSERT_TRUE(r.ok);
  ASSERT_EQ(r.covariances.size(), scans.size());
  // Across, the walls tie the poses together (offsets and headings, nearly exactly): what
  // is left is the straight line fitted to the fixes, var = s^2 (1/N + (x - mean)^2 / Sxx).
  const double mean_x = 1.5 * 2.5, sxx = 1.5 * 1.5 * 17.5;
  for (std::size_t i = 0; i < r.covariances.size(); ++i) {
    const Eigen::Matrix3d& cov = r.covariances[i];
    EXPECT_NEAR(cov(0, 0), 0.05 * 0.05, 1e-9);  // along: the fix alone
    const double dx = scans[i].robot_pose.x - mean_x;
    const double line_fit = 0.05 * 0.05 * (1.0 / 6.0 + dx * dx / sxx);
    EXPECT_GE(cov(1, 1), line_fit * (1 - 1e-9)) << "pose " << i;
    EXPECT_LE(cov(1, 1), line_fit * 1.02) << "pose " << i;
  }
  EXPECT_NEAR(r.position_rmse_bound_m, std::sqrt((r.covariances[0](0, 0) + r.covariances[0](1, 1))), 0.01);
  // Without the walls the heading is unobserved: no bound.
  c.use_scans = false;
  EXPECT_FALSE(pose_bound(Raycaster(walls, {}), scans, fixes, c).ok);
}

TEST(PoseBound, MoreDataNeverLoosensTheBound) {
  const Room room;
  std::vector<BoundFix> fixes{{0, 0.02}, {2, 0.02}};
  PoseBoundConfig c = scan_config();
  c.use_odometry = true;
  c.odometry = noisy_odometry();
  const PoseBoundResult with_scans = pose_bound(Raycaster(room.walls, room.trunks), room.scans, fixes, c);
  c.use_scans = false;
  const PoseBoundResult without = pose_bound(Raycaster(room.walls, room.trunks), room.scans, fixes, c);
  ASSERT_TRUE(with_scans.ok && without.ok);
  for (std::size_t i = 0; i < room.scans.size(); ++i)
    for (int k = 0; k < 3; ++k) EXPECT_LE(with_scans.covariances[i](k, k), without.covariances[i](k, k) * (1 + 1e-9));
  EXPECT_LT(with_scans.position_rmse_bound_m, without.position_rmse_bound_m);
  // Walls cut into pieces: their straightness is no longer known, the bound loosens.
  c.use_scans = true;
  const PoseBoundResult pieces =
      pose_bound(Raycaster(split_segments(room.walls, 2.0), room.trunks), room.scans, fixes, c);
  ASSERT_TRUE(pieces.ok);
  EXPECT_GT(pieces.position_rmse_bound_m, with_scans.position_rmse_bound_m);
  EXPECT_EQ(split_segments(room.walls, 2.0).size(), 20u + 20u + 5u);
}

}  // namespace
}  // namespace umbra::sim
