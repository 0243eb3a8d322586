#pragma once
// Loop closing and dense overlap registration (Yang et al. 2011, section 3.4, Fig. 7:
// "one map frame can carry out valid pairwise registration with several other map
// frames"): as the drive revisits a place, the new frame is registered with the
// earlier frames that overlap it under the current estimate, a correlative search
// seeding ICP where the prediction is too uncertain for ICP alone; a closure that would
// move the estimate far waits until closures of other frames agree on the same
// correction. Before the final solve, a dense pass registers every overlapping pair left.
#include <functional>
#include <string>
#include <vector>

#include "mapping/network.hpp"
#include "registration/correlative_matcher.hpp"
#include "registration/icp.hpp"

namespace umbra::mapping {

struct LoopClosureConfig {
  bool enabled = true;
  int min_index_gap = 10;          ///< frames closer in sequence are not loop candidates
  double base_radius_m = 5.0;      ///< search radius right after a closure ...
  double radius_per_m = 0.02;      ///< ... growing with the travel since the last closure
  double max_radius_m = 30.0;
  double max_centre_distance_m = 15.0;  ///< scan centres farther apart do not overlap
  int max_candidates = 3;          ///< per frame, from distinct earlier visits
  int visit_gap = 10;              ///< candidates closer than this in index are one visit
  double base_sigma_translation_m = 0.3;   ///< prediction uncertainty right after a closure ...
  double sigma_translation_per_m = 0.01;   ///< ... growing with travel
  double base_sigma_rotation_deg = 2.0;
  double sigma_rotation_deg_per_m = 0.02;
  double max_sigma_translation_m = 8.0;
  double max_sigma_rotation_deg = 15.0;
  /// Above this prediction sigma ICP alone would lock onto the wrong structure: a
  /// correlative search over a window of 3 sigma seeds it instead.
  double correlative_above_sigma_m = 0.3;
  registration::CorrelativeConfig correlative;
  double refine_sigma_translation_m = 0.2;  ///< ICP prediction sigma after the correlative search
  double refine_sigma_rotation_deg = 1.5;
  double min_inlier_ratio = 0.5;   ///< verification of a loop match
  double reoptimise_correction_m = 0.2;   ///< re-optimise when a closure moves the frame more ...
  int local_solve_frames = 50;            ///< ... the last this many frames, the rest held (0: all),
  double global_solve_spacing_m = 25.0;   ///< ... the whole network at most once per this travel ...
  double global_solve_spacing_per_frame_m = 0.02;  ///< ... or this per frame in the network
  /// A confirmed large correction whose closures reach only places an earlier pass has
  /// revisited is the drive's own drift since it last hung on the map: those frames are
  /// solved with the map held (at most 4 x local_solve_frames; otherwise the whole network).
  bool local_large_corrections = true;
  /// A frame with a small closure takes the pose it gives (ghosts always do). Off: on the
  /// real drives a single closure moved the newest frame more often wrongly than rightly.
  bool snap_to_closures = false;
  /// A closure that would move the estimate by more than this is held until closures
  /// of other frames agree on the same correction (a single match can alias along a
  /// repetitive facade; several consecutive ones rarely alias the same way).
  double group_above_correction_m = 0.5;
  int group_size = 3;               ///< agreeing closures from distinct frames needed
  int group_window_frames = 10;     ///< pending closures older than this are dropped
  double group_tolerance_m = 0.5;   ///< corrections agree when they place a frame this close ...
  double group_tolerance_deg = 2.0;  ///< ... and this close in heading
};

struct DenseConfig {
  bool enabled = true;
  int passes = 2;                   ///< register, solve, and again from the better poses
  double radius_m = 10.0;           ///< register every earlier frame within this ...
  double max_centre_distance_m = 15.0;
  int max_per_frame = 6;            ///< ... at most this many per frame, one per visit
  double sigma_translation_m = 0.2;  ///< prediction uncertainty of the optimised poses
  double sigma_rotation_deg = 2.0;
};

struct LoopStats {
  ConstraintCounts loops, dense;
  std::size_t loops_unconfirmed = 0;  ///< large-correction closures no other closure confirmed
  std::size_t correlative_searches = 0;
  std::size_t correlative_found = 0;
};

class LoopCloser {
 public:
  LoopCloser(const LoopClosureConfig& loops, const DenseConfig& dense, const registration::IcpConfig& icp,
             double icp_covariance_scale)
      : loops_(loops), dense_(dense), icp_(icp), covariance_scale_(icp_covariance_scale) {}

  /// How far the closures of a frame moved the estimate: kSmall, beyond
  /// reoptimise_correction_m (the recent frames should follow the map), kLarge, a
  /// confirmed group of large corrections (the whole network should be solved again).
  enum class Correction { kNone, kSmall, kLarge };
  /// Closes loops from frame k to the map frames in `pool` (ascending).
  Correction close_loops(int k, const std::vector<int>& pool, Network* network);
  /// The drift since the last solve grows with the travel: call with each step, and
  /// reset() after a solve has pulled the estimate together.
  void travelled(double metres) { travel_since_closure_m_ += metres; }
  void reset() { travel_since_closure_m_ = 0.0; }
  /// Registers every earlier map frame overlapping each map frame of `pool` under the
  /// current estimate; frames below `first_new` (an earlier map's, whose links are
  /// stored) are not registered with each other again.
  void dense_pass(const std::vector<int>& pool, Network* network,
                  const std::function<void(std::size_t, std::size_t)>& progress, int first_new = 0);
  const LoopStats& stats() const { return stats_; }

 private:
  // A verified loop match waiting for others to confirm its correction: applying
  // `correction` on the left to the estimate of frame `to` gives the pose the match implies.
  struct PendingClosure {
    Link link;
    Pose2 correction;
  };
  bool confirm_pending(int k, Network* network);

  LoopClosureConfig loops_;
  DenseConfig dense_;
  registration::IcpConfig icp_;
  double covariance_scale_;
  LoopStats stats_;
  std::vector<PendingClosure> pending_;
  double travel_since_closure_m_ = 0.0;
};

}  // namespace umbra::mapping
