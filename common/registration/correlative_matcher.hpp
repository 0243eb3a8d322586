#pragma once
// Global-in-a-window scan matching for loop closure, where the prediction may be
// metres off and ICP's nearest neighbours would lock onto the wrong structure:
// Olson's real-time correlative scan matching (2009) on a likelihood field of the
// reference scan, searched exhaustively over translations and rotations of a window by
// branch and bound on a multi-resolution maximum pyramid (as in Hess et al. 2016).
// The best pose then seeds ICP (icp.hpp), which refines and verifies it.
#include <vector>

#include "core/pose2.hpp"
#include "core/scan_points.hpp"
#include "registration/likelihood_grid.hpp"

namespace umbra::registration {

struct CorrelativeConfig {
  double resolution_m = 0.20;     ///< finest translation step and grid cell (ICP refines)
  double sigma_m = 0.20;          ///< likelihood field blur
  int levels = 5;                 ///< pyramid levels (block of 2^(levels-1) cells at the top)
  double max_source_range_m = 40.0;  ///< farther source points are left out (they set the angular step)
  int max_source_points = 200;    ///< the source is thinned evenly to at most this many points
  double min_score = 0.45;        ///< mean likelihood below this: no match
  /// The branch and bound stops after this many candidate scores (every level; the top
  /// level is always scored in full) and returns the best found by then (0: never, the
  /// exhaustive search). Best first, the most promising candidates are the ones
  /// searched: a latency bound.
  int max_evaluations = 0;
  /// The runner-up (0: not searched): a candidate farther than distinct_m from the best
  /// or turned more than distinct_rad, above this share of the best's score. A place
  /// that looks alike nearly as well (a corridor's repeated doors) makes the best
  /// ambiguous, and an ambiguous best is no match (found false, pose and score still the
  /// best's). The leaves scored on the way to the best are looked at first; only when
  /// none of them is such a rival does a second branch and bound (the best's
  /// neighbourhood left out) search for one, within what is left of max_evaluations.
  double distinct_ratio = 0.0;
  double distinct_m = 1.0;
  double distinct_rad = 0.1;
};

struct SearchWindow {
  double translation_m = 3.0;  ///< +- around the guess, both axes
  double rotation_rad = 0.1;   ///< +- around the guess
};

struct CorrelativeResult {
  bool found = false;
  Pose2 pose;              ///< source frame in the reference frame
  double score = 0.0;      ///< mean likelihood of the source points at pose, 0..1
  double guess_score = 0.0;  ///< the same at the guess
  int rotations = 0;       ///< rotations searched
  long evaluated = 0;      ///< candidate scores computed (all levels)
  bool complete = true;    ///< false: stopped at max_evaluations, the best found by then
  /// distinct_ratio: a distinct candidate scores at least that share of the best (found
  /// is then false).
  bool ambiguous = false;
  double runner_up_score = 0.0;  ///< its score (0 when none), mean likelihood as score
  Pose2 runner_up;
};

CorrelativeResult correlative_match(const ScanPoints& reference, const ScanPoints& source, const Pose2& guess,
                                    const SearchWindow& window, const CorrelativeConfig& config);

/// The same search in a likelihood grid built beforehand (its resolution and pyramid
/// levels are used; config.resolution_m, sigma_m and levels are not): several searches
/// about one place (the localizer's heading search, one part of the circle per scan)
/// share one grid. The grid must cover the source at every pose of the window; cells
/// outside it score nothing.
CorrelativeResult correlative_match(const LikelihoodGrid& grid, const ScanPoints& source, const Pose2& guess,
                                    const SearchWindow& window, const CorrelativeConfig& config);

}  // namespace umbra::registration
