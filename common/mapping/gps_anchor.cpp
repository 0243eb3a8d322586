#include "mapping/gps_anchor.hpp"

#include <Eigen/Cholesky>
#include <algorithm>
#include <cmath>

#include "eval/rigid_fit.hpp"

namespace umbra::mapping {

std::vector<GpsWindow> split_windows(const std::vector<GpsObservation>& gps, double gap_s) {
  std::vector<GpsWindow> out;
  for (std::size_t k = 0; k < gps.size(); ++k) {
    if (out.empty() || gps[k].timestamp_s - gps[k - 1].timestamp_s > gap_s) out.push_back({k, k});
    out.back().end = k + 1;
  }
  return out;
}

namespace {
Eigen::Vector2d antenna_in_odometry(const GpsObservation& g, const GpsAnchorConfig& config) {
  return g.odometry.transform(config.antenna_in_robot_m);
}
}  // namespace

GpsAlignment align_odometry(const std::vector<GpsObservation>& gps, const GpsWindow& window,
                            const GpsAnchorConfig& config) {
  GpsAlignment out;
  std::vector<Eigen::Vector2d> source, target;
  for (std::size_t k = window.begin; k < window.end; ++k) {
    source.push_back(antenna_in_odometry(gps[k], config));
    target.push_back(gps[k].position_m);
  }
  out.fixes = source.size();
  if (source.size() < 2) return out;
  double extent = 0.0;
  for (const auto& s : source) extent = std::max(extent, (s - source.front()).norm());
  if (extent < config.min_window_extent_m) return out;
  const eval::RigidFitResult fit = eval::fit_rigid_2d(source, target);
  if (!fit.ok) return out;
  out.ok = true;
  out.odometry_to_map = fit.transform;
  out.rms_m = fit.rms_after_m;
  return out;
}

namespace {

// The rigid motion (odometry -> map) taking two antenna positions onto two fixes.
bool two_point_transform(const Eigen::Vector2d& a0, const Eigen::Vector2d& a1, const Eigen::Vector2d& b0,
                         const Eigen::Vector2d& b1, Pose2* t) {
  const Eigen::Vector2d da = a1 - a0, db = b1 - b0;
  if (da.norm() < 1e-6 || db.norm() < 1e-6) return false;
  const double rot = std::atan2(db.y(), db.x()) - std::atan2(da.y(), da.x());
  const Pose2 r(0.0, 0.0, rot);
  const Eigen::Vector2d shift = b0 - r.rotate(a0);
  *t = Pose2(shift.x(), shift.y(), wrap_angle(rot));
  return true;
}

}  // namespace

std::vector<GpsObservation> reject_gps_outliers(const std::vector<GpsObservation>& gps, const GpsAnchorConfig& config,
                                                std::size_t* rejected) {
  std::vector<GpsObservation> out;
  *rejected = 0;
  for (const GpsWindow& w : split_windows(gps, config.window_gap_s)) {
    std::vector<Eigen::Vector2d> antenna;
    std::vector<double> gate;
    for (std::size_t k = w.begin; k < w.end; ++k) {
      antenna.push_back(gps[k].odometry.transform(config.antenna_in_robot_m));
      const double sigma = std::sqrt(std::max(gps[k].covariance(0, 0), gps[k].covariance(1, 1)));
      gate.push_back(std::max(config.outlier_sigmas * sigma, config.min_outlier_m));
    }
    const std::size_t n = antenna.size();
    // Exhaustive RANSAC over pairs far enough apart to fix the rotation (windows are small).
    std::vector<bool> best(n, true);
    std::size_t best_count = 0;
    bool found = false;
    for (std::size_t i = 0; i < n; ++i)
      for (std::size_t j = i + 1; j < n; ++j) {
        if ((antenna[j] - antenna[i]).norm() < config.min_window_extent_m) continue;
        Pose2 t;
        if (!two_point_transform(antenna[i], antenna[j], gps[w.begin + i].position_m, gps[w.begin + j].position_m, &t))
          continue;
        std::vector<bool> in(n);
        std::size_t count = 0;
        for (std::size_t k = 0; k < n; ++k)
          count += in[k] = (t.transform(antenna[k]) - gps[w.begin + k].position_m).norm() <= gate[k];
        if (count > best_count) best_count = count, best = in, found = true;
      }
    // Too short a window to test rotation: the fixes must at least agree in translation.
    if (!found && n > 1) {
      for (std::size_t i = 0; i < n; ++i) {
        std::vector<bool> in(n);
        std::size_t count = 0;
        const Eigen::Vector2d shift = gps[w.begin + i].position_m - antenna[i];
        for (std::size_t k = 0; k < n; ++k)
          count += in[k] = (antenna[k] + shift - gps[w.begin + k].position_m).norm() <= gate[k] + (antenna[k] - antenna[i]).norm();
        if (count > best_count) best_count = count, best = in;
      }
    }
    // A window that cannot muster two agreeing fixes is kept only if it has one fix.
    for (std::size_t k = 0; k < n; ++k) {
      if (best[k] && (best_count >= 2 || n == 1)) out.push_back(gps[w.begin + k]);
      else ++*rejected;
    }
  }
  return out;
}

int nearest_frame(const std::vector<KeyFrame>& frames, double t, double max_dt_s) {
  return nearest_frame(frames, frames.size(), t, max_dt_s);
}

int nearest_frame(const std::vector<KeyFrame>& frames, std::size_t limit, double t, double max_dt_s) {
  const auto end = frames.begin() + static_cast<std::ptrdiff_t>(std::min(limit, frames.size()));
  if (end == frames.begin()) return -1;
  auto it = std::lower_bound(frames.begin(), end, t, [](const KeyFrame& f, double time) { return f.timestamp_s < time; });
  int best = -1;
  double best_dt = max_dt_s;
  for (auto c : {it, it == frames.begin() ? it : it - 1}) {
    if (c == end) continue;
    const double dt = std::abs(c->timestamp_s - t);
    if (dt <= best_dt) best_dt = dt, best = static_cast<int>(c - frames.begin());
  }
  return best;
}

namespace {

// The pose of frame `node` in the map from a window: a rigid fit of the antenna
// positions seen from the frame to the fixes, with the covariance of that fit.
bool window_pose(const std::vector<KeyFrame>& frames, const std::vector<GpsObservation>& gps, const GpsWindow& w,
                 int node, const GpsAnchorConfig& config, Pose2* pose, Eigen::Matrix3d* covariance) {
  std::vector<Eigen::Vector2d> source, target;
  Eigen::Matrix2d mean_cov = Eigen::Matrix2d::Zero();
  const Pose2& base = frames[static_cast<std::size_t>(node)].odometry;
  for (std::size_t k = w.begin; k < w.end; ++k) {
    source.push_back(base.between(gps[k].odometry).transform(config.antenna_in_robot_m));
    target.push_back(gps[k].position_m);
    mean_cov += gps[k].covariance;
  }
  if (source.size() < 2) return false;
  const double n = static_cast<double>(source.size());
  mean_cov /= n;
  const eval::RigidFitResult fit = eval::fit_rigid_2d(source, target);
  if (!fit.ok) return false;
  Eigen::Vector2d centroid = Eigen::Vector2d::Zero();
  for (const auto& s : source) centroid += s;
  centroid /= n;
  double spread2 = 0.0;
  for (const auto& s : source) spread2 += (s - centroid).squaredNorm();
  if (spread2 < config.min_window_extent_m * config.min_window_extent_m) return false;
  *pose = fit.transform;
  // Position of the centroid: mean_cov / n; heading: sigma^2 / spread; the frame's
  // position inherits the heading error through the lever arm to the centroid.
  const double sigma2 = 0.5 * mean_cov.trace();
  const double var_h = sigma2 / spread2;
  const Eigen::Vector2d lever = pose->rotate(centroid);
  const Eigen::Vector2d dpos_dh(lever.y(), -lever.x());  // moving heading swings the origin about the centroid
  Eigen::Matrix3d c = Eigen::Matrix3d::Zero();
  c.topLeftCorner<2, 2>() = mean_cov / n + var_h * dpos_dh * dpos_dh.transpose();
  c(2, 2) = var_h;
  c.block<2, 1>(0, 2) = var_h * dpos_dh;
  c.block<1, 2>(2, 0) = (var_h * dpos_dh).transpose();
  *covariance = c;
  return true;
}

}  // namespace

GpsConstraintStats add_gps_constraints(const std::vector<KeyFrame>& frames, const std::vector<GpsObservation>& gps,
                                       const GpsAnchorConfig& config, std::size_t frame_limit,
                                       optimization::PoseGraph* graph) {
  GpsConstraintStats stats;
  const std::size_t limit = std::min(frame_limit, frames.size());
  if (limit == 0) return stats;
  const std::vector<KeyFrame>& usable = frames;  // the first `limit` of them (no copy: frames hold scans)
  if (config.mode == "fixes") {
    for (const auto& g : gps) {
      const int node = nearest_frame(usable, limit, g.timestamp_s, config.max_time_to_frame_s);
      if (node < 0) {
        ++stats.fixes_unmatched;
        continue;
      }
      const Pose2 rel = usable[static_cast<std::size_t>(node)].odometry.between(g.odometry);
      graph->add_position(node, rel.transform(config.antenna_in_robot_m), g.position_m, g.covariance,
                          config.robust_scale > 0.0 ? optimization::RobustKernel::cauchy(config.robust_scale)
                                                    : optimization::RobustKernel::none());
      ++stats.fixes_used;
    }
    stats.windows = split_windows(gps, config.window_gap_s).size();
    return stats;
  }
  // "poses" / "paper": window poses.
  const auto windows = split_windows(gps, config.window_gap_s);
  stats.windows = windows.size();
  std::vector<std::pair<int, std::pair<Pose2, Eigen::Matrix3d>>> anchors;
  for (const auto& w : windows) {
    const double mid_t = 0.5 * (gps[w.begin].timestamp_s + gps[w.end - 1].timestamp_s);
    const int node = nearest_frame(usable, limit, mid_t, 1e9);
    Pose2 pose;
    Eigen::Matrix3d cov;
    if (node < 0 || !window_pose(usable, gps, w, node, config, &pose, &cov)) {
      stats.fixes_unmatched += w.end - w.begin;
      continue;
    }
    stats.fixes_used += w.end - w.begin;
    anchors.push_back({node, {pose, cov}});
  }
  if (anchors.empty()) return stats;
  if (config.mode == "poses") {
    for (const auto& a : anchors) graph->add_prior(a.first, a.second.first, a.second.second);
    stats.pose_priors = anchors.size();
    return stats;
  }
  // "paper": entry absolute; every later window relative to the entry, eq. (3)-(4).
  graph->add_prior(anchors.front().first, anchors.front().second.first, anchors.front().second.second);
  ++stats.pose_priors;
  for (std::size_t k = 1; k < anchors.size(); ++k) {
    const Pose2& x0 = anchors.front().second.first;
    const Pose2& xn = anchors[k].second.first;
    const Pose2 t = x0.between(xn);  // eq. (3): (tx, ty, tr) = g(X_0, X_n)
    // Covariance of g by first-order propagation of both windows' errors.
    const double c = std::cos(x0.heading), s = std::sin(x0.heading);
    const double dx = xn.x - x0.x, dy = xn.y - x0.y;
    Eigen::Matrix3d j0, jn;
    j0 << -c, -s, -s * dx + c * dy, s, -c, -c * dx - s * dy, 0, 0, -1;
    jn << c, s, 0, -s, c, 0, 0, 0, 1;
    const Eigen::Matrix3d cov = j0 * anchors.front().second.second * j0.transpose() +
                                jn * anchors[k].second.second * jn.transpose();
    if (anchors[k].first == anchors.front().first) continue;
    graph->add_relative(anchors.front().first, anchors[k].first, t, cov);
    ++stats.relative;
  }
  return stats;
}

}  // namespace umbra::mapping
