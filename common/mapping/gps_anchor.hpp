#pragma once
// Yang et al. 2011, section 3.4, "constraint from GPS data": the fixes recorded at the
// entrance and exit of the GPS-blocked area tie the map to the world.
//  - mode "fixes": every accepted fix is an absolute position constraint on the map
//    frame nearest in time, through the odometry from that frame to the fix's time;
//  - mode "poses": the entry and exit windows each give a pose (x, y, heading) of one
//    frame by a rigid fit of the odometry track to the fixes, and each anchors that
//    frame absolutely;
//  - mode "paper" (the paper's form): the entry pose anchors absolutely and the
//    relation between the entry and exit poses, eq. (3) T = g(X_0, X_n), constrains
//    them relatively, eq. (4). The relation inherits the entry's heading error times
//    the distance to the exit, so a far exit is held more loosely than in "poses".
// The entry window also gives the initial alignment of the odometry frame to the map.
#include <Eigen/Core>
#include <string>
#include <vector>

#include "core/pose2.hpp"
#include "mapping/keyframes.hpp"
#include "optimization/pose_graph.hpp"

namespace umbra::mapping {

/// One accepted GPS fix in the map frame, with the odometry pose at its time.
struct GpsObservation {
  double timestamp_s = 0.0;
  Eigen::Vector2d position_m = Eigen::Vector2d::Zero();     ///< map frame east, north
  Eigen::Matrix2d covariance = Eigen::Matrix2d::Identity();  ///< m^2
  Pose2 odometry;  ///< robot pose in the odometry frame at the fix's time
  int drive = 0;   ///< the drive (KeyFrame::drive) whose odometry this is
};

struct GpsAnchorConfig {
  std::string mode = "fixes";  ///< "fixes", "poses" or "paper"
  Eigen::Vector2d antenna_in_robot_m = Eigen::Vector2d::Zero();
  double max_time_to_frame_s = 2.5;  ///< a fix farther in time from every frame is unused
  double window_gap_s = 20.0;        ///< fixes further apart than this start a new window
  double min_window_extent_m = 2.0;  ///< a window must span this much for a heading
  /// Multipath can shift a fix by tens of metres with a normal quality flag. Within a
  /// window the fixes must agree with the odometry track up to one rigid motion: a
  /// RANSAC fit keeps the fixes within max(outlier_sigmas * sigma, min_outlier_m).
  double outlier_sigmas = 5.0;
  double min_outlier_m = 0.5;
  /// Cauchy kernel on the GPS constraints (a last resort after the RANSAC test), 0: none.
  /// The kernel measures a fix against the chain: where the chain has drifted far (a
  /// featureless tunnel) it takes the weight of the whole window that should correct the
  /// drift (simulated tunnel, seed 1, one ICP setting: 15.8 m RMSE with it, 2.4 m without).
  /// Without it the city loop's three drives in one run gave 441 more visitors to the
  /// frame budget's thin rule (CPU 4.5x one drive, limit 4x): kept on until that is mended.
  double robust_scale = 10.0;
};

/// Fixes of `gps` consistent with their window's odometry track; *rejected counts the rest.
std::vector<GpsObservation> reject_gps_outliers(const std::vector<GpsObservation>& gps, const GpsAnchorConfig& config,
                                                std::size_t* rejected);

/// A run of consecutive fixes (indices into the observations).
struct GpsWindow {
  std::size_t begin = 0, end = 0;
};
std::vector<GpsWindow> split_windows(const std::vector<GpsObservation>& gps, double gap_s);

/// Odometry-to-map transform from one window: map = transform (+) odometry.
struct GpsAlignment {
  bool ok = false;
  Pose2 odometry_to_map;
  std::size_t fixes = 0;
  double rms_m = 0.0;
};
GpsAlignment align_odometry(const std::vector<GpsObservation>& gps, const GpsWindow& window,
                            const GpsAnchorConfig& config);

/// Index of the frame nearest in time to t, or -1 when none is within max_dt_s.
int nearest_frame(const std::vector<KeyFrame>& frames, double t, double max_dt_s);
/// The same among the first `limit` frames only.
int nearest_frame(const std::vector<KeyFrame>& frames, std::size_t limit, double t, double max_dt_s);

struct GpsConstraintStats {
  std::size_t fixes_used = 0;
  std::size_t fixes_unmatched = 0;  ///< no frame close enough in time
  std::size_t windows = 0;
  std::size_t pose_priors = 0;
  std::size_t relative = 0;
};

/// Adds the GPS constraints of `mode` for frames [0, frame_limit) to the graph.
GpsConstraintStats add_gps_constraints(const std::vector<KeyFrame>& frames, const std::vector<GpsObservation>& gps,
                                       const GpsAnchorConfig& config, std::size_t frame_limit,
                                       optimization::PoseGraph* graph);

}  // namespace umbra::mapping
