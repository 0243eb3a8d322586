#pragma once
// Re-acquisition when the localizer is not yet verified after its start, or lost (the
// issue's "search around the prediction with a widening window"): a correlative search
// (Olson 2009, registration/correlative_matcher.hpp) of the current scan against the
// map points around the dead-reckoned prediction (map_cloud.hpp), in a window that
// widens after each failed search. At most one search runs per scan, so latency stays
// bounded: a window wider in rotation than max_rotation_per_search_rad is split into
// parts searched on successive scans. A heading error at the start of the search
// bends the whole dead-reckoned path since, so the hypotheses are errors of the pose
// where the search began (its anchor): a heading offset turns the path travelled since
// the anchor about it, and the translation window grows by the lever arm times the
// part's rotation half-width. A hit seeds the map matcher's ICP against the nearest
// frames, and only a match that verifies with the stricter min_inlier_ratio, agreed by
// min_agreeing_frames frames where that many are in reach, and constrained in every
// direction (not degenerate), re-acquires. The likelihood grid of the map is kept
// between scans (search_grid.hpp): a scan builds it when the kept one does not cover
// the search, or searches one window in it, or refines and verifies the last scan's
// hit (moved by the prediction since), never two of these (a cheap search verifies its
// hit at once, verify_at_once_max_evaluations).
#include <vector>

#include "localization/map_cloud.hpp"
#include "localization/map_matcher.hpp"
#include "localization/search_grid.hpp"
#include "registration/correlative_matcher.hpp"

namespace umbra::localization {

struct RecoveryConfig {
  /// The search; its min_score is stricter than the mapper's loop seeds (0.45): a wrong
  /// place that looks alike typically scores 0.5, the right one above 0.9.
  registration::CorrelativeConfig correlative = {0.10, 0.15, 5, 20.0, 200, 0.6};
  double cloud_cell_m = 0.10;         ///< the map points are thinned to one per cell
  int min_reference_points = 50;      ///< fewer map points around the prediction: no search
  double start_translation_m = 1.0;   ///< first window, +- about the prediction
  double start_rotation_rad = 0.25;
  double growth = 2.0;                ///< window factor after each failed round
  double max_translation_m = 8.0;
  double max_rotation_rad = 3.14159265358979323846;
  double max_rotation_per_search_rad = 0.5;  ///< wider rotation windows are split over scans
  double max_window_m = 16.0;         ///< cap of the translation window grown by the lever arm
  double reanchor_distance_m = 50.0;  ///< a search that went this far from its anchor starts a new one
  double grid_margin_m = 3.0;         ///< the map grid is built this much wider than a search needs, and kept
  /// The map grid's storage is reserved at load time for searches up to this window (+-,
  /// with the margin); no grid is built smaller, and a wider one takes new memory once.
  double grid_reserve_window_m = 4.0;
  /// A kept grid is searched while it holds the map within this distance of every pose
  /// of the window (a new one is built as far as the source reaches): farther source
  /// points may then fall outside it and score nothing, which lowers a score and never
  /// raises one, and a vehicle driving on while its heading is searched (the window
  /// growing with the lever arm) does not rebuild the grid every scan.
  double grid_min_source_reach_m = 10.0;
  /// The first step of a new search refines and verifies the prediction itself (a start
  /// from a good pose is matched on its first scan, before any grid is built).
  bool probe_prediction = true;
  /// A search that computed at most this many candidate scores (each over at most
  /// correlative.max_source_points points) was cheap: its hit is verified on the same
  /// scan; a costlier one leaves it to the next.
  int verify_at_once_max_evaluations = 3000;
  double refine_sigma_translation_m = 0.2;   ///< ICP prior about the correlative hit
  double refine_sigma_rotation_rad = 0.03;
  double min_inlier_ratio = 0.6;      ///< a re-acquisition must explain this much of the scan
  int min_agreeing_frames = 2;        ///< verified, agreeing frames needed (when in reach)
  /// The re-acquired pose must be constrained in every direction: its ICP 1-sigma at
  /// most this (a corridor leaves the position along it open, and a search there finds
  /// the walls anywhere).
  double max_sigma_translation_m = 0.25;
  double max_sigma_rotation_rad = 0.02;
};

/// One search of the schedule: the window and the heading offset of its centre.
struct RecoveryWindow {
  registration::SearchWindow window;
  double heading_offset_rad = 0.0;
  int round = 0;  ///< 0 = the first (smallest) window
};

/// The widening schedule: round k has a half-width start * growth^k (capped), its
/// rotation range split into parts of at most max_rotation_per_search_rad, the part
/// holding the prediction first, then alternating outwards. After the last round the
/// widest round repeats.
std::vector<RecoveryWindow> recovery_schedule(const RecoveryConfig& config);

struct RecoveryAttempt {
  bool built_grid = false;  ///< the scan built the map grid (no search: the next scan searches)
  bool searched = false;   ///< a correlative search ran
  bool found = false;      ///< it found a candidate above its minimum score (this scan or, verified_hit, the last)
  bool verified_hit = false;  ///< the scan verified the last scan's candidate (match, recovered valid)
  bool recovered = false;  ///< the map matcher verified the candidate
  RecoveryWindow window;
  registration::CorrelativeResult search;  ///< pose in the map frame
  MapMatch match;          ///< the ICP refinement (valid when verified_hit)
};

class Recovery {
 public:
  explicit Recovery(const RecoveryConfig& config);
  /// Back to the first window, a new anchor, no hit pending.
  void reset() { next_ = 0, widest_rounds_ = 0, has_anchor_ = false, pending_ = false, probed_ = false; }
  /// One step about the prediction (`prediction.guess`; its sigmas the ICP prior of the
  /// probe): the first of a new search (probe_prediction) the ICP refinement and
  /// verification of the prediction itself; with a hit from the last
  /// step, the same of the hit; else the grid's build when `grid` does not cover the next window of
  /// the schedule (and the map has points there); else the search of that window, a hit
  /// left pending for the next step. A search, or a window without map points,
  /// advances the schedule (reset() after a confirmed re-acquisition).
  RecoveryAttempt step(const MapMatcher& matcher, const MapCloud& cloud, SearchGrid* grid, const ScanPoints& scan,
                       const registration::IcpPrior& prediction);
  std::size_t position() const { return next_; }
  /// Rounds of the widest window searched to their end since reset().
  int widest_rounds() const { return widest_rounds_; }
  /// A hit found on the last step waits for this step's verification.
  bool pending() const { return pending_; }
  const std::vector<RecoveryWindow>& schedule() const { return schedule_; }
  const RecoveryConfig& config() const { return config_; }

 private:
  RecoveryConfig config_;
  std::vector<RecoveryWindow> schedule_;
  std::size_t next_ = 0;
  std::size_t last_round_begin_ = 0;
  int widest_rounds_ = 0;
  bool has_anchor_ = false;
  Pose2 anchor_;  ///< the prediction when the search began
  bool pending_ = false;  ///< a hit found last step, to verify
  bool probed_ = false;   ///< the prediction itself was verified since the last reset
  registration::CorrelativeResult pending_search_;
  Pose2 pending_predicted_;
  RecoveryWindow pending_window_;
};

/// Refines a correlative hit at `guess` by ICP against the frames nearest it and applies
/// the re-acquisition tests: verified with min_inlier_ratio, agreed by
/// min_agreeing_frames frames (fewer when fewer are in reach), constrained in every
/// direction (not degenerate, and, with `bounded_covariance`, its ICP 1-sigmas within
/// max_sigma_translation_m / _rotation_rad). `recovered` tells whether all of them passed.
MapMatch verify_hit(const MapMatcher& matcher, const ScanPoints& scan, const Pose2& guess, const RecoveryConfig& config,
                    bool* recovered, bool bounded_covariance = true);
/// The same from an ICP prior of its own (a prediction and its uncertainty).
MapMatch verify_hit(const MapMatcher& matcher, const ScanPoints& scan, const registration::IcpPrior& prior,
                    const RecoveryConfig& config, bool* recovered, bool bounded_covariance = true);

/// The centre of a search with heading offset `offset_rad` about the anchor: the path
/// from `anchor` to `predicted` turned by the offset about the anchor.
Pose2 search_centre(const Pose2& anchor, const Pose2& predicted, double offset_rad);

}  // namespace umbra::localization
