#include <gtest/gtest.h>

#include "registration/correlative_matcher.hpp"
#include "registration/likelihood_grid.hpp"
#include "scan/preprocess.hpp"
#include "support/synthetic_world.hpp"

namespace umbra::registration {
namespace {

ScanPoints points_at(const umbra::testing::World& w, const Pose2& pose, double noise = 0.0, unsigned seed = 1) {
  umbra::testing::LaserSpec spec;
  spec.range_noise_m = noise;
  return scan::preprocess(umbra::testing::make_scan(w, pose, spec, seed), SensorMounting{}, scan::PreprocessConfig{}).points;
}

TEST(LikelihoodGrid, PeaksAtPointsAndPyramidBoundsBlocks) {
  const std::vector<Eigen::Vector2d> pts = {{1.0, 1.0}, {2.0, 0.5}};
  const LikelihoodGrid g(pts, {0.0, 0.0}, {3.0, 2.0}, 0.1, 0.1, 4);
  const Eigen::Vector2i c = g.cell({1.0, 1.0});
  EXPECT_NEAR(g.at(0, c.x(), c.y()), 1.0, 1e-4);
  EXPECT_NEAR(g.at(0, c.x() + 1, c.y()), std::exp(-0.5), 1e-4);  // one cell = one sigma away (tabulated)
  EXPECT_FLOAT_EQ(g.at(0, -1, 0), 0.0f);
  // Every level-l cell is the maximum of the 2^l x 2^l block of level 0 it starts.
  for (int l = 1; l < g.levels(); ++l)
    for (int y = 0; y < g.height(); y += 3)
      for (int x = 0; x < g.width(); x += 3) {
        float m = 0.0f;
        for (int dy = 0; dy < (1 << l); ++dy)
          for (int dx = 0; dx < (1 << l); ++dx) m = std::max(m, g.at(0, x + dx, y + dy));
        EXPECT_FLOAT_EQ(g.at(l, x, y), m) << "level " << l << " at " << x << "," << y;
      }
}

TEST(CorrelativeMatcher, FindsAPoseMetresAwayFromTheGuess) {
  const auto world = umbra::testing::room_world();
  const Pose2 truth(1.0, 0.5, 0.2);  // second scan in the first's frame
  const ScanPoints ref = points_at(world, Pose2(), 0.01, 1);
  const ScanPoints src = points_at(world, truth, 0.01, 2);
  const Pose2 guess = truth * Pose2(-1.7, 1.2, deg_to_rad(6.0));  // 2 m and 6 degrees off
  SearchWindow w;
  w.translation_m = 3.0, w.rotation_rad = deg_to_rad(10.0);
  const CorrelativeResult r = correlative_match(ref, src, guess, w, CorrelativeConfig{});
  ASSERT_TRUE(r.found);
  EXPECT_LT(translation_distance(r.pose, truth), 0.15);
  EXPECT_LT(rad_to_deg(heading_distance(r.pose, truth)), 1.0);
  EXPECT_GT(r.score, 0.7);
  EXPECT_LT(r.guess_score, 0.3);
}

TEST(CorrelativeMatcher, BranchAndBoundEqualsExhaustiveSearch) {
  const auto world = umbra::testing::room_world();
  const Pose2 truth(0.4, -0.3, -0.1);
  const ScanPoints ref = points_at(world, Pose2(), 0.02, 3);
  const ScanPoints src = points_at(world, truth, 0.02, 4);
  SearchWindow w;
  w.translation_m = 0.8, w.rotation_rad = deg_to_rad(3.0);
  CorrelativeConfig fast;
  fast.resolution_m = 0.05;  // a window of many cells, so pruning has something to prune
  CorrelativeConfig flat = fast;
  flat.levels = 1;  // no pyramid: every candidate scored at full resolution
  const CorrelativeResult a = correlative_match(ref, src, truth * Pose2(0.3, 0.2, 0.02), w, fast);
  const CorrelativeResult b = correlative_match(ref, src, truth * Pose2(0.3, 0.2, 0.02), w, flat);
  ASSERT_TRUE(a.found && b.found);
  EXPECT_NEAR(a.score, b.score, 1e-9);
  EXPECT_LT(translation_distance(a.pose, b.pose), 1e-9);
  EXPECT_LT(a.evaluated, b.evaluated / 5);  // and it prunes
}

TEST(CorrelativeMatcher, MaxEvaluationsStopsWithTheBestFoundByThen) {
  const auto world = umbra::testing::room_world();
  const Pose2 truth(1.0, 0.5, 0.2);
  const ScanPoints ref = points_at(world, Pose2(), 0.01, 1);
  const ScanPoints src = points_at(world, truth, 0.01, 2);
  SearchWindow w;
  w.translation_m = 1.5, w.rotation_rad = deg_to_rad(20.0);
  CorrelativeConfig c;
  c.resolution_m = 0.05;  // many cells per block, and a coarse top level:
  c.levels = 7;           // most of the work below it
  c.min_score = 0.3;      // more than the right place scores above it: work for the pruning
  const Pose2 guess = truth * Pose2(-0.8, 0.6, deg_to_rad(8.0));
  const CorrelativeResult full = correlative_match(ref, src, guess, w, c);
  ASSERT_TRUE(full.found);
  EXPECT_TRUE(full.complete);
  ASSERT_LT(translation_distance(full.pose, truth), 0.15);
  // The top level is always scored in full: a cap of one stops right after it, with
  // nothing found.
  c.max_evaluations = 1;
  const CorrelativeResult top = correlative_match(ref, src, guess, w, c);
  EXPECT_FALSE(top.complete);
  EXPECT_FALSE(top.found);
  ASSERT_LT(top.evaluated, full.evaluated / 2);
  // A tenth of the branching: the search stops there, with what it found by then, which
  // is never better than the optimum.
  c.max_evaluations = static_cast<int>(top.evaluated + (full.evaluated - top.evaluated) / 10);
  const CorrelativeResult capped = correlative_match(ref, src, guess, w, c);
  EXPECT_FALSE(capped.complete);
  EXPECT_GE(capped.evaluated, c.max_evaluations);
  EXPECT_LE(capped.evaluated, c.max_evaluations + 4L * c.levels);  // the children of the nodes it stopped in
  if (capped.found) {
    EXPECT_LE(capped.score, full.score + 1e-12);
  }
  // A cap at what the whole search costs changes nothing.
  c.max_evaluations = static_cast<int>(full.evaluated);
  const CorrelativeResult enough = correlative_match(ref, src, guess, w, c);
  ASSERT_TRUE(enough.found);
  EXPECT_EQ(enough.evaluated, full.evaluated);
  EXPECT_LT(translation_distance(enough.pose, full.pose), 1e-12);
  EXPECT_NEAR(enough.score, full.score, 1e-12);
}

// The runner-up (distinct_ratio): a rectangular room with a pillar in each of two
// opposite corners looks the same turned by half a turn about its centre, so the best has
// a distinct runner-up scoring as well, there; a cupboard in one corner makes the best unique.
TEST(CorrelativeMatcher, ARunnerUpAsGoodElsewhereMakesTheBestAmbiguous) {
  umbra::testing::World twin;
  twin.add_box(-5, -3, 5, 3);
  twin.circles.push_back({{-3.5, -1.8}, 0.3});
  twin.circles.push_back({{3.5, 1.8}, 0.3});
  umbra::testing::World single = twin;
  single.add_box(-4.5, 1.2, -2.5, 2.5);  // a cupboard in one corner
  const Pose2 truth(1.0, -0.5, 0.3);
  const Pose2 turned = Pose2(0.0, 0.0, kPi) * truth;  // the same view in the twin room
  SearchWindow w;
  w.translation_m = 3.0, w.rotation_rad = kPi;
  CorrelativeConfig c;
  c.distinct_ratio = 0.9;
  const auto search = [&](const umbra::testing::World& world) {
    ScanPoints ref = points_at(world, Pose2(), 0.0, 1);  // the whole room: forward and back
    const Pose2 back(0.0, 0.0, kPi);
    for (const auto& p : points_at(world, back, 0.0, 3).points) ref.points.push_back(back.transform(p));
    return correlative_match(ref, points_at(world, truth, 0.0, 2), Pose2(), w, c);
  };
  const CorrelativeResult a = search(twin);
  EXPECT_FALSE(a.found);  // reported, but no match
  ASSERT_TRUE(a.ambiguous);
  EXPECT_GE(a.runner_up_score, 0.9 * a.score);
  // The best and the runner-up are the two views, in either order.
  const bool best_true = translation_distance(a.pose, truth) < 0.3;
  EXPECT_LT(translation_distance(best_true ? a.runner_up : a.pose, turned), 0.3);
  EXPECT_LT(translation_distance(best_true ? a.pose : a.runner_up, truth), 0.3);
  const CorrelativeResult b = search(single);
  ASSERT_TRUE(b.found);
  EXPECT_FALSE(b.ambiguous);
  EXPECT_LT(translation_distance(b.pose, truth), 0.3);
  EXPECT_LT(b.runner_up_score, 0.9 * b.score);
  // The whole circle searched about a guess turned half a turn from the truth: the best
  // lies at both ends of the window's rotations, one heading, and is no rival of itself.
  const Pose2 opposite(0.0, 0.0, wrap_angle(truth.heading + kPi - 0.002));
  ScanPoints room = points_at(single, Pose2(), 0.0, 1);
  const Pose2 back(0.0, 0.0, kPi);
  for (const auto& p : points_at(single, back, 0.0, 3).points) room.points.push_back(back.transform(p));
  const CorrelativeResult e = correlative_match(room, points_at(single, truth, 0.0, 2), opposite, w, c);
  ASSERT_TRUE(e.found) << "runner-up " << e.runner_up_score << " of " << e.score;
  EXPECT_FALSE(e.ambiguous);
  EXPECT_LT(translation_distance(e.pose, truth), 0.3);
  c.distinct_ratio = 0.0;  // not searched: never ambiguous
  const CorrelativeResult plain = search(twin);
  EXPECT_TRUE(plain.found);
  EXPECT_FALSE(plain.ambiguous);
  // The twin view is scored on the way to the best: the rival costs no second search
  // (the same evaluations as without the ratio). In the room with the cupboard no leaf
  // of that search is a rival, and the second search over the roots proves it.
  EXPECT_EQ(a.evaluated, plain.evaluated);
  const CorrelativeResult plain_single = search(single);
  EXPECT_GT(b.evaluated, plain_single.evaluated);
  EXPECT_LT(translation_distance(plain_single.pose, b.pose), 1e-9);
}

TEST(CorrelativeMatcher, NoMatchInAnotherPlace) {
  const auto world = umbra::testing::room_world();
  umbra::testing::World other;
  other.add_box(-30, -30, 30, 30);
  other.circles.push_back({{5, 5}, 1.0});
  const ScanPoints ref = points_at(world, Pose2());
  const ScanPoints src = points_at(other, Pose2(2, 3, 0.5));
  const CorrelativeResult r = correlative_match(ref, src, Pose2(), SearchWindow{}, CorrelativeConfig{});
  EXPECT_FALSE(r.found);
  EXPECT_FALSE(correlative_match(ScanPoints(), src, Pose2(), SearchWindow{}, CorrelativeConfig{}).found);
}

}  // namespace
}  // namespace umbra::registration
