// A place's look (localization/place_descriptor.hpp): exact shares of a synthetic scan,
// independence of the heading, and the earth mover's distance over the log-range bins.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "core/angles.hpp"
#include "localization/place_descriptor.hpp"

namespace umbra::localization {
namespace {

// Points at these ranges, spread over bearings (normals pointing back at the laser).
ScanPoints ring_scan(const std::vector<double>& ranges, double heading_rad = 0.0) {
  ScanPoints s;
  for (std::size_t k = 0; k < ranges.size(); ++k) {
    const double a = heading_rad + 0.37 * static_cast<double>(k);
    const Eigen::Vector2d u(std::cos(a), std::sin(a));
    s.points.push_back(ranges[k] * u);
    s.normals.push_back(-u);
  }
  return s;
}

TEST(PlaceDescriptor, CumulativeSharesOfTheRangesInLogSpacedBins) {
  // 16 bins from 0.5 to 80 m, each a factor 80 / 0.5 to the 1/16 (1.373) wide: 0.5 m falls in
  // bin 0, 1 m in bin 2, 4 m in bin 6, 16 m in bin 10, 79 m in bin 15; 0.3 m and 85 m are
  // out of range.
  const PlaceDescriptor d = place_descriptor(ring_scan({0.3, 0.5, 1.0, 4.0, 16.0, 79.0, 85.0}), PlaceDescriptorConfig{});
  const float expected[kPlaceBins] = {0.2f, 0.2f, 0.4f, 0.4f, 0.4f, 0.4f, 0.6f, 0.6f,
                                      0.6f, 0.6f, 0.8f, 0.8f, 0.8f, 0.8f, 0.8f, 1.0f};
  for (int b = 0; b < kPlaceBins; ++b) EXPECT_NEAR(d[static_cast<std::size_t>(b)], expected[b], 1e-6) << b;
}

TEST(PlaceDescriptor, TheSameWhateverTheHeading) {
  const std::vector<double> ranges = {0.8, 1.7, 2.2, 3.9, 6.1, 6.4, 12.5, 30.2, 41.0};
  const PlaceDescriptor a = place_descriptor(ring_scan(ranges), PlaceDescriptorConfig{});
  for (double h : {0.3, 1.9, -2.8}) EXPECT_LT(place_distance(a, place_descriptor(ring_scan(ranges, h), {})), 1e-6) << h;
}

TEST(PlaceDescriptor, TheDistanceIsHowFarTheRangesMovedInBins) {
  const PlaceDescriptorConfig c;
  const PlaceDescriptor near = place_descriptor(ring_scan(std::vector<double>(20, 1.0)), c);  // bin 2
  const PlaceDescriptor far = place_descriptor(ring_scan(std::vector<double>(20, 4.0)), c);   // bin 6
  EXPECT_NEAR(place_distance(near, far), 4.0, 1e-6);
  EXPECT_NEAR(place_distance(far, near), 4.0, 1e-6);
  EXPECT_NEAR(place_distance(near, near), 0.0, 1e-12);
  // Half the points moved: half the distance.
  std::vector<double> half(20, 1.0);
  for (int k = 0; k < 10; ++k) half[static_cast<std::size_t>(k)] = 4.0;
  EXPECT_NEAR(place_distance(near, place_descriptor(ring_scan(half), c)), 2.0, 1e-6);
}

TEST(PlaceDescriptor, AScanWithNothingInRangeHasNoShares) {
  const PlaceDescriptor d = place_descriptor(ring_scan({0.1, 0.2, 90.0}), PlaceDescriptorConfig{});
  for (float v : d) EXPECT_EQ(v, 0.0f);
  EXPECT_NEAR(place_distance(d, place_descriptor(ScanPoints{}, {})), 0.0, 1e-12);
  // No range between the bounds (max below min): no shares, whatever the points.
  PlaceDescriptorConfig inverted;
  inverted.min_range_m = 10.0, inverted.max_range_m = 5.0;
  for (float v : place_descriptor(ring_scan({1.0, 7.0, 20.0}), inverted)) EXPECT_EQ(v, 0.0f);
}

TEST(PlaceDescriptor, FromZeroRangeAPointAtTheLaserIsLeftOut) {
  // min_range_m 0 (the configuration allows it): a point at the laser's origin has no log
  // range (before, its bin was the cast of minus infinity).
  PlaceDescriptorConfig c;
  c.min_range_m = 0.0;
  ScanPoints s = ring_scan({40.0});
  s.points.emplace_back(0.0, 0.0);
  s.normals.emplace_back(1.0, 0.0);
  const PlaceDescriptor d = place_descriptor(s, c);
  EXPECT_NEAR(d[kPlaceBins - 2], 0.0, 1e-6);  // only the 40 m point counts, in the last bin
  EXPECT_NEAR(d[kPlaceBins - 1], 1.0, 1e-6);
}

}  // namespace
}  // namespace umbra::localization
