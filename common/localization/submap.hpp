#pragma once
// The reference a scan is matched against: a map frame together with its neighbours
// along the drive (issue 8: "match against a local submap of several nearby map frames
// instead of the one nearest frame"). In a wide hall one frame's scan holds a few
// booths and pillars, and a scan taken a metre or two away sees others: the nearest
// frame alone explains a third of it, and ICP from a prediction a few degrees off slides
// (acapulco t 846-877 s). Neighbours along the same drive were registered to each other
// directly (their relative poses are the map's most certain), so their points, placed by
// the map's poses in the frame's coordinates, make one consistent local map. Points of a
// neighbour falling in a cell the frame (or a nearer neighbour) already fills are left
// out: the reference keeps the frame's own density, and ICP's weights are not pulled
// towards what several frames saw twice.
#include <vector>

#include "core/map.hpp"
#include "core/scan_points.hpp"

namespace umbra::localization {

struct SubmapConfig {
  int neighbours = 2;           ///< frames on each side along the drive (0: the frame alone)
  double max_distance_m = 8.0;  ///< a neighbour's pose farther from the frame's is left out
  double cell_m = 0.1;          ///< a neighbour's point in an occupied cell of this size is left out
};

/// Frame `index` of `map` with its neighbours' points (same drive, within reach), in
/// the frame's coordinates: the frame's own points first, in their order.
ScanPoints submap_scan(const Map& map, std::size_t index, const SubmapConfig& config);

}  // namespace umbra::localization
