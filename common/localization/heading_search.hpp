#pragma once
// A start that knows the position but not the heading (GPS fixes before the heading
// fit is ready, or --initial-pose without a heading): the scan is matched against the
// map around that position over all headings, by the same correlative search as the
// recovery (Olson 2009, registration/correlative_matcher.hpp), one part of the heading
// circle per scan so the latency stays bounded. The position is an anchor (a fix, or
// the explicit position) with the odometry reading at its time; a heading hypothesis
// turns the odometry path travelled since the anchor about it (recovery.hpp's
// search_centre), and the translation window grows with that path's lever arm times
// the part's half-width. The likelihood grid of the map about the anchor is built on
// one scan (or at the start, prepare()) and kept (search_grid.hpp); a scan builds it, or
// searches one part (or slice of a part) in it, or refines and verifies the last scan's
// hit (moved by the odometry since), never two of these but a cheap search verifying its
// hit at once (recovery.hpp's verify_at_once_max_evaluations), so no scan pays for more
// than one costly piece of the search (a new anchor beyond the
// grid's margin builds a new grid). A hit is refined and verified by ICP against the nearest map
// frames with the recovery's tests (verify_hit); the localizer then confirms it on the
// next scans before it reports `matched`.
#include <Eigen/Core>
#include <vector>

#include "core/pose2.hpp"
#include "localization/map_cloud.hpp"
#include "localization/map_matcher.hpp"
#include "localization/recovery.hpp"
#include "localization/search_grid.hpp"

namespace umbra::localization {

struct HeadingSearchConfig {
  double part_half_width_rad = 0.8;   ///< the heading circle is split into parts of at most this half-width (4 parts)
  double position_sigmas = 3.0;       ///< translation window: this many position 1-sigmas ...
  double min_translation_m = 1.5;     ///< ... at least this (the map can be off by that much) ...
  double max_translation_m = 12.0;    ///< ... at most this (with the lever arm)
  /// The map's likelihood grid about the anchor is built this much wider than a search
  /// needs, and kept while the anchor (new fixes) and the window stay inside it.
  double grid_margin_m = 3.0;
  /// One scan's search scores at most about this many top-level candidates (rotations
  /// times translation blocks): a part that needs more (a wide window, the vehicle
  /// having driven on from the anchor) is searched in slices of the part on successive
  /// scans, each with its own, smaller, lever-arm window.
  int max_candidates_per_scan = 12000;
  /// A part searched in slices gives its best slice's hit to the verification, after its
  /// last slice (false: the first slice's hit above the minimum score, at once): the best
  /// heading of the part, not the first that looks alike.
  bool best_of_part = false;
  /// A hit must also have its ICP 1-sigmas within the recovery's max_sigma_*; off, it
  /// must only not be degenerate (open halls: one member's loose heading inflates the
  /// combination's covariance) and the probation and the fixes confirm it.
  bool bounded_covariance = false;
  /// On probation after a hit, a fix farther from the estimate than this many 1-sigmas
  /// (the fix's and the estimate's, combined) and fix_gate_min_m rejects the hit.
  double fix_gate_sigmas = 4.0;
  double fix_gate_min_m = 1.0;
  /// Reported heading 1-sigma while the heading is unknown (pi / sqrt(3): uniform).
  double unknown_heading_sigma_rad = 1.8137993642342178;
};

struct HeadingSearchStep {
  bool built_grid = false;  ///< the scan built the map grid about the anchor (no search: the next scans search)
  bool searched = false;   ///< a correlative search ran
  bool found = false;      ///< it found a candidate above its minimum score (this scan or, verified_hit, the last)
  bool verified_hit = false;  ///< the scan verified the last scan's candidate (match, recovered valid)
  bool recovered = false;  ///< the candidate verified (verify_hit)
  int part = -1;           ///< the heading part searched
  double window_m = 0.0;   ///< translation half-width
  registration::CorrelativeResult search;
  MapMatch match;
};

class HeadingSearch {
 public:
  HeadingSearch(const HeadingSearchConfig& config, const RecoveryConfig& recovery);
  /// A new position: the robot at `position` (map frame) with 1-sigma `sigma_m` when the
  /// odometry read `odometry`. Keeps the place in the heading sweep.
  void set_anchor(const Eigen::Vector2d& position, double sigma_m, const Pose2& odometry);
  /// Builds the map grid about the anchor when `grid` does not cover a first search there
  /// (the start's work, before its first scan, so that scan searches).
  void prepare(const MapCloud& cloud, SearchGrid* grid) const;
  /// Back to the first heading part, no guess, no hit pending.
  void restart() { next_ = 0, slice_ = 0, parts_done_ = 0, has_guess_ = false, pending_ = false, part_best_ = {}, part_candidates_.clear(); }
  /// Every part of the circle searched since restart(), and no hit left to verify.
  bool swept() const { return parts_done_ >= parts_ && !pending_; }
  /// The heading part the next step searches.
  int next_part() const { return next_; }
  /// A guess of the odometry frame's heading in the map (map heading = odometry heading
  /// + offset; a tentative GPS fit): the reported heading, and the first time, the part
  /// holding it is searched next.
  void set_heading_guess(double offset_rad);
  /// One piece of the search for the scan taken at `odometry`: the verification of the
  /// last scan's hit when one is pending, else the build of the map grid about the
  /// anchor when it is missing or does not cover the search, else the search of the
  /// next heading part.
  HeadingSearchStep step(const MapMatcher& matcher, const MapCloud& cloud, SearchGrid* grid, const ScanPoints& scan,
                         const Pose2& odometry);
  /// The pose estimate at `odometry`: without a guess the anchor with the odometry's
  /// heading (unknown); with one, the anchor at the guessed heading moved by the
  /// odometry since. Its covariance: the anchor's sigma plus the path length since it in
  /// position, unknown_heading_sigma_rad in heading.
  Pose2 estimate(const Pose2& odometry) const;
  Eigen::Matrix3d covariance(const Pose2& odometry) const;
  int parts() const { return parts_; }
  /// The map heading of the robot at the anchor under part `k`'s centre.
  double part_heading(int k) const;

 private:
  double window_m(double lever_m, double half_rad) const;  ///< translation half-width of a search
  /// Top-level candidates of a search of half-width half_rad at this lever arm.
  double top_candidates(double lever_m, double half_rad) const;
  int slices(double lever_m) const;  ///< slices of a part at this lever arm (max_candidates_per_scan)
  /// best_of_part: a candidate of the part distinct from its best (distinct_m or
  /// distinct_rad away) scores correlative.distinct_ratio of it.
  bool part_ambiguous() const;
  /// The hit of a search to verify on the next scan.
  void hold(const registration::CorrelativeResult& search, const Pose2& odometry, int part, double window_m);

  HeadingSearchConfig config_;
  RecoveryConfig recovery_;
  int parts_ = 1;
  int next_ = 0;
  int slice_ = 0;        ///< the next slice of part next_
  int part_slices_ = 1;  ///< slices of the part being searched (fixed when it begins)
  int parts_done_ = 0;   ///< parts searched to their last slice since restart()
  Eigen::Vector2d position_ = Eigen::Vector2d::Zero();
  double sigma_m_ = 1.0;
  Pose2 odometry_;
  bool has_guess_ = false;
  double guess_offset_rad_ = 0.0;
  bool pending_ = false;  ///< a hit found last scan, to verify
  registration::CorrelativeResult pending_search_;
  Pose2 pending_odometry_;
  int pending_part_ = -1;
  double pending_window_m_ = 0.0;
  /// best_of_part: the best hit of the part's slices so far (found = false: none yet).
  registration::CorrelativeResult part_best_;
  /// best_of_part: each slice's best and runner-up, at the odometry of its scan.
  struct PartCandidate {
    double score = 0.0;
    Pose2 pose;
    Pose2 odometry;
  };
  std::vector<PartCandidate> part_candidates_;
  Pose2 part_best_odometry_;
  double part_best_window_m_ = 0.0;
};

}  // namespace umbra::localization
