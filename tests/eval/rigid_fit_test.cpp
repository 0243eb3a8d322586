#include <gtest/gtest.h>

#include <random>

#include "eval/rigid_fit.hpp"

namespace umbra::eval {
namespace {

std::vector<Eigen::Vector2d> random_points(std::mt19937& rng, int n, double spread) {
  std::uniform_real_distribution<double> u(-spread, spread);
  std::vector<Eigen::Vector2d> p;
  for (int k = 0; k < n; ++k) p.emplace_back(u(rng), u(rng));
  return p;
}

std::vector<Eigen::Vector2d> transformed(const std::vector<Eigen::Vector2d>& p, const Pose2& t) {
  std::vector<Eigen::Vector2d> out;
  for (const auto& v : p) out.push_back(t.transform(v));
  return out;
}

TEST(RigidFit, RecoversAnExactTransform) {
  std::mt19937 rng(7);
  for (const double theta : {0.0, 0.7, -2.5, kPi, 3.1}) {
    const Pose2 truth(3.0, -2.0, theta);
    const auto src = random_points(rng, 20, 50.0);
    const auto dst = transformed(src, truth);
    const RigidFitResult r = fit_rigid_2d(src, dst);
    ASSERT_TRUE(r.ok);
    EXPECT_EQ(r.status, RigidFitStatus::kOk);
    EXPECT_EQ(r.count, 20U);
    EXPECT_LT(translation_distance(r.transform, truth), 1e-9) << theta;
    EXPECT_LT(heading_distance(r.transform, truth), 1e-12) << theta;
    EXPECT_LT(r.rms_after_m, 1e-9);
    EXPECT_NEAR(r.rms_before_m, rms_residual(src, dst, Pose2()), 1e-12);
    EXPECT_GT(r.rms_before_m, 1.0);
  }
}

// A map 0.3 % too large, turned and shifted: the similarity fit finds the scale and leaves
// nothing; the rigid fit keeps the scale's share of the error; a rigid copy has scale 1.
TEST(RigidFit, SimilarityFitFindsAUniformScale) {
  std::mt19937 rng(9);
  const auto src = random_points(rng, 40, 100.0);
  const Pose2 truth(5.0, 1.0, 0.4);
  const double scale = 1.003;
  Eigen::Vector2d c = Eigen::Vector2d::Zero();
  for (const auto& p : src) c += p;
  c /= static_cast<double>(src.size());
  std::vector<Eigen::Vector2d> dst;
  for (const auto& p : src) dst.push_back(truth.transform(c + scale * (p - c)));
  const RigidFitResult r = fit_rigid_2d(src, dst);
  ASSERT_TRUE(r.ok);
  EXPECT_NEAR(r.scale, scale, 1e-12);
  EXPECT_LT(r.rms_after_scaled_m, 1e-9);
  EXPECT_GT(r.rms_after_m, 0.05);  // 0.3 % of points up to 140 m from the centroid
  EXPECT_LT(heading_distance(r.transform, truth), 1e-12);
  const RigidFitResult rigid = fit_rigid_2d(src, transformed(src, truth));
  EXPECT_NEAR(rigid.scale, 1.0, 1e-12);
  EXPECT_NEAR(rigid.rms_after_scaled_m, rigid.rms_after_m, 1e-9);
}

TEST(RigidFit, TwoPointsDetermineTheRotation) {
  const RigidFitResult r = fit_rigid_2d({{0, 0}, {1, 0}}, {{5, 5}, {5, 6}});
  ASSERT_TRUE(r.ok);
  EXPECT_NEAR(r.transform.heading, kPi / 2, 1e-12);
  EXPECT_NEAR(r.transform.x, 5.0, 1e-12);
  EXPECT_NEAR(r.transform.y, 5.0, 1e-12);
}

// Cost of the best translation for a given rotation: the brute-force reference.
double cost(const std::vector<Eigen::Vector2d>& s, const std::vector<Eigen::Vector2d>& t, double theta) {
  Eigen::Vector2d cs = Eigen::Vector2d::Zero(), ct = Eigen::Vector2d::Zero();
  for (std::size_t i = 0; i < s.size(); ++i) cs += s[i], ct += t[i];
  cs /= static_cast<double>(s.size()), ct /= static_cast<double>(s.size());
  const Pose2 rot(0, 0, theta);
  const Eigen::Vector2d tr = ct - rot.rotate(cs);
  return rms_residual(s, t, Pose2(tr.x(), tr.y(), theta));
}

TEST(RigidFit, MatchesABruteForceSearchOnNoisyPoints) {
  std::mt19937 rng(11);
  std::normal_distribution<double> noise(0.0, 0.5);
  for (int trial = 0; trial < 5; ++trial) {
    const auto src = random_points(rng, 40, 20.0);
    auto dst = transformed(src, Pose2(1.0 * trial, -4.0, -1.0 + 0.6 * trial));
    for (auto& p : dst) p += Eigen::Vector2d(noise(rng), noise(rng));
    const RigidFitResult r = fit_rigid_2d(src, dst);
    ASSERT_TRUE(r.ok);
    // Coarse grid, then a fine grid around the best: the closed form can only tie or win.
    double best_theta = 0.0, best = HUGE_VAL;
    for (int k = 0; k < 3600; ++k) {
      const double th = -kPi + 2.0 * kPi * k / 3600;
      if (const double c = cost(src, dst, th); c < best) best = c, best_theta = th;
    }
    const double coarse = best_theta;
    for (int k = -1000; k <= 1000; ++k) {
      const double th = coarse + k * 1e-3 * (2.0 * kPi / 3600);  // +-1 coarse step
      if (const double c = cost(src, dst, th); c < best) best = c, best_theta = th;
    }
    EXPECT_LE(r.rms_after_m, best + 1e-12);
    EXPECT_NEAR(angle_diff(r.transform.heading, best_theta), 0.0, 2e-5);
    EXPECT_NEAR(r.rms_after_m, cost(src, dst, r.transform.heading), 1e-12);
  }
}

TEST(RigidFit, DegenerateAndInvalidInputs) {
  RigidFitResult r = fit_rigid_2d({}, {});
  EXPECT_FALSE(r.ok);
  EXPECT_EQ(r.status, RigidFitStatus::kEmpty);

  r = fit_rigid_2d({{0, 0}}, {{1, 1}, {2, 2}});
  EXPECT_FALSE(r.ok);
  EXPECT_EQ(r.status, RigidFitStatus::kSizeMismatch);

  // One point: the translation is known, the rotation is not.
  r = fit_rigid_2d({{1, 2}}, {{4, 6}});
  EXPECT_FALSE(r.ok);
  EXPECT_EQ(r.status, RigidFitStatus::kDegenerate);
  EXPECT_NEAR(r.transform.x, 3.0, 1e-12);
  EXPECT_NEAR(r.transform.y, 4.0, 1e-12);
  EXPECT_NEAR(r.transform.heading, 0.0, 1e-15);
  EXPECT_NEAR(r.rms_before_m, 5.0, 1e-12);
  EXPECT_NEAR(r.rms_after_m, 0.0, 1e-12);

  // All source points coincide: same.
  r = fit_rigid_2d({{1, 1}, {1, 1}, {1, 1}}, {{0, 0}, {2, 0}, {1, 3}});
  EXPECT_EQ(r.status, RigidFitStatus::kDegenerate);
  EXPECT_NEAR(r.transform.x, 0.0, 1e-12);
  EXPECT_NEAR(r.transform.y, 0.0, 1e-12);
}

TEST(RigidFit, FarFromTheOriginStaysExact) {
  std::mt19937 rng(3);
  auto src = random_points(rng, 30, 100.0);
  for (auto& p : src) p += Eigen::Vector2d(5e5, 5.2e6);  // UTM-sized coordinates
  const Pose2 truth(-12.0, 7.0, 0.02);
  const RigidFitResult r = fit_rigid_2d(src, transformed(src, truth));
  ASSERT_TRUE(r.ok);
  EXPECT_LT(r.rms_after_m, 1e-5);
  EXPECT_NEAR(angle_diff(r.transform.heading, 0.02), 0.0, 1e-10);
}

}  // namespace
}  // namespace umbra::eval
