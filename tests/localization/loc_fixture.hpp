#pragma once
// Small synthetic worlds for the localizer tests: a rectangular loop street between
// walls, two blocks and pillars (every direction constrained), and a straight entry
// street to the west of it that the map does not cover; a tunnel between two streets. Maps are built from known poses
// with exact ray-cast scans (tests/support/synthetic_world.hpp); drives have seeded,
// slightly biased odometry.
#include <cmath>
#include <random>
#include <vector>

#include "core/map.hpp"
#include "localization/localizer.hpp"
#include "scan/preprocess.hpp"
#include "support/synthetic_world.hpp"

namespace umbra::loctest {

using testing::LaserSpec;
using testing::World;

inline World loop_world() {
  World w;
  // Outer boundary of the loop, with notches so no stretch is a plain corridor.
  w.add_polygon({{-6, -6}, {14, -6}, {14, -8}, {20, -8}, {20, -6}, {46, -6}, {46, 8}, {48, 8}, {48, 13}, {46, 13},
                 {46, 26}, {28, 26}, {28, 28}, {22, 28}, {22, 26}, {-6, 26}, {-6, 6}},
                false);
  w.add_box(6, 6, 16, 14);
  w.add_box(20, 5, 34, 15);
  for (const Eigen::Vector2d& c : {Eigen::Vector2d(10, -3.5), Eigen::Vector2d(27, -3.0), Eigen::Vector2d(43, 4),
                                   Eigen::Vector2d(42, 18), Eigen::Vector2d(33, 22.5), Eigen::Vector2d(12, 23),
                                   Eigen::Vector2d(-3, 17), Eigen::Vector2d(-2.5, 3)})
    w.circles.push_back({c, 0.35});
  // The entry street from the west (x < -6), walls at y = -6 and y = 6 with pillars.
  w.segments.push_back({{-70, -6}, {-6, -6}});
  w.segments.push_back({{-70, 6}, {-6, 6}});
  for (double x = -64; x < -8; x += 9) {
    w.circles.push_back({{x, -4.5}, 0.4});
    w.circles.push_back({{x + 4.5, 4.4}, 0.4});
    w.add_box(x + 2, -6.8, x + 3.5, -6.0);
  }
  return w;
}

/// Poses every `step_m` along a polyline, heading along the path; corners turn in place.
inline std::vector<Pose2> polyline_path(const std::vector<Eigen::Vector2d>& corners, double step_m) {
  std::vector<Pose2> out;
  for (std::size_t k = 0; k + 1 < corners.size(); ++k) {
    const Eigen::Vector2d a = corners[k], b = corners[k + 1];
    const double len = (b - a).norm();
    const double h = std::atan2(b.y() - a.y(), b.x() - a.x());
    const int n = static_cast<int>(std::floor(len / step_m));
    for (int i = 0; i < n; ++i) {
      const Eigen::Vector2d p = a + (b - a) * (i * step_m / len);
      out.emplace_back(p.x(), p.y(), h);
    }
  }
  const Eigen::Vector2d e = corners.back(), d = corners[corners.size() - 2];
  out.emplace_back(e.x(), e.y(), std::atan2(e.y() - d.y(), e.x() - d.x()));
  return out;
}

/// The loop, counter-clockwise from the south-west corner, `laps` times.
inline std::vector<Eigen::Vector2d> loop_corners(double inset_m = 0.0, int laps = 1) {
  std::vector<Eigen::Vector2d> c = {{0.0 + inset_m, 0.0 + inset_m}};
  for (int l = 0; l < laps; ++l)
    for (const Eigen::Vector2d& p : {Eigen::Vector2d(40 - inset_m, inset_m), Eigen::Vector2d(40 - inset_m, 20 - inset_m),
                                     Eigen::Vector2d(inset_m, 20 - inset_m), Eigen::Vector2d(inset_m, inset_m)})
      c.push_back(p);
  return c;
}

inline LaserScan scan_at(const World& w, const Pose2& pose, double t, unsigned seed, double noise_m = 0.01,
                         double max_range_m = 80.0) {
  LaserSpec spec;
  spec.range_noise_m = noise_m;
  spec.max_range_m = max_range_m;
  LaserScan s = testing::make_scan(w, pose, spec, seed);
  s.timestamp_s = t;
  return s;
}

/// A map with one frame per pose (exact poses, preprocessed exact scans), georeferenced.
inline Map make_map(const World& w, const std::vector<Pose2>& poses, double max_range_m = 80.0) {
  Map m;
  m.georeferenced = true;
  m.origin = {31.2005, 121.4310, 14.0};
  for (std::size_t k = 0; k < poses.size(); ++k) {
    MapFrame f;
    f.id = static_cast<std::uint32_t>(k);
    f.timestamp_s = static_cast<double>(k);
    f.pose = poses[k];
    f.covariance = Eigen::Matrix3d::Zero();
    f.scan = scan::preprocess(scan_at(w, poses[k], 0.0, 1000 + static_cast<unsigned>(k), 0.0, max_range_m),
                              SensorMounting{},
                              scan::PreprocessConfig{})
                 .points;
    m.frames.push_back(std::move(f));
  }
  return m;
}

struct SimDrive {
  std::vector<Pose2> truth;
  std::vector<Pose2> odometry;  ///< odometry frame, from 0 0 0
  std::vector<LaserScan> scans;
};

/// Scans along `truth` every 0.2 s with odometry that has a 2 % scale error, a turn
/// bias and seeded noise.
inline SimDrive make_drive(const World& w, const std::vector<Pose2>& truth, unsigned seed, double max_range_m = 80.0) {
  SimDrive d;
  d.truth = truth;
  std::mt19937 rng(seed);
  std::normal_distribution<double> n01(0.0, 1.0);
  Pose2 odo;
  for (std::size_t k = 0; k < truth.size(); ++k) {
    if (k > 0) {
      const Pose2 rel = truth[k - 1].between(truth[k]);
      const double ds = std::hypot(rel.x, rel.y);
      const Pose2 noisy(rel.x * 1.02 + 0.005 * n01(rng), rel.y * 1.02 + 0.005 * n01(rng),
                        rel.heading * 1.01 + 0.002 * ds + 0.002 * n01(rng));
      odo = odo.compose(noisy);
    }
    d.odometry.push_back(odo);
    d.scans.push_back(scan_at(w, truth[k], 0.2 * static_cast<double>(k + 1), seed * 7919u + static_cast<unsigned>(k),
                              0.01, max_range_m));
  }
  return d;
}

/// A road tunnel: a street with pillars and parked boxes (x from -40 to 0), 120 m
/// between two smooth walls 10 m apart (x from 0 to 120), a street again (to 160). With
/// a laser of 20 m, scans from x = 20 to 100 see only the walls: the position along x is
/// unconstrained there, across it and the heading are not.
inline World tunnel_world() {
  World w;
  w.segments.push_back({{-40, -6}, {0, -6}});
  w.segments.push_back({{-40, 6}, {0, 6}});
  w.segments.push_back({{0, -5}, {120, -5}});
  w.segments.push_back({{0, 5}, {120, 5}});
  w.segments.push_back({{120, -6}, {160, -6}});
  w.segments.push_back({{120, 6}, {160, 6}});
  for (const double x0 : {-40.0, 120.0}) {
    for (double x = x0 + 3; x < x0 + 40; x += 7) {
      w.circles.push_back({{x, -4.0}, 0.35});
      w.circles.push_back({{x + 3.5, 4.2}, 0.35});
      w.add_box(x + 1.5, -6.0, x + 2.7, -5.2);
    }
  }
  return w;
}

inline Eigen::Matrix3d start_covariance(double sigma_m, double sigma_rad) {
  return Eigen::Vector3d(sigma_m * sigma_m, sigma_m * sigma_m, sigma_rad * sigma_rad).asDiagonal();
}

}  // namespace umbra::loctest
