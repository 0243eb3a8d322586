#pragma once
// A place's look, cheap to compare: the map-wide search (map_wide_search.hpp) takes the
// centres whose map frames look most like the current scan first, instead of only ring by
// ring. The look of a scan is the distribution of its points' ranges over log-spaced bins,
// as the cumulative share up to each bin; two looks compare by the L1 distance of these,
// the earth mover's distance over log range (a place seen a little nearer or farther moves
// mass to the next bin, not into another place). It does not depend on the heading where the
// laser sees all round; a laser of 180 degrees sees a place alike when it faces the same way.
#include <array>

#include "core/scan_points.hpp"

namespace umbra::localization {

inline constexpr int kPlaceBins = 16;
using PlaceDescriptor = std::array<float, kPlaceBins>;

struct PlaceDescriptorConfig {
  double min_range_m = 0.5;   ///< points nearer than this are left out (the first bin's edge)
  double max_range_m = 80.0;  ///< ... and beyond this (the last bin's edge)
};

/// The look of `scan` (robot frame, the laser at its origin). A scan without a point in
/// range has every share 0.
PlaceDescriptor place_descriptor(const ScanPoints& scan, const PlaceDescriptorConfig& config);

/// The earth mover's distance between two looks, in bins (0: alike; at most kPlaceBins).
double place_distance(const PlaceDescriptor& a, const PlaceDescriptor& b);

}  // namespace umbra::localization
