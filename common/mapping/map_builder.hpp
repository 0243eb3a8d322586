#pragma once
// The mapping pipeline of Yang et al. 2011, section 3, on frames already preprocessed:
//  1. map initialisation: odometry dead reckoning, aligned to the map frame by the GPS
//     fixes of the entry window (section 3.3);
//  2. pairwise registration of each frame with its predecessors (section 2), the
//     odometry between consecutive frames, and the GPS constraints (section 3.4);
//  3. the constraint network grows with every earlier frame that overlaps under the
//     current estimate: loops are closed as the drive revisits places, each closure
//     re-optimising the network so the next search starts from corrected poses;
//  4. a final pass registers every overlapping pair left, then the Lu-Milios
//     optimisation of all poses together (section 3.4), re-linearised until the update
//     vanishes, with the marginal covariance of every frame.
#include <functional>
#include <string>
#include <vector>

#include "filter/motion_model.hpp"
#include "mapping/gps_anchor.hpp"
#include "mapping/keyframes.hpp"
#include "optimization/lu_milios.hpp"
#include "registration/correlative_matcher.hpp"
#include "registration/icp.hpp"

namespace umbra::mapping {

struct SequentialConfig {
  int neighbours = 3;             ///< register each frame with this many predecessors
  /// The link to the previous frame registers against a local map of this many
  /// previous frames (merged in the previous frame's coordinates) instead of that
  /// frame alone: sparse outdoor scans then still find enough correspondences.
  /// 1 = plain pairwise registration (the paper).
  int submap_frames = 5;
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
};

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
  double reoptimise_correction_m = 0.2;   ///< re-optimise when a closure moves the frame more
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

struct MappingConfig {
  filter::MotionNoiseConfig odometry_noise;
  registration::IcpConfig icp;
  double icp_covariance_scale = 4.0;  ///< ICP covariances are optimistic; inflate before use
  SequentialConfig sequential;
  LoopClosureConfig loops;
  DenseConfig dense;
  GpsAnchorConfig gps;
  optimization::OptimizerConfig optimizer;
  double robust_scale = 3.0;      ///< Cauchy kernel on registration constraints (Mahalanobis)
  double max_mahalanobis = 4.0;   ///< registration constraints beyond this after the solve are dropped
  /// Rescale the registration and odometry covariances so that their residuals after
  /// the solve match their claimed uncertainty (robust variance component estimation:
  /// median squared Mahalanobis distance = median of chi-square with 3 dof).
  bool calibrate_covariances = true;
  int calibration_rounds = 3;
  bool odometry_constraints = true;    ///< keep consecutive frames tied where registration fails
};

/// Progress of a long stage: (stage name, done, total).
using ProgressCallback = std::function<void(const std::string&, std::size_t, std::size_t)>;

struct ConstraintCounts {
  std::size_t tried = 0;
  std::size_t kept = 0;
};

struct StageTime {
  std::string name;
  double seconds = 0.0;
};

/// An edge of the final network, for pictures and reports.
struct NetworkEdge {
  int from = 0, to = 0;
  enum class Kind { kSequential, kOdometry, kLoop, kDense, kGps } kind = Kind::kSequential;
};

struct MappingResult {
  bool ok = false;
  std::string message;              ///< why not ok
  bool georeferenced = false;       ///< GPS anchored the map
  GpsAlignment initial_alignment;   ///< odometry -> map from the entry window
  std::vector<Pose2> initial_poses;  ///< dead reckoning in the map frame
  std::vector<Pose2> poses;          ///< optimised
  std::vector<Eigen::Matrix3d> covariances;
  ConstraintCounts sequential, loops, dense;
  std::size_t loops_unconfirmed = 0;  ///< large-correction closures no other closure confirmed
  std::size_t correlative_searches = 0;
  std::size_t correlative_found = 0;
  std::size_t outliers_dropped = 0;  ///< registration constraints the final solve contradicted
  double registration_scale = 1.0;  ///< final covariance factor of the registration constraints
  double odometry_scale = 1.0;      ///< and of the odometry constraints
  std::size_t incremental_solves = 0;
  GpsConstraintStats gps;
  std::size_t gps_outliers = 0;  ///< fixes inconsistent with their window's odometry track
  optimization::OptimizationResult final_solve;  ///< rounds, chi2, status
  std::vector<NetworkEdge> edges;
  std::vector<StageTime> times;
};

MappingResult build_map(const std::vector<KeyFrame>& frames, const std::vector<GpsObservation>& gps,
                        const MappingConfig& config, const ProgressCallback& progress = {});

}  // namespace umbra::mapping
