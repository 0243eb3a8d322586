#pragma once
// Tiny analytic worlds for unit tests: line segments and circles, exact ray casting,
// scans with optional seeded noise. Independent of the simulator on purpose, so scan
// and registration tests have their own exact reference.
#include <cmath>
#include <limits>
#include <random>
#include <vector>

#include "core/angles.hpp"
#include "core/pose2.hpp"
#include "core/sensor_data.hpp"

namespace umbra::testing {

struct Segment {
  Eigen::Vector2d a, b;
};
struct Circle {
  Eigen::Vector2d c;
  double r;
};

struct World {
  std::vector<Segment> segments;
  std::vector<Circle> circles;

  void add_polygon(const std::vector<Eigen::Vector2d>& pts, bool closed = true) {
    for (std::size_t k = 0; k + 1 < pts.size(); ++k) segments.push_back({pts[k], pts[k + 1]});
    if (closed && pts.size() > 2) segments.push_back({pts.back(), pts.front()});
  }
  void add_box(double x0, double y0, double x1, double y1) {
    add_polygon({{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}});
  }

  /// Distance along the ray o + t d (|d| = 1) to the first hit, or +inf.
  double cast(const Eigen::Vector2d& o, const Eigen::Vector2d& d) const {
    double best = std::numeric_limits<double>::infinity();
    for (const auto& s : segments) {
      const Eigen::Vector2d e = s.b - s.a;
      const double den = d.x() * e.y() - d.y() * e.x();
      if (std::abs(den) < 1e-12) continue;
      const Eigen::Vector2d w = s.a - o;
      const double t = (w.x() * e.y() - w.y() * e.x()) / den;
      const double u = (w.x() * d.y() - w.y() * d.x()) / den;
      if (t > 1e-9 && u >= 0.0 && u <= 1.0) best = std::min(best, t);
    }
    for (const auto& c : circles) {
      const Eigen::Vector2d w = o - c.c;
      const double b = w.dot(d), cc = w.squaredNorm() - c.r * c.r;
      const double disc = b * b - cc;
      if (disc < 0) continue;
      const double t = -b - std::sqrt(disc);
      if (t > 1e-9) best = std::min(best, t);
    }
    return best;
  }
};

struct LaserSpec {
  int beams = 361;
  double fov_deg = 180.0;
  double max_range_m = 80.0;
  double range_noise_m = 0.0;
  /// The ray is cast this far (one sigma) off its nominal bearing, which the scan reports,
  /// like the simulator's laser (sim/laser_model.cpp); its own seeded stream.
  double bearing_noise_rad = 0.0;
};

/// A scan from robot pose `pose` (laser at the robot origin), optional seeded noise.
inline LaserScan make_scan(const World& w, const Pose2& pose, const LaserSpec& spec = {}, unsigned seed = 0) {
  LaserScan s;
  s.angle_min_rad = -deg_to_rad(spec.fov_deg) / 2;
  s.angle_increment_rad = deg_to_rad(spec.fov_deg) / (spec.beams - 1);
  s.max_range_m = spec.max_range_m;
  std::mt19937 rng(seed);
  std::normal_distribution<double> noise(0.0, spec.range_noise_m > 0 ? spec.range_noise_m : 1.0);
  std::mt19937 bearing_rng(seed + 7919u);
  std::normal_distribution<double> bearing(0.0, spec.bearing_noise_rad > 0 ? spec.bearing_noise_rad : 1.0);
  for (int i = 0; i < spec.beams; ++i) {
    const double a = pose.heading + s.angle_min_rad + i * s.angle_increment_rad +
                     (spec.bearing_noise_rad > 0 ? bearing(bearing_rng) : 0.0);
    double r = w.cast(pose.translation(), {std::cos(a), std::sin(a)});
    if (!(r < spec.max_range_m)) r = spec.max_range_m + 1.0;
    else if (spec.range_noise_m > 0) r += noise(rng);
    s.ranges_m.push_back(static_cast<float>(r));
  }
  return s;
}

/// An irregular room with a few pillars: every direction is constrained.
inline World room_world() {
  World w;
  w.add_polygon({{-6, -4}, {9, -4}, {9, 1}, {11, 1}, {11, 6}, {2, 7}, {-6, 5}});
  w.add_box(3, -1.5, 4, -0.5);
  w.circles.push_back({{-2.0, 2.5}, 0.4});
  w.circles.push_back({{6.0, 4.0}, 0.3});
  return w;
}

/// Two long parallel walls: motion along x is unconstrained.
inline World corridor_world() {
  World w;
  w.segments.push_back({{-200, -2}, {200, -2}});
  w.segments.push_back({{-200, 2}, {200, 2}});
  return w;
}

/// A city block: outer walls, the block a drive goes around, and structure along the
/// street so that no stretch is a featureless corridor.
inline World city_block_world() {
  World w;
  w.add_box(-20, -20, 100, 70);  // outer walls
  w.add_box(20, 20, 60, 30);     // the block the drive goes around
  for (int k = 0; k < 9; ++k) {
    const double x = -10 + 12.0 * k;
    w.add_box(x, -20, x + 3, -17 + (k % 3));
    w.add_box(x + 5, 67 - (k % 2), x + 7, 70);
  }
  for (int k = 0; k < 5; ++k) w.circles.push_back({{25.0 + 7.0 * k, 15.0}, 0.4});
  for (int k = 0; k < 4; ++k) w.add_box(-20, 5.0 + 12.0 * k, -17.5, 8.0 + 12.0 * k);
  for (int k = 0; k < 4; ++k) w.add_box(97, 2.0 + 13.0 * k, 100, 5.0 + 11.0 * k);
  return w;
}

/// Twice around the rectangle (10,10)-(70,10)-(70,40)-(10,40) of city_block_world(), a
/// pose every 1 m, turning on the spot in 30 degree steps at the corners.
inline std::vector<Pose2> two_laps_around_the_block() {
  const std::vector<Eigen::Vector2d> corners = {{10, 10}, {70, 10}, {70, 40}, {10, 40}};
  std::vector<Pose2> out;
  double heading = 0.0;
  for (int lap = 0; lap < 2; ++lap)
    for (std::size_t c = 0; c < 4; ++c) {
      const Eigen::Vector2d a = corners[c], b = corners[(c + 1) % 4];
      const int steps = static_cast<int>((b - a).norm());
      for (int s = 0; s < steps; ++s) {
        const Eigen::Vector2d p = a + (b - a) * s / steps;
        out.emplace_back(p.x(), p.y(), heading);
      }
      for (int t = 0; t < 3; ++t) out.emplace_back(b.x(), b.y(), heading = wrap_angle(heading + kPi / 6));
    }
  return out;
}

}  // namespace umbra::testing
