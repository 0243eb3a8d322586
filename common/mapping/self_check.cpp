// A map's self-check without ground truth (mapping/self_check.hpp).
#include "mapping/self_check.hpp"

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <charconv>
#include <limits>
#include <string>

#include "core/angles.hpp"
#include "core/order_statistics.hpp"
#include "mapping/place_grid.hpp"
#include "registration/kdtree2d.hpp"

namespace umbra::mapping {
namespace {

/// A frame in map coordinates, with its search tree.
struct Placed {
  Eigen::Vector2d position = Eigen::Vector2d::Zero();
  std::vector<Eigen::Vector2d> points, normals;
  registration::KdTree2D tree;
  double path_m = 0.0;  ///< along the map poses from the first frame
  std::uint32_t drive = 0;
};

// The frames of the map and the revisits, in the order they were driven.
std::vector<const MapFrame*> in_drive_order(const Map& map, const std::vector<MapFrame>& revisits) {
  std::vector<const MapFrame*> all;
  all.reserve(map.frames.size() + revisits.size());
  for (const MapFrame& f : map.frames) all.push_back(&f);
  for (const MapFrame& f : revisits) all.push_back(&f);
  std::stable_sort(all.begin(), all.end(), [](const MapFrame* a, const MapFrame* b) {
    return a->drive != b->drive ? a->drive < b->drive : a->timestamp_s < b->timestamp_s;
  });
  return all;
}

std::vector<Placed> place(const std::vector<const MapFrame*>& frames) {
  std::vector<Placed> out(frames.size());
  for (std::size_t k = 0; k < frames.size(); ++k) {
    const MapFrame& f = *frames[k];
    Placed& p = out[k];
    p.drive = f.drive;
    p.position = f.pose.translation();
    p.points.reserve(f.scan.size());
    p.normals.reserve(f.scan.size());
    for (std::size_t i = 0; i < f.scan.size(); ++i) {
      p.points.push_back(f.pose.transform(f.scan.points[i]));
      p.normals.push_back(f.pose.rotate(f.scan.normals[i]));
    }
    p.tree.build(p.points);
    if (k > 0 && out[k - 1].drive == p.drive) p.path_m = out[k - 1].path_m + (p.position - out[k - 1].position).norm();
    else if (k > 0) p.path_m = out[k - 1].path_m + 1e6;  // another drive: far along any path
  }
  return out;
}

struct PairResidual {
  bool overlaps = false;
  double median_m = 0.0;
  bool degenerate = false;
};

double median(std::vector<double> v) { return umbra::median(std::move(v), MapSelfCheck::kNone); }
double quantile(std::vector<double> v, double q) { return umbra::quantile(std::move(v), q, MapSelfCheck::kNone); }

/// Whether the point-to-line information of the pairs leaves a direction unconstrained
/// (heading scaled by the lever arm so that units compare, as registration does).
bool degenerate(const Eigen::Matrix3d& H, double lever_m, double ratio) {
  const Eigen::Vector3d s(1.0, 1.0, 1.0 / std::max(lever_m, 1e-3));
  const Eigen::Matrix3d scaled = s.asDiagonal() * H * s.asDiagonal();
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(scaled, Eigen::EigenvaluesOnly);
  if (eig.info() != Eigen::Success) return true;
  const Eigen::Vector3d l = eig.eigenvalues();
  return !(l(2) > 0.0) || l(0) < ratio * l(2);
}

/// Every point of `later` against the nearest point of `earlier`, along its normal.
PairResidual residuals(const Placed& earlier, const Placed& later, const SelfCheckConfig& c) {
  PairResidual out;
  const double min_cos = std::cos(deg_to_rad(c.max_normal_angle_deg));
  std::vector<double> r;
  r.reserve(later.points.size());
  Eigen::Matrix3d H = Eigen::Matrix3d::Zero();
  double lever2 = 0.0;
  for (std::size_t i = 0; i < later.points.size(); ++i) {
    const Eigen::Vector2d& p = later.points[i];
    const int j = earlier.tree.nearest(p, c.correspondence_gate_m);
    if (j < 0) continue;
    const Eigen::Vector2d& n = earlier.normals[static_cast<std::size_t>(j)];
    if (std::abs(n.dot(later.normals[i])) < min_cos) continue;
    r.push_back(std::abs(n.dot(p - earlier.points[static_cast<std::size_t>(j)])));
    const Eigen::Vector2d arm = p - later.position;
    const Eigen::Vector3d J(n.x(), n.y(), n.x() * -arm.y() + n.y() * arm.x());
    H += J * J.transpose();
    lever2 += arm.squaredNorm();
  }
  const auto matched = static_cast<double>(r.size());
  out.overlaps = static_cast<int>(r.size()) >= c.min_correspondences &&
                 matched >= c.min_overlap * static_cast<double>(later.points.size());
  if (!out.overlaps) return out;
  out.median_m = median(std::move(r));
  out.degenerate = degenerate(H, std::sqrt(lever2 / matched), c.degeneracy_ratio);
  return out;
}

/// Earlier frames that show the place of frame `k` on other passes: nearest first, one per pass.
/// `grid` files every frame at `positions` (headings unused), so that the search costs the
/// frames around k, not every earlier frame.
std::vector<std::size_t> revisits_of(const std::vector<Placed>& frames, std::size_t k, const SelfCheckConfig& c,
                                     const PlaceGrid& grid, const std::vector<Pose2>& positions) {
  std::vector<std::pair<double, std::size_t>> candidates;
  const auto gap = static_cast<std::size_t>(std::max(1, c.revisit_min_index_gap));
  if (k < gap) return {};
  const std::vector<int> near = grid.near(positions[k], c.revisit_max_distance_m, kPi, positions,
                                          std::numeric_limits<std::size_t>::max(), static_cast<int>(k - gap));
  for (int n : near) {
    const auto i = static_cast<std::size_t>(n);
    const double d = (frames[i].position - frames[k].position).norm();
    const double path = frames[k].path_m - frames[i].path_m;
    if (path >= std::max(c.revisit_min_path_m, c.revisit_path_ratio * d)) candidates.emplace_back(d, i);
  }
  std::sort(candidates.begin(), candidates.end());
  std::vector<std::size_t> out;
  for (const auto& candidate : candidates) {
    const std::size_t i = candidate.second;  // (not a structured binding: clang 14 cannot capture those)
    if (static_cast<int>(out.size()) >= c.revisit_max_per_frame) break;
    const bool same_pass = std::any_of(out.begin(), out.end(), [&](std::size_t o) {
      return (o > i ? o - i : i - o) < gap;
    });
    if (!same_pass) out.push_back(i);
  }
  return out;
}

/// Fixed-point text ("nan", "inf" as such).
std::string number(double v, int decimals) {
  char buf[400];
  const auto r = std::to_chars(buf, buf + sizeof buf, v, std::chars_format::fixed, decimals);
  return std::string(buf, r.ptr);
}

std::string cm(double m) { return number(100.0 * m, 1) + " cm"; }

void gps_figures(const std::vector<GpsResidual>& gps, MapSelfCheck* out) {
  out->gps_fixes = static_cast<double>(gps.size());
  if (gps.empty()) return;
  double sum2 = 0.0, worst = 0.0, mahal2 = 0.0;
  std::size_t usable = 0;
  for (const GpsResidual& g : gps) {
    const double d = g.residual_m.norm();
    sum2 += d * d;
    worst = std::max(worst, d);
    const Eigen::LLT<Eigen::Matrix2d> llt(g.covariance);
    if (llt.info() != Eigen::Success) continue;  // a fix without a usable covariance: distance only
    mahal2 += g.residual_m.dot(llt.solve(g.residual_m));
    ++usable;
  }
  const auto n = static_cast<double>(gps.size());
  out->gps_residual_rms_m = std::sqrt(sum2 / n);
  out->gps_residual_max_m = worst;
  if (usable > 0) out->gps_normalised_rms = std::sqrt(mahal2 / static_cast<double>(usable));
}

void sigma_figures(const Map& map, MapSelfCheck* out) {
  std::vector<double> sigma;
  for (const MapFrame& f : map.frames) sigma.push_back(std::sqrt(std::max(0.0, f.covariance(0, 0) + f.covariance(1, 1))));
  if (sigma.empty()) return;
  out->frame_sigma_max_m = *std::max_element(sigma.begin(), sigma.end());
  out->frame_sigma_median_m = median(std::move(sigma));
}

void verdict(const SelfCheckConfig& c, MapSelfCheck* out) {
  const double level = out->neighbour_residual_median_m;
  if (out->revisit_pairs >= c.min_revisit_pairs && std::isfinite(level)) {
    const double allowed_m = std::max(c.max_revisit_ratio * level, level + c.min_revisit_excess_m);
    if (out->revisit_residual_median_m > allowed_m)
      out->reasons.push_back("places seen on different passes disagree: revisit residual " +
                             cm(out->revisit_residual_median_m) + " (median), " + number(out->revisit_ratio, 1) +
                             "x the " + cm(level) + " between neighbouring frames (allowed " +
                             number(c.max_revisit_ratio, 1) + "x or " + cm(level + c.min_revisit_excess_m) + ")");
  }
  if (out->gps_normalised_rms > c.max_gps_normalised_rms)
    out->reasons.push_back("the map misses its GPS fixes by " + number(out->gps_residual_rms_m, 2) + " m RMS (" +
                           number(out->gps_normalised_rms, 1) + " sigma, allowed " +
                           number(c.max_gps_normalised_rms, 1) + ")");
  if (out->degenerate_share > c.max_degenerate_share)
    out->reasons.push_back(number(100.0 * out->degenerate_share, 0) +
                           " % of the neighbouring frames do not constrain each other in every direction (allowed " +
                           number(100.0 * c.max_degenerate_share, 0) + " %): the map rests on odometry there");
  if (out->frame_sigma_max_m > c.max_frame_sigma_m)
    out->reasons.push_back("the map's own uncertainty reaches " + number(out->frame_sigma_max_m, 2) +
                           " m (1 sigma, median " + number(out->frame_sigma_median_m, 2) + " m; allowed " +
                           number(c.max_frame_sigma_m, 2) + " m): parts of it are not pinned down");
  out->verdict = out->reasons.empty() ? MapSelfCheck::Verdict::kOk : MapSelfCheck::Verdict::kSuspect;
}

}  // namespace

MapSelfCheck self_check(const Map& map, const std::vector<GpsResidual>& gps, const SelfCheckConfig& config,
                        const std::vector<MapFrame>& revisits) {
  MapSelfCheck out;
  const std::vector<Placed> frames = place(in_drive_order(map, revisits));
  std::vector<Pose2> positions;
  positions.reserve(frames.size());
  for (const Placed& f : frames) positions.emplace_back(f.position.x(), f.position.y(), 0.0);
  PlaceGrid grid(config.revisit_max_distance_m);  // cells of the search radius: 9 cells per query
  for (std::size_t k = 0; k < frames.size(); ++k) grid.add(static_cast<int>(k), positions[k]);
  std::vector<double> neighbour, revisit;
  std::size_t degenerate_pairs = 0;
  for (std::size_t k = 0; k < frames.size(); ++k) {
    for (int s = 1; s <= config.neighbour_span && static_cast<std::size_t>(s) <= k; ++s) {
      const Placed& earlier = frames[k - static_cast<std::size_t>(s)];
      if (earlier.drive != frames[k].drive) break;
      const PairResidual r = residuals(earlier, frames[k], config);
      if (!r.overlaps) continue;
      neighbour.push_back(r.median_m);
      degenerate_pairs += r.degenerate ? 1 : 0;
    }
    for (std::size_t i : revisits_of(frames, k, config, grid, positions)) {
      const PairResidual r = residuals(frames[i], frames[k], config);
      if (r.overlaps) revisit.push_back(r.median_m);
    }
  }
  out.neighbour_pairs = static_cast<double>(neighbour.size());
  out.neighbour_residual_median_m = median(neighbour);
  out.neighbour_residual_p90_m = quantile(neighbour, 0.9);
  out.registrations = out.neighbour_pairs;
  if (!neighbour.empty()) out.degenerate_share = static_cast<double>(degenerate_pairs) / out.neighbour_pairs;
  out.revisit_pairs = static_cast<double>(revisit.size());
  out.revisit_residual_median_m = median(revisit);
  out.revisit_residual_p90_m = quantile(revisit, 0.9);
  if (!revisit.empty() && std::isfinite(out.neighbour_residual_median_m)) {
    const double level = std::max(out.neighbour_residual_median_m, 1e-6);
    out.revisit_ratio = out.revisit_residual_median_m / level;
    const auto above = std::count_if(revisit.begin(), revisit.end(),
                                     [&](double r) { return r > config.inconsistent_pair_ratio * level; });
    out.revisit_inconsistent_share = static_cast<double>(above) / out.revisit_pairs;
  }
  gps_figures(gps, &out);
  sigma_figures(map, &out);
  verdict(config, &out);
  return out;
}

std::vector<GpsResidual> gps_residuals(const std::vector<KeyFrame>& frames, const std::vector<Pose2>& poses,
                                       const std::vector<GpsObservation>& gps, const GpsAnchorConfig& config) {
  std::vector<GpsResidual> out;
  if (frames.size() != poses.size()) return out;
  std::size_t rejected = 0;
  for (const GpsObservation& g : reject_gps_outliers(gps, config, &rejected)) {
    const int k = nearest_frame(frames, g.timestamp_s, config.max_time_to_frame_s);
    if (k < 0) continue;
    const auto ku = static_cast<std::size_t>(k);
    const Pose2 at_fix = poses[ku].compose(frames[ku].odometry.between(g.odometry));
    out.push_back({g.position_m - at_fix.transform(config.antenna_in_robot_m), g.covariance});
  }
  return out;
}

}  // namespace umbra::mapping
