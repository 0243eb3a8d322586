#include <gtest/gtest.h>

#include <algorithm>
#include <random>

#include "registration/kdtree2d.hpp"

namespace umbra::registration {
namespace {

TEST(KdTree2D, NearestMatchesBruteForce) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(-30, 30);
  for (int n : {1, 2, 7, 8, 9, 100, 1000}) {
    std::vector<Eigen::Vector2d> pts(static_cast<std::size_t>(n));
    for (auto& p : pts) p = {u(rng), u(rng)};
    if (n > 10) pts[3] = pts[4];  // duplicates are fine
    const KdTree2D tree(pts);
    for (int q = 0; q < 500; ++q) {
      const Eigen::Vector2d x(u(rng), u(rng));
      const double radius = q % 3 == 0 ? 2.0 : 1e9;
      double best = radius * radius;
      int best_i = -1;
      for (int i = 0; i < n; ++i) {
        const double d2 = (pts[static_cast<std::size_t>(i)] - x).squaredNorm();
        if (d2 < best) best = d2, best_i = i;
      }
      double d2 = -1;
      const int got = tree.nearest(x, radius, &d2);
      if (best_i < 0) {
        EXPECT_EQ(got, -1);
      } else {
        ASSERT_GE(got, 0);
        EXPECT_NEAR(d2, best, 1e-12);
        EXPECT_NEAR((pts[static_cast<std::size_t>(got)] - x).squaredNorm(), best, 1e-12);
      }
    }
  }
}

TEST(KdTree2D, RadiusMatchesBruteForce) {
  std::mt19937 rng(9);
  std::uniform_real_distribution<double> u(-10, 10);
  std::vector<Eigen::Vector2d> pts(400);
  for (auto& p : pts) p = {u(rng), u(rng)};
  const KdTree2D tree(pts);
  for (int q = 0; q < 100; ++q) {
    const Eigen::Vector2d x(u(rng), u(rng));
    std::vector<int> got;
    tree.radius(x, 1.5, &got);
    std::vector<int> want;
    for (int i = 0; i < 400; ++i)
      if ((pts[static_cast<std::size_t>(i)] - x).norm() <= 1.5) want.push_back(i);
    std::sort(got.begin(), got.end());
    EXPECT_EQ(got, want);
  }
}

TEST(KdTree2D, EmptyTreeFindsNothing) {
  const KdTree2D tree;
  EXPECT_EQ(tree.nearest({0, 0}, 10.0), -1);
  std::vector<int> out;
  tree.radius({0, 0}, 10.0, &out);
  EXPECT_TRUE(out.empty());
}

}  // namespace
}  // namespace umbra::registration
