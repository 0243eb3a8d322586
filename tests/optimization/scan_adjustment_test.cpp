// Scan adjustment (optimization/scan_adjustment.hpp) on a miniature corridor with an exact
// answer: two long walls and short cross walls, a straight drive, scans ray-cast from the
// true poses; the adjustment starts from the truth bent sideways by 0.3 m.
#include <gtest/gtest.h>

#include <cmath>
#include <initializer_list>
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

// The scan at `pose`: 181 beams over 180 deg to max_range_m, range noise `sigma`; normals exact.
ScanPoints scan_at(const Pose2& pose, const std::vector<Segment>& world, double sigma, std::mt19937* rng,
                   double max_range_m = 30.0) {
  std::normal_distribution<double> noise(0.0, sigma);
  ScanPoints s;
  for (int i = 0; i <= 180; ++i) {
    const double bearing = deg_to_rad(-90.0 + i);
    const Eigen::Vector2d d(std::cos(pose.heading + bearing), std::sin(pose.heading + bearing));
    double best = max_range_m;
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
    if (best >= max_range_m) continue;
    const double r = best + noise(*rng);
    s.points.push_back(pose.inverse().transform(pose.translation() + r * d));
    s.normals.push_back(pose.inverse().rotate(normal));
  }
  return s;
}

// The first design's settings: fixed 1 m cells, each point's variance along its own normal,
// at most 60 frames per cell, the points to cells afresh every 5 rounds (6 times).
ScanAdjustmentConfig fixed_cells_config() {
  ScanAdjustmentConfig config;
  config.max_cell_size_m = 0.0;
  config.variance_from_line = false;
  config.max_frames_per_cell = 60;
  config.max_rounds = 5;
  config.associations = 6;
  return config;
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
  ScanAdjustmentConfig config = fixed_cells_config();
  config.point_sigma_m = 0.01;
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

// A long, featureless corridor (two 260 m walls, a stub every 40 m so that the path's
// length is held) seen to 60 m; the drive starts from the truth bent sideways by a slow arc
// (0.25 m at the middle over 200 m: 1 m of wall bends by 0.1 um, so 1 m cells cannot see
// it; a scan's 60 m of wall by 2 cm). GPS only at both ends.
struct LongCorridor {
  std::vector<Pose2> truth;
  std::vector<ScanPoints> near;                     // the points within near_m, with normals
  std::vector<std::vector<Eigen::Vector2d>> returns;  // every return
  PoseGraph graph;
};

LongCorridor long_corridor(double near_m) {
  std::mt19937 rng(11);
  std::vector<Segment> world = {{{-30, 6}, {230, 6}}, {{-30, -6}, {230, -6}}};
  for (double x = 0; x <= 200; x += 40) world.push_back({{x, 6}, {x, 5}}), world.push_back({{x + 20, -6}, {x + 20, -5}});
  LongCorridor c;
  const int n = 100;
  for (int k = 0; k <= n; ++k) c.truth.emplace_back(2.0 * k, 0.0, 0.0);
  for (const auto& p : c.truth) {
    ScanPoints all = scan_at(p, world, 0.01, &rng, 60.0);
    ScanPoints near;
    for (std::size_t i = 0; i < all.size(); ++i)
      if (all.points[i].norm() < near_m) near.points.push_back(all.points[i]), near.normals.push_back(all.normals[i]);
    c.near.push_back(near);
    c.returns.push_back(all.points);
  }
  for (int k = 0; k <= n; ++k) {
    const double s = static_cast<double>(k) / n;
    c.graph.add_node(Pose2(2.0 * k, 0.25 * std::sin(M_PI * s), std::atan(0.25 * M_PI / 200.0 * std::cos(M_PI * s))));
  }
  for (int k = 1; k <= n; ++k)  // weak odometry: the truth's steps, 0.2 m and 0.02 rad
    c.graph.add_relative(k - 1, k, c.truth[static_cast<std::size_t>(k - 1)].between(c.truth[static_cast<std::size_t>(k)]),
                         Eigen::Vector3d(0.04, 0.04, 4e-4).asDiagonal().toDenseMatrix());
  for (int k : {0, 2, 4, 96, 98, 100})
    c.graph.add_position(k, Eigen::Vector2d::Zero(), c.truth[static_cast<std::size_t>(k)].translation(),
                         Eigen::Matrix2d::Identity() * 4e-4);
  return c;
}

struct Errors {
  double worst_m = 0.0, mean_m = 0.0;
};

Errors adjust(const LongCorridor& c, const ScanAdjustmentConfig& config, bool with_returns, ScanAdjustmentResult* out) {
  std::vector<const ScanPoints*> ptrs;
  std::vector<const std::vector<Eigen::Vector2d>*> returns;
  for (std::size_t k = 0; k < c.near.size(); ++k) ptrs.push_back(&c.near[k]), returns.push_back(&c.returns[k]);
  *out = adjust_scans(c.graph, ptrs, std::vector<bool>(c.truth.size(), false), config, {},
                      with_returns ? returns : std::vector<const std::vector<Eigen::Vector2d>*>{});
  Errors e;
  for (std::size_t k = 0; k < c.truth.size(); ++k) {
    const double d = translation_distance(out->poses[k], c.truth[k]);
    e.worst_m = std::max(e.worst_m, d), e.mean_m += d / static_cast<double>(c.truth.size());
  }
  return e;
}

ScanAdjustmentConfig corridor_config() {
  ScanAdjustmentConfig config = fixed_cells_config();
  config.point_sigma_m = 0.01;
  config.max_frames_per_cell = 0;
  return config;
}

// Measured (seeded): 1 m cells 0.032 m worst / 0.014 m mean, lines of up to 32 m 0.020 / 0.007 m.
TEST(ScanAdjustment, LongLinesStraightenWhatOneMetreCellsCannotSee) {
  const LongCorridor c = long_corridor(60.0);
  ScanAdjustmentResult fixed_cells, long_lines;
  ScanAdjustmentConfig config = corridor_config();
  const Errors fixed_error = adjust(c, config, false, &fixed_cells);
  config.max_cell_size_m = 32.0;
  const Errors long_error = adjust(c, config, false, &long_lines);
  ASSERT_TRUE(fixed_cells.ok) << fixed_cells.message;
  ASSERT_TRUE(long_lines.ok) << long_lines.message;
  EXPECT_GT(long_lines.mean_line_length_m, 8.0 * fixed_cells.mean_line_length_m);
  EXPECT_LT(long_error.mean_m, 0.6 * fixed_error.mean_m) << "1 m cells " << fixed_error.mean_m << " m, long lines " << long_error.mean_m;
  EXPECT_LT(long_error.worst_m, 0.75 * fixed_error.worst_m) << "1 m cells " << fixed_error.worst_m << " m, long lines " << long_error.worst_m;
  EXPECT_LT(long_error.worst_m, 0.03);
}

// Measured (seeded): the points within 15 m 0.026 m worst / 0.010 m mean, every return 0.013 / 0.005 m.
TEST(ScanAdjustment, FarReturnsJoinTheLinesOfTheNearPoints) {
  const LongCorridor c = long_corridor(15.0);  // the preprocessing kept only what lies within 15 m
  ScanAdjustmentConfig config = corridor_config();
  config.max_cell_size_m = 32.0;
  ScanAdjustmentResult near_only, all_returns;
  const Errors near_error = adjust(c, config, false, &near_only);
  config.use_returns = true;
  const Errors returns_error = adjust(c, config, true, &all_returns);
  ASSERT_TRUE(all_returns.ok) << all_returns.message;
  long near_points = 0, returns = 0;
  for (std::size_t k = 0; k < c.near.size(); ++k) near_points += static_cast<long>(c.near[k].size()), returns += static_cast<long>(c.returns[k].size());
  EXPECT_GT(all_returns.returns_used, near_points + (returns - near_points) * 3 / 4) << near_points << " near points of " << returns;
  EXPECT_LT(returns_error.mean_m, 0.7 * near_error.mean_m) << "near points " << near_error.mean_m << " m, all returns " << returns_error.mean_m;
  EXPECT_LT(returns_error.worst_m, 0.7 * near_error.worst_m) << "near points " << near_error.worst_m << " m, all returns " << returns_error.worst_m;
  EXPECT_LT(returns_error.worst_m, 0.02);
}

// The default: long lines, the points to cells twice (at the poses given, then at the
// adjusted ones), each association's fixed cells descended to convergence. Its result is
// then the same however many rounds are allowed: nothing keeps moving the poses (the old
// re-association every few rounds drifted on the acapulco drive with every round).
TEST(ScanAdjustment, TheDefaultConvergesOnTwoAssociationsWhateverTheRoundLimit) {
  const LongCorridor c = long_corridor(60.0);
  ScanAdjustmentConfig config;
  config.point_sigma_m = 0.01;
  ScanAdjustmentResult limited, generous;
  const Errors e = adjust(c, config, false, &limited);
  config.max_rounds = 60;
  adjust(c, config, false, &generous);
  ASSERT_TRUE(limited.ok && generous.ok) << limited.message << generous.message;
  EXPECT_EQ(limited.associations, 2);
  EXPECT_TRUE(limited.converged) << limited.rounds << " rounds";
  EXPECT_LE(limited.rounds, 2 * ScanAdjustmentConfig{}.max_rounds);
  double moved = 0.0;
  for (std::size_t k = 0; k < c.truth.size(); ++k)
    moved = std::max(moved, translation_distance(limited.poses[k], generous.poses[k]));
  EXPECT_LT(moved, 1e-3);
  EXPECT_LT(e.worst_m, 0.03);
}

// Measured (seeded): one line through both frontages 0.057 m worst, split by their trend 0.0000 m.
// Two buildings' frontages on one side of a street, parallel, 0.2 m apart and 36 m apart
// along it, inside one 64 m cell, and a long wall on the other side; noise-free scans, the
// adjustment started at the truth. One line through both frontages passes the RMS and mean
// tests (its points' sigmas are wide) but tilts by 0.3 deg through each, so the truth is no
// minimum of its cost and the poses leave it; a cost whose lines are each one wall keeps
// them there.
struct Frontages {
  std::vector<Pose2> truth;
  std::vector<ScanPoints> scans;
  PoseGraph graph;
};

// The graph of `f`'s truth: exact odometry links (sigmas 0.2 m, 0.02 rad) and a fix (0.02 m)
// at each frame of `fixes`.
void chain_the_truth(Frontages* f, std::initializer_list<int> fixes) {
  for (const auto& p : f->truth) f->graph.add_node(p);
  for (std::size_t k = 1; k < f->truth.size(); ++k)
    f->graph.add_relative(static_cast<int>(k - 1), static_cast<int>(k), f->truth[k - 1].between(f->truth[k]),
                          Eigen::Vector3d(0.04, 0.04, 4e-4).asDiagonal().toDenseMatrix());
  for (int k : fixes)
    f->graph.add_position(k, Eigen::Vector2d::Zero(), f->truth[static_cast<std::size_t>(k)].translation(),
                          Eigen::Matrix2d::Identity() * 4e-4);
}

Frontages frontages() {
  std::mt19937 rng(5);
  const std::vector<Segment> world = {{{1, 8.0}, {13, 8.0}},  {{1, 8.0}, {1, 12}},     {{13, 8.0}, {13, 12}},
                                      {{49, 8.2}, {61, 8.2}}, {{49, 8.2}, {49, 12}},   {{61, 8.2}, {61, 12}},
                                      {{-10, -8}, {75, -8}},  {{20, -8}, {20, -6.5}}, {{40, -8}, {40, -6.5}}};
  Frontages f;
  for (int k = 0; k <= 60; ++k) f.truth.emplace_back(k, 0.0, 0.0);
  for (const auto& p : f.truth) f.scans.push_back(scan_at(p, world, 0.0, &rng, 60.0));
  chain_the_truth(&f, {0, 2, 4, 56, 58, 60});
  return f;
}

double worst_from_truth(const Frontages& f, const ScanAdjustmentConfig& config, ScanAdjustmentResult* r) {
  std::vector<const ScanPoints*> ptrs;
  for (const auto& s : f.scans) ptrs.push_back(&s);
  *r = adjust_scans(f.graph, ptrs, std::vector<bool>(f.truth.size(), false), config);
  double worst = 0.0;
  for (std::size_t k = 0; k < f.truth.size(); ++k) worst = std::max(worst, translation_distance(r->poses[k], f.truth[k]));
  return worst;
}

TEST(ScanAdjustment, ALineTiltedThroughTwoFrontagesIsSplitAndTheTruthStays) {
  const Frontages f = frontages();
  ScanAdjustmentConfig config;
  config.point_sigma_m = 0.05;
  config.split_trend = false;
  ScanAdjustmentResult merged, split;
  const double merged_error = worst_from_truth(f, config, &merged);
  config.split_trend = true;
  const double split_error = worst_from_truth(f, config, &split);
  ASSERT_TRUE(merged.ok && split.ok) << merged.message << split.message;
  EXPECT_LT(split_error, 0.002);
  EXPECT_GT(merged_error, 5.0 * split_error);
}

// The same street, its frontages parted at the gap between them instead (along_gap_m): 0.0000 m.
TEST(ScanAdjustment, FrontagesPartAtTheGapBetweenThem) {
  const Frontages f = frontages();
  ScanAdjustmentConfig config;
  config.point_sigma_m = 0.05;
  config.split_trend = false;
  config.along_gap_m = 2.0;
  ScanAdjustmentResult r;
  const double error = worst_from_truth(f, config, &r);
  ASSERT_TRUE(r.ok) << r.message;
  EXPECT_LT(error, 0.002);
}

// One wall along the drive, its normal on a normal bin's edge (the x axis' normal, 90 deg,
// with 8 bins from 0 deg) and the points' normals 3 deg noisy: the default bins split its
// points between two bins, two half-lines; staggered bins keep them in one line.
TEST(ScanAdjustment, AWallOnABinEdgeStaysOneLineWithStaggeredBins) {
  std::mt19937 rng(11);
  std::normal_distribution<double> turn(0.0, deg_to_rad(3.0));
  const std::vector<Segment> world = {{{1, 8.0}, {50, 8.0}}};
  Frontages f;
  for (int k = 0; k <= 40; ++k) f.truth.emplace_back(5.0 + k, 0.0, 0.0);
  for (const auto& p : f.truth) {
    ScanPoints s = scan_at(p, world, 0.0, &rng, 60.0);
    for (auto& n : s.normals) n = Pose2(0.0, 0.0, turn(rng)).rotate(n);
    f.scans.push_back(std::move(s));
  }
  chain_the_truth(&f, {0, 40});
  ScanAdjustmentConfig config;
  config.point_sigma_m = 0.02;
  ScanAdjustmentResult split, staggered;
  const double split_error = worst_from_truth(f, config, &split);
  config.staggered_bins = true;
  const double staggered_error = worst_from_truth(f, config, &staggered);
  ASSERT_TRUE(split.ok && staggered.ok) << split.message << staggered.message;
  EXPECT_GE(split.cells, 2) << split.cells;
  EXPECT_EQ(staggered.cells, 1) << staggered.cells;
  EXPECT_LT(staggered_error, 0.002);
  EXPECT_LT(split_error, 0.002);  // noise-free points: both stay at the truth; the split costs information only
}

}  // namespace
}  // namespace umbra::optimization
