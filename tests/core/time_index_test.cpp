#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include "core/time_index.hpp"

namespace umbra {
namespace {

struct Item {
  int drive;
  double t_s;
};

// The brute force the index replaces: every item of the drive, the first of the nearest.
std::optional<std::size_t> brute_nearest(const std::vector<Item>& items, int drive, double t_s) {
  std::optional<std::size_t> best;
  for (std::size_t k = 0; k < items.size(); ++k)
    if (items[k].drive == drive && (!best || std::abs(items[k].t_s - t_s) < std::abs(items[*best].t_s - t_s)))
      best = k;
  return best;
}

TEST(TimeIndex, FindsWhatASearchOverEveryItemFinds) {
  std::mt19937 rng(7);
  std::uniform_int_distribution<int> drive(0, 2);
  std::uniform_int_distribution<int> tick(0, 400);  // whole ticks: equal times and equal distances happen
  for (int trial = 0; trial < 20; ++trial) {
    std::vector<Item> items(200);
    for (Item& i : items) i = {drive(rng), 0.5 * tick(rng)};
    TimeIndex index;
    for (std::size_t k = items.size(); k-- > 0;) index.add(items[k].drive, items[k].t_s, k);  // any order
    for (int q = 0; q < 300; ++q) {
      const int d = drive(rng) + (q % 50 == 0 ? 5 : 0);  // now and then a drive without items
      const double t = 0.25 * tick(rng) + (q % 7 == 0 ? 300.0 : 0.0);
      EXPECT_EQ(index.nearest(d, t), brute_nearest(items, d, t)) << "drive " << d << " t " << t;
    }
  }
}

TEST(TimeIndex, EqualDistancesGoToTheSmallestIndexAndAnEmptyDriveToNone) {
  TimeIndex index;
  index.add(0, 2.0, 4);
  index.add(0, 1.0, 9);
  index.add(0, 3.0, 1);
  index.add(0, 1.0, 6);
  index.add(1, 2.5, 0);
  EXPECT_EQ(index.nearest(0, 1.5), std::optional<std::size_t>(4));  // 1.0 (6, 9) and 2.0 (4) alike
  EXPECT_EQ(index.nearest(0, 0.0), std::optional<std::size_t>(6));
  EXPECT_EQ(index.nearest(0, 2.5), std::optional<std::size_t>(1));  // 2.0 (4) and 3.0 (1) alike
  EXPECT_EQ(index.nearest(0, 9.0), std::optional<std::size_t>(1));
  EXPECT_EQ(index.nearest(1, -5.0), std::optional<std::size_t>(0));
  EXPECT_FALSE(index.nearest(2, 1.0).has_value());
}

}  // namespace
}  // namespace umbra
