#pragma once
// The front end of the mapping pipeline (Yang et al. 2011, section 3.4: pairwise
// registration of each map frame with its predecessors): each new frame is registered
// against a local map of the recent frames (the last few tens of metres of the drive,
// placed by the current estimate), with the odometry as a prior of its real spread,
// not as the truth; when ICP from the odometry guess fails its trust tests, a
// correlative search over the odometry's uncertainty seeds it again instead of the
// link being dropped. Links to the nearest predecessors and longer links along the same
// pass follow, and the odometry itself ties consecutive frames.
#include <vector>

#include "filter/motion_model.hpp"
#include "mapping/network.hpp"
#include "registration/correlative_matcher.hpp"
#include "registration/icp.hpp"

namespace umbra::mapping {

struct SequentialConfig {
  int neighbours = 3;             ///< register each frame with this many predecessors
  /// The link to the previous frame registers against a local map: the frames within
  /// this path length behind the previous frame (merged in its coordinates), at most
  /// local_map_max_frames of them. 0 m = plain pairwise registration (the paper).
  double local_map_path_m = 25.0;
  int local_map_max_frames = 30;
  /// Further links along the same pass, at these frame gaps, while the path between the
  /// frames is shorter than max_long_link_m: with a long-range laser a frame overlaps
  /// frames tens of metres back, and those links keep the chain from random-walking.
  std::vector<int> long_gaps = {5, 8, 13, 21, 34};
  double max_long_link_m = 40.0;
  double long_sigma_translation_m = 0.1;     ///< prediction sigma from the chain's estimate ...
  double long_sigma_translation_per_m = 0.01;  ///< ... growing with the path between the frames
  double long_sigma_rotation_deg = 0.5;
  double long_sigma_rotation_deg_per_m = 0.02;
  double min_inlier_ratio = 0.3;  ///< a match explaining less of the scan is not used
  /// The odometry's real spread: the odometry model's sigmas are scaled by the robust
  /// spread of (trusted registration - odometry) over the last spread_window links, in
  /// units of the model's sigma, between 1 and max_odometry_inflation. It widens the ICP
  /// prediction gate and the odometry constraints alike.
  bool adapt_odometry_spread = true;
  int spread_window = 50;
  double max_odometry_inflation = 10.0;
  /// When the sequential match fails, search the odometry's 3-sigma window (at least
  /// these) with the correlative matcher and refine with ICP from the best pose.
  bool correlative_fallback = true;
  double fallback_min_window_m = 0.5;
  double fallback_min_window_deg = 5.0;
  double fallback_refine_sigma_translation_m = 0.2;
  double fallback_refine_sigma_rotation_deg = 1.5;
  /// After a ghost (a frame over a saturated place, frame_budget.hpp), register with the
  /// previous frame only: the map's closures anchor the chain, and links to older ghosts
  /// would leave the network anyway.
  bool light_revisits = true;
};

/// The local map behind frame `last`: the scans of `last` and its predecessors of the same
/// drive within path_m of path (`travel`) behind it, at most max_frames (at least 1),
/// placed by `poses`, in the coordinates of `last`.
registration::ReferenceScan local_map(const std::vector<KeyFrame>& frames, const std::vector<Pose2>& poses,
                                      const std::vector<double>& travel, int last, double path_m, int max_frames);

struct FrontEndStats {
  ConstraintCounts sequential;
  std::size_t fallback_searches = 0;  ///< sequential matches that failed from the odometry guess
  std::size_t fallback_found = 0;     ///< ... and were recovered by the correlative search
  double odometry_inflation = 1.0;    ///< the odometry's real spread / its model, last value
};

class FrontEnd {
 public:
  FrontEnd(const SequentialConfig& config, const filter::MotionNoiseConfig& odometry_noise,
           const registration::IcpConfig& icp, const registration::CorrelativeConfig& correlative,
           double icp_covariance_scale)
      : config_(config), noise_(odometry_noise), icp_(icp), correlative_(correlative),
        covariance_scale_(icp_covariance_scale) {}

  /// Registers frame k (k >= 1) with its predecessors, adds the links and the odometry
  /// constraint to the network, and dead-reckons frame k's estimate from frame k-1.
  /// Returns the length of the step. The first frame of a drive (KeyFrame::drive) starts
  /// afresh: no links, its estimate left as it is, step 0. `revisiting`: frame k-1 is a
  /// ghost, so the map anchors the chain and the link to frame k-1 is the only one needed.
  double add_frame(int k, bool add_odometry, Network* network, bool revisiting = false);
  const FrontEndStats& stats() const { return stats_; }

 private:
  void start_drive(int k, Network* network);
  registration::ReferenceScan local_map(const Network& network, int last) const;
  void add_long_links(int k, Network* network);
  bool fallback(const registration::ReferenceScan& reference, int j, int k, const registration::IcpPrior& prior,
                Network* network);
  void pairwise_covariance(int j, int k, const registration::IcpPrior& made_with, Network* network) const;
  void observe_spread(const Pose2& odometry, const Pose2& registered, const filter::IncrementSigma& sigma);
  filter::MotionNoiseConfig inflated_noise() const;

  SequentialConfig config_;
  filter::MotionNoiseConfig noise_;
  registration::IcpConfig icp_;
  registration::CorrelativeConfig correlative_;
  double covariance_scale_;
  FrontEndStats stats_;
  std::vector<double> spread_t_, spread_h_;  ///< recent |registration - odometry| / model sigma
};

}  // namespace umbra::mapping
