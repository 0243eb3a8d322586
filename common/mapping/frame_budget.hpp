#pragma once
// A per-place budget of map frames: the map grows with the area covered, not with the
// hours driven. A frame that a loop closure places next to a map frame of an earlier
// visit (within radius_m and heading_deg of it) only revisits that place: it stays in the
// constraint network, where its links refine the frames already there (a visitor), but
// it is not a map frame itself, is no loop candidate for later frames, and its scan's
// search tree is freed once the front end has passed it. Once a place has had its share
// of visitors, later revisits are ghosts: registered to follow the drive, no links.
#include <vector>

#include "mapping/network.hpp"

namespace umbra::mapping {

struct FrameBudgetConfig {
  bool enabled = true;
  double radius_m = 2.5;      ///< a closure this close to a map frame ...
  double heading_deg = 30.0;  ///< ... and this close in heading makes the new frame a revisit
  /// Revisits whose map frames have had this many visits (runs of revisiting frames)
  /// already are ghosts: they
  /// follow the drive on the map but leave no link in the network, so the network stops
  /// growing over a place driven again and again (never inside a GPS window).
  int visits_per_frame = 2;
};

/// True when one of `closures` (links from a map frame to frame k) places frame k within
/// the budget's radius and heading of that map frame.
bool is_revisit(const std::vector<Link>& closures, const FrameBudgetConfig& config);

/// The pose of frame k the closures imply: through the closure with the smallest
/// covariance (trace) from its map frame's current estimate. False when there is none.
bool pose_from_closures(const Network& network, const std::vector<Link>& closures, Pose2* pose);

}  // namespace umbra::mapping
