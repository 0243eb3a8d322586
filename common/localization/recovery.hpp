#pragma once
// Re-acquisition when the localizer is lost or not yet verified (the issue's "search
// around the prediction with a widening window"): a correlative search (Olson 2009,
// registration/correlative_matcher.hpp) of the current scan against the nearest map
// frame, in a window about the dead-reckoned prediction that widens after each failed
// round. At most one search runs per scan, so latency stays bounded: a window wider in
// rotation than max_rotation_per_search_rad is split into parts searched on successive
// scans (the window is relative to the prediction, which moves with the vehicle). A hit
// seeds ICP, and only a verified ICP match (trusted, enough inliers) re-acquires.
#include <vector>

#include "localization/map_matcher.hpp"
#include "registration/correlative_matcher.hpp"

namespace umbra::localization {

struct RecoveryConfig {
  registration::CorrelativeConfig correlative = {0.10, 0.15, 5, 20.0, 200, 0.45};
  double start_translation_m = 1.0;   ///< first window, +- about the prediction
  double start_rotation_rad = 0.25;
  double growth = 2.0;                ///< window factor after each failed round
  double max_translation_m = 8.0;
  double max_rotation_rad = 3.14159265358979323846;
  double max_rotation_per_search_rad = 0.5;  ///< wider rotation windows are split over scans
  double refine_sigma_translation_m = 0.2;   ///< ICP prior about the correlative hit
  double refine_sigma_rotation_rad = 0.03;
  double min_inlier_ratio = 0.5;      ///< a re-acquisition must explain this much of the scan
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
  bool searched = false;   ///< a correlative search ran
  bool found = false;      ///< it found a candidate above its minimum score
  bool recovered = false;  ///< ICP verified the candidate
  RecoveryWindow window;
  registration::CorrelativeResult search;
  MapMatch match;          ///< the ICP refinement (valid when found)
};

class Recovery {
 public:
  explicit Recovery(const RecoveryConfig& config);
  void reset() { next_ = 0; }
  /// One step: searches the next window of the schedule about `predicted` in the
  /// first candidate frame, refines a hit by ICP and verifies it. Advances the
  /// schedule unless it recovered.
  RecoveryAttempt step(const MapMatcher& matcher, const ScanPoints& scan, const Pose2& predicted,
                       const std::vector<FrameCandidate>& candidates);
  std::size_t position() const { return next_; }
  const std::vector<RecoveryWindow>& schedule() const { return schedule_; }

 private:
  RecoveryConfig config_;
  std::vector<RecoveryWindow> schedule_;
  std::size_t next_ = 0;
  std::size_t last_round_begin_ = 0;
};

}  // namespace umbra::localization
