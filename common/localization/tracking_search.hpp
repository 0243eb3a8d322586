#pragma once
// A search where tracking ICP fails its trust tests (issue 8's "when ICP from the
// prediction fails, search over the filter's uncertainty"): the prediction can be off by
// more than ICP's gate allows when the filter coasted for a few scans with a heading a
// few degrees off (acapulco's long hall: 3.4 deg off at a 1.9 deg sigma, points 20 m
// out then 1.2 m from their place), and ICP from there stops at 30 iterations or
// converges outside the predicted uncertainty. Olson's correlative search (2009,
// registration/correlative_matcher.hpp) of the scan against the nearest map frame over
// the prediction's own uncertainty (window_sigmas of its 1-sigmas, bounded) finds the
// pose without ICP's nearest-neighbour basin; ICP against the nearest frames refines the
// hit from a tight prior (the same verification as tracking: trusted, min_inlier_ratio),
// and the result enters the filter as any match, with its own ICP covariance and behind
// the same Mahalanobis gate against the prediction. A refinement that is degenerate (a
// corridor: the search's response is flat along it, so its hit there is arbitrary, and
// ICP keeps it) is not used: on the simulated tunnel it moved seeds 1 / 2 from 0.264 /
// 0.487 m to 0.518 / 0.518 m. A search that finds nothing, or a refinement that does not
// verify, leaves the scan unmatched (coasting), as before. The grid is that of the
// nearest frame's reference (submap.hpp) about the scan's footprint, built per search:
// this runs only on scans whose tracking ICP failed (on acapulco 58 of 430), and the
// source is cut at 15 m (at 20 m the finer rotation step and larger grid put the
// localizer's p99 on acapulco-severe at 4.4 ms of CPU, at 15 m 1.5 ms, the same poses).
#include <Eigen/Core>
#include <vector>

#include "localization/frame_index.hpp"
#include "localization/map_matcher.hpp"
#include "registration/correlative_matcher.hpp"

namespace umbra::localization {

struct TrackingSearchConfig {
  bool enabled = true;
  /// Coarser than the recovery's (a local search about a prediction that is roughly
  /// right); its min_score the mapper's loop seeds' (0.45): ICP verifies after it.
  registration::CorrelativeConfig correlative = {0.10, 0.15, 4, 15.0, 150, 0.45};
  double window_sigmas = 3.0;          ///< the window: this many of the prediction's 1-sigmas, +-
  double min_translation_m = 0.5;      ///< ... at least, +-
  double max_translation_m = 2.0;      ///< ... at most, +- (wider: the recovery's job)
  double min_rotation_rad = 0.05;
  double max_rotation_rad = 0.2;
  double refine_sigma_translation_m = 0.2;  ///< ICP prior about the hit
  double refine_sigma_rotation_rad = 0.03;
};

/// The window about a prediction with covariance `predicted` (map frame).
registration::SearchWindow tracking_window(const Eigen::Matrix3d& predicted, const TrackingSearchConfig& config);

struct TrackingSearchResult {
  bool searched = false;  ///< a correlative search ran
  bool found = false;     ///< it scored above its minimum
  registration::CorrelativeResult search;  ///< pose in the map frame
  MapMatch match;         ///< the ICP refinement of the hit (attempted when found)
  bool accepted = false;  ///< found, the refinement verified and not degenerate: fuse match
};

/// Searches `scan` about `predicted` (covariance `predicted_covariance`) against the
/// first of `candidates`, and refines a hit by ICP against all of them.
TrackingSearchResult tracking_search(const MapMatcher& matcher, const ScanPoints& scan,
                                     const std::vector<FrameCandidate>& candidates, const Pose2& predicted,
                                     const Eigen::Matrix3d& predicted_covariance, const TrackingSearchConfig& config);

}  // namespace umbra::localization
