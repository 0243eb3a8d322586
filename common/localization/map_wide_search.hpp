#pragma once
// The map-wide search of a localizer lost for long: the recovery (recovery.hpp) looks at
// most max_translation_m about the dead-reckoned prediction (its lever arm widens that to
// max_window_m), so a vehicle whose dead reckoning drifted farther, or that was carried
// or started far from where it thinks, is never found again. Once the recovery's widest
// round has failed (after_widest_rounds), the localizer gives a share of the searching
// scans (scan_share) to a search over the map itself: the map frames' positions, thinned
// to centres centre_spacing_m apart, taken ring by ring about the prediction
// (first_ring_m, each next ring ring_growth times as far), nearest first, the first ring
// again after the one that holds the farthest centre. Each centre is searched over the
// whole heading circle by the search of a start without heading (heading_search.hpp: a
// ±window_m window about the centre, the circle as one part, in slices over scans when
// its top level holds more candidates than one scan may score), on a coarser grid of its
// own. The centre's best hit over the circle is verified, not the first slice's that
// looks alike, and each piece's branch and bound stops after correlative.max_evaluations
// scores (best first), so a searching scan costs at most about what one piece costs. A
// hit is verified with the recovery's tests and its covariance bound; one beyond the
// recovery's window about the prediction is confirmed on a longer probation
// (confirm_scans). A share of the centres (place_share) is taken instead by the place's
// look (place_descriptor.hpp): the centre not yet searched whose map frames look most like
// the current scan; the rings skip the centres searched so, and every centre is searched
// once before any is searched again.
#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "core/map.hpp"
#include "localization/heading_search.hpp"
#include "localization/place_descriptor.hpp"

namespace umbra::localization {

struct MapWideConfig {
  /// The search of each centre, coarser than the recovery's (0.10 m): a whole heading
  /// circle in a few pieces, the ICP refinement takes the hit the rest of the way.
  /// Its branch and bound stops after 250,000 candidate scores (about the costliest piece
  /// of a quarter circle at 5 levels), with the best found by then; a centre whose best
  /// has a distinct runner-up (1 m or 0.1 rad away, other slices of its circle included)
  /// scoring 0.9 of it gives no hit: a place that looks alike as well is no evidence.
  registration::CorrelativeConfig correlative = {0.20, 0.20, 6, 20.0, 200, 0.6, 250000, 0.9, 1.0, 0.1};
  /// Widest rounds of the recovery about the prediction, without a re-acquisition,
  /// before the map-wide search begins (0: no map-wide search).
  int after_widest_rounds = 1;
  /// The share of the searching scans it takes from then on (the rest stay with the
  /// recovery about the prediction, which finds a vehicle coasting back into the map).
  double scan_share = 0.5;
  double centre_spacing_m = 4.0;  ///< map frame positions thinned to centres this far apart (each axis)
  /// ± about each centre: a vehicle within window_m - centre_spacing_m of a map frame's
  /// position is inside some centre's window.
  double window_m = 6.0;
  double first_ring_m = 16.0;  ///< the first ring: centres within this of the prediction
  double ring_growth = 2.0;    ///< each next ring reaches this many times as far
  /// The heading circle's parts (each split further to the budget below; above pi: one
  /// part). Each part's best hit is verified, after its last slice.
  double part_half_width_rad = 3.2;
  int max_candidates_per_scan = 12000;  ///< top-level candidates one scan's piece scores at most
  /// Matchable scans that must confirm a map-wide hit beyond the recovery's widest window
  /// about the prediction (the localizer's probation; a re-acquisition within it needs
  /// fusion's confirm_scans): over the whole map, places that look alike (a corridor's
  /// repeated doors) are many more than near the prediction.
  int confirm_scans = 10;
  /// The share of the centres taken by their look (the best-looking centre not yet
  /// searched, by the scan at hand) instead of ring by ring (0: rings only). On
  /// freiburg-campus the centre about the truth is among the 5 % best-looking of 239 for
  /// 87 % of the scans (the -loc drive against its map's frames).
  double place_share = 0.5;
  PlaceDescriptorConfig place;
};

/// Bresenham's spread of `share` (clamped to [0, 1]) over turns: whether the turn after
/// `*turns` earlier ones is one of the share's; counts it.
inline bool share_turn(long* turns, double share) {
  const double s = std::clamp(share, 0.0, 1.0);
  const long before = static_cast<long>(std::floor(static_cast<double>(*turns) * s));
  ++*turns;
  return static_cast<long>(std::floor(static_cast<double>(*turns) * s)) > before;
}

/// The map frames' positions thinned greedily (in frame order) so that every position is
/// within spacing_m of a kept one on each axis and no two kept ones are closer than that
/// on both axes.
std::vector<Eigen::Vector2d> map_wide_centres(const Map& map, double spacing_m);

/// The map frames' looks, and for each centre the frames within half_width_m of it on each
/// axis (the places a vehicle in its window may see).
struct CentreLooks {
  std::vector<PlaceDescriptor> frames;               ///< one per map frame
  std::vector<std::vector<std::uint32_t>> of_centre;  ///< indices into frames, per centre
};
CentreLooks centre_looks(const Map& map, const std::vector<Eigen::Vector2d>& centres, double half_width_m,
                         const PlaceDescriptorConfig& config);

struct MapWideStep {
  HeadingSearchStep piece;  ///< the heading search's step at the current centre
  int centre = -1;          ///< index into centres() (-1: no centre, an empty map)
  int ring = 0;             ///< the centre's ring (-1: taken by its look)
};

class MapWideSearch {
 public:
  /// `looks`: the centres' (centre_looks()); none: rings only.
  MapWideSearch(const MapWideConfig& config, const RecoveryConfig& recovery, std::vector<Eigen::Vector2d> centres,
                CentreLooks looks = {});
  bool enabled() const { return config_.after_widest_rounds > 0 && !centres_.empty(); }
  /// Back to the first ring; no centre in progress.
  void reset();
  /// One piece of the search for the scan whose prediction is `predicted` (the heading
  /// search moves its hypotheses by the predicted motion since each centre began).
  MapWideStep step(const MapMatcher& matcher, const MapCloud& cloud, SearchGrid* grid, const ScanPoints& scan,
                   const Pose2& predicted);
  const std::vector<Eigen::Vector2d>& centres() const { return centres_; }

 private:
  /// The centres between inner_m and outer_m of `from`, nearest first, as the queue
  /// (false, the queue kept, when there are none).
  bool queue_between(const Eigen::Vector2d& from, double inner_m, double outer_m);
  void begin_ring(const Eigen::Vector2d& from);
  void begin_centre(const Pose2& predicted);
  /// The next centre to search: by its look on place turns, else the rings' next one not
  /// yet searched.
  std::size_t next_centre(const ScanPoints& scan, const Eigen::Vector2d& from);
  std::size_t next_in_rings(const Eigen::Vector2d& from);
  /// The centre not yet searched that looks most like `scan` (centres_.size(): none).
  std::size_t best_looking(const ScanPoints& scan) const;
  void mark_searched(std::size_t centre);

  MapWideConfig config_;
  HeadingSearch search_;
  std::vector<Eigen::Vector2d> centres_;
  double farthest_ring_m_ = 0.0;
  CentreLooks looks_;
  bool by_look_ = false;  ///< looks for every centre and a place share above 0
  std::vector<std::size_t> queue_;  ///< the current ring's centres, nearest first
  std::size_t at_ = 0;              ///< the queue's next centre
  bool in_centre_ = false;
  std::size_t centre_ = 0;  ///< the centre being swept
  int centre_ring_ = 0;     ///< its ring (-1: taken by its look)
  int ring_ = 0;
  bool last_ring_ = false;  ///< the current ring holds the farthest centre
  std::vector<char> searched_;  ///< centres searched since every centre last was
  std::size_t searched_count_ = 0;
  long turns_ = 0;  ///< centres begun (place turns are a share of them)
};

}  // namespace umbra::localization
