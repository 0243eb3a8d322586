#pragma once
// The per-place placement policy of the map builder (issue 11, frame_budget.hpp): every
// frame is a map frame, a visitor (its links refine the map frames of the place it
// revisits) or a ghost (it follows the drive on the map and leaves no link). This holds a
// frame's role and its place's bookkeeping; the decisions (place_frame, promote,
// saturated, count_visit, follow_on_map, leads_into_gps) are the builder's, in
// placement.cpp.
#include <vector>

#include "mapping/network.hpp"

namespace umbra::mapping {

enum class PlaceRole { kMapFrame, kVisitor, kGhost };

/// Per frame: its role and, for a map frame, the passes of visitors its place has had.
struct Place {
  PlaceRole role = PlaceRole::kMapFrame;
  int visits = 0;               ///< passes of visitor frames that closed onto this map frame
  double last_visit_m = -1e18;  ///< travel at its last visitor
  int passes = 0;               ///< passes of visitor frames about this map frame (the budget)
  double last_pass_m = -1e18;
  std::vector<Link> closures;  ///< a ghost's closures, for when it rejoins the network
  /// A map frame's marginal position sigma after the last whole-network solve (0: none yet)
  /// and its place's passes then (the budget's share follows it: pass_share).
  double sigma_m = 0.0;
  int sigma_passes = 0;
};

}  // namespace umbra::mapping
