// Scan adjustment (optimization/scan_adjustment.hpp) on a miniature corridor with an exact
// answer: two long walls and short cross walls, a straight drive, scans ray-cast from the
// true poses; the adjustment starts from the truth bent sideways by 0.3 m.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include "core/angles.hpp"
#include "optimization/scan_adjustment.hpp"

namespace umbra::optimization {
namespace {

struct Segment {
  Eigen::Vector2d a, b;
};

std::vector<Segment> corridor() {
  std::vector<Segment> w = {{{-30, 6}, {130, 6}}, {{-30, -6}, {130, -6}}};
  for (double x = -20; x <= 120; x += 13) {
    w.push_back({{x, 6}, {x, 4.5}});
    w.push_back({{x + 6, -6}, {x + 6, -4.5}});
  }
  return w;
}

// The scan at `pose`: 181 beams over 180 deg to 30 m, range noise `sigma`; normals exact.
ScanPoints scan_at(const Pose2& pose, const std::vector<Segment>& world, double sigma, std::mt19937* rng) {
  std::normal_distribution<double> noise(0.0, sigma);
  ScanPoints s;
  for (int i = 0; i <= 180; ++i) {
    const double bearing = deg_to_rad(-90.0 + i);
    const Eigen::Vector2d d(std::cos(pose.heading + bearing), std::sin(pose.heading + bearing));
    double best = 30.0;
    Eigen::Vector2d normal = Eigen::Vector2d::Zero();
    for (const auto& w : world) {
      const Eigen::Vector2d e = w.b - w.a;
      const double den = d.x() * e.y() - d.y() * e.x();
      if (std::abs(den) < 1e-12) continue;
      const Eigen::Vector2d q = w.a - pose.translation();
      const double t = (q.x() * e.y() - q.y() * e.x()) / den;  // along the ray
      const double u = (q.x() * d.y() - q.y() * d.x()) / den;  // along the wall
      if (t > 0.1 && t < best && u >= 0.0 && u <= 1.0) {
        best = t;
        normal = Eigen::Vector2d(-e.y(), e.x()).normalized();
        if (normal.dot(d) > 0) normal = -normal;
      }
    }
    if (best >= 30.0) continue;
    const double r = best + noise(*rng);
    s.points.push_back(pose.inverse().transform(pose.translation() + r * d));
    s.normals.push_back(pose.inverse().rotate(normal));
  }
  return s;
}

TEST(ScanAdjustment, StraightensABentCorridor) {
  std::mt19937 rng(7);
  const auto world = corridor();
  std::vector<Pose2> truth;
  for (int k = 0; k <= 100; ++k) truth.emplace_back(static_cast<double>(k), 0.0, 0.0);
  std::vector<ScanPoints> scans;
  for (const auto& p : truth) scans.push_back(scan_at(p, world, 0.01, &rng));
  PoseGraph graph;
  for (int k = 0; k <= 100; ++k) {  // the bend: 0.3 m sideways at the middle, headings along it
    const double y = 0.3 * std::sin(M_PI * k / 100.0);
    const double h = std::atan(0.3 * M_PI / 100.0 * std::cos(M_PI * k / 100.0));
    graph.add_node(Pose2(k, y, h));
  }
  for (int k = 1; k <= 100; ++k)  // weak odometry: the truth's steps, 0.2 m and 0.02 rad
    graph.add_relative(k - 1, k, truth[k - 1].between(truth[k]),
                       Eigen::Vector3d(0.04, 0.04, 4e-4).asDiagonal().toDenseMatrix());
  for (int k : {0, 3, 6, 9, 91, 94, 97, 100})  // GPS at both ends
    graph.add_position(k, Eigen::Vector2d::Zero(), truth[static_cast<std::size_t>(k)].translation(),
                       Eigen::Matrix2d::Identity() * 4e-4);
  std::vector<const ScanPoints*> ptrs;
  for (const auto& s : scans) ptrs.push_back(&s);
  ScanAdjustmentConfig config;
  config.point_sigma_m = 0.01;
  config.max_rounds = 30;
  const ScanAdjustmentResult r = adjust_scans(graph, ptrs, std::vector<bool>(truth.size(), false), config);
  ASSERT_TRUE(r.ok) << r.message;
  double worst = 0.0, worst_h = 0.0;
  for (std::size_t k = 0; k < truth.size(); ++k) {
    worst = std::max(worst, translation_distance(r.poses[k], truth[k]));
    worst_h = std::max(worst_h, heading_distance(r.poses[k], truth[k]));
  }
  EXPECT_LT(worst, 0.04) << "rounds " << r.rounds << " cells " << r.cells << " rms " << r.rms_first_m << " -> " << r.rms_last_m;
  EXPECT_LT(worst_h, 0.002);
  EXPECT_GT(r.cells, 100);
}

}  // namespace
}  // namespace umbra::optimization
