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
#include "mapping/place_grid.hpp"

namespace umbra::mapping {

struct FrameBudgetConfig {
  bool enabled = true;
  double radius_m = 2.5;      ///< a closure this close to a map frame ...
  double heading_deg = 30.0;  ///< ... and this close in heading makes the new frame a revisit
  /// Revisits whose map frames have had this many visits (passes of visitors, pass_gap_m)
  /// already are ghosts: they
  /// follow the drive on the map but leave no link in the network, so the network stops
  /// growing over a place driven again and again (never inside a GPS window).
  int visits_per_frame = 1;
  /// Frames that visit a place with less than this travel between them are one pass.
  double pass_gap_m = 30.0;
  /// No ghosts before a GPS window where the chain of frames into it (gps_lead_sigma_m)
  /// carries the window's correction back onto the map, within at most this odometry path
  /// (the frames ahead are read into memory that far; 0: ghosts up to the window's time margin).
  double gps_lead_m = 2000.0;
  /// The revisit test by place (place_grid.hpp): a frame whose closures place it within
  /// radius_m and heading_deg of any map frame revisits that map frame's place, not only
  /// when a closure happened to reach that very map frame (a later pass on another
  /// lateral line rarely closes onto its nearest map frame). Off: closures only.
  bool by_place = true;
  /// A ghost's successor follows the drive on the map like the localizer does: ICP
  /// from the odometry's prediction against the nearest follow_frames map frames within
  /// follow_radius_m and follow_heading_deg, with these prediction sigmas (no
  /// correlative search, no candidate search over the map).
  int follow_frames = 2;
  double follow_radius_m = 6.0;
  double follow_heading_deg = 45.0;
  double follow_sigma_translation_m = 0.2;
  double follow_sigma_rotation_deg = 1.5;
  /// The lead into a GPS window, from the propagated uncertainty of the chain: a frame
  /// whose chain of consecutive registrations into the next window places it within this
  /// position sigma (the window would place it as tightly as following the map does,
  /// follow_sigma_translation_m) is no ghost. The chain's growth per metre is measured on
  /// the drive's own consecutive links so far: sigma^2(s) = q_xy s + q_heading s^3 / 3
  /// (a random walk in position and in heading, the latter swinging the position sideways).
  double gps_lead_sigma_m = 0.2;
  /// The share follows the map's uncertainty (issue 11: "adds frames only where the map is
  /// thin"): a place whose map frame's claimed position sigma is above thin_sigma_m keeps
  /// taking passes of visitors beyond visits_per_frame, up to thin_max_passes, until the
  /// sigma those passes give falls below the level; elsewhere revisits are ghosts as before.
  /// The sigma is the map frame's marginal after the last whole-network solve, each pass of
  /// visitors since taken as an independent one (pass_share). thin_max_passes <=
  /// visits_per_frame: the fixed share alone. A fixed metre level (the claimed sigmas are
  /// not calibrated while registering): the city loop's lap-1 map frames claim 0.4-0.6 m
  /// mid-loop, the real drives' maps at most 0.07 m (README, issue 11: 0.2 and 0.25 m measured).
  double thin_sigma_m = 0.3;
  int thin_max_passes = 3;
};

/// The passes of visitors a place takes: visits_per_frame, and more while its map frame's
/// position sigma is above thin_sigma_m, at most thin_max_passes. `sigma_m` is the map
/// frame's marginal position sigma (sqrt of the trace of its x-y block) when its place had
/// `sigma_passes` passes; n independent passes of equal information hold it to
/// sigma_m sqrt((1 + sigma_passes) / (1 + n)) (the map frame's own pass counts one). A place
/// without a marginal yet (sigma_m <= 0) takes visits_per_frame.
int pass_share(double sigma_m, int sigma_passes, const FrameBudgetConfig& config);

/// True when one of `closures` (links from a map frame to frame k) places frame k within
/// the budget's radius and heading of that map frame.
bool is_revisit(const std::vector<Link>& closures, const FrameBudgetConfig& config);

/// The map frame whose place frame k revisits, -1 when none: the map frame of an earlier
/// pass (index <= last_frame) in `grid` nearest the pose the closures give
/// (pose_from_closures) within radius_m and heading_deg (by_place), else the map frame of
/// a closure is_revisit() accepts. A frame without closures revisits the map frame
/// nearest its estimate only when its predecessor revisited (`on_map`: the estimate
/// hangs on the map); otherwise the map did not place it and it revisits nothing.
int revisited_place(const Network& network, const PlaceGrid& grid, int k, const std::vector<Link>& closures,
                    bool on_map, int last_frame, const FrameBudgetConfig& config);

/// The pose of frame k the closures imply: through the closure with the smallest
/// covariance (trace) from its map frame's current estimate. False when there is none.
bool pose_from_closures(const Network& network, const std::vector<Link>& closures, Pose2* pose);

}  // namespace umbra::mapping
