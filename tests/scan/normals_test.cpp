#include <gtest/gtest.h>

#include <random>

#include "scan/normals.hpp"

namespace umbra::scan {
namespace {

TEST(Normals, LineFitOfExactLine) {
  std::vector<Eigen::Vector2d> pts;
  for (int k = 0; k < 7; ++k) pts.emplace_back(0.1 * k, 2.0 + 0.05 * k);  // slope 0.5
  const PointNormal n = fit_line_normal(pts);
  ASSERT_TRUE(n.valid);
  EXPECT_NEAR(std::abs(n.normal.dot(Eigen::Vector2d(2, 1).normalized())), 0.0, 1e-12);
  EXPECT_NEAR(n.normal.norm(), 1.0, 1e-12);
  EXPECT_NEAR(n.fit_error_m, 0.0, 1e-9);
}

TEST(Normals, FitErrorIsTheRmsDistanceToTheLine) {
  // Points 1 cm above and below y = 0 in a pattern uncorrelated with x (+ - - + + - - +):
  // the best line is y = 0 and the RMS distance to it exactly 0.01.
  std::vector<Eigen::Vector2d> pts;
  const int sign[8] = {1, -1, -1, 1, 1, -1, -1, 1};
  for (int k = 0; k < 8; ++k) pts.emplace_back(0.1 * k, 0.01 * sign[k]);
  const PointNormal n = fit_line_normal(pts);
  ASSERT_TRUE(n.valid);
  EXPECT_NEAR(std::abs(n.normal.y()), 1.0, 1e-3);
  EXPECT_NEAR(n.fit_error_m, 0.01, 1e-9);
}

TEST(Normals, DegenerateInputsAreInvalid) {
  EXPECT_FALSE(fit_line_normal({}).valid);
  EXPECT_FALSE(fit_line_normal({{1.0, 1.0}}).valid);
  EXPECT_FALSE(fit_line_normal({{1.0, 1.0}, {1.0, 1.0}, {1.0, 1.0}}).valid);
}

TEST(Normals, OrientedTowardsTheSensorAndCornersHaveLargeFitError) {
  // A wall y = 3 from x = -2 to 2, then the corner going down x = 2 (y 3 -> 1).
  ProjectedScan s;
  for (int k = 0; k <= 40; ++k) s.points.emplace_back(-2.0 + 0.1 * k, 3.0);
  for (int k = 1; k <= 20; ++k) s.points.emplace_back(2.0, 3.0 - 0.1 * k);
  for (std::size_t k = 0; k < s.points.size(); ++k) s.beams.push_back(static_cast<int>(k)), s.ranges_m.push_back(s.points[k].norm());
  const std::vector<Cluster> clusters = {{0, s.points.size()}};
  const auto normals = estimate_normals(s, clusters, NormalConfig{});
  ASSERT_TRUE(normals[10].valid);
  EXPECT_NEAR(normals[10].normal.y(), -1.0, 1e-9);  // faces the sensor at the origin
  EXPECT_NEAR(normals[10].fit_error_m, 0.0, 1e-9);
  ASSERT_TRUE(normals[55].valid);
  EXPECT_NEAR(normals[55].normal.x(), -1.0, 1e-9);
  EXPECT_GT(normals[40].fit_error_m, 0.03);  // the corner point itself
}

}  // namespace
}  // namespace umbra::scan
