#pragma once
// Yang et al. 2011, section 4.2, map matching based localization:
//  1. project the reference frame S_ref to the predicted pose (S*_ref);
//  2. match the current scan S_cur with S*_ref by the robust ICP of section 2, its
//     prior the prediction and its uncertainty;
//  3. the measured pose, eq. (6): X* = X_pred (+) (tx, ty, tr).
// The projection is done through ICP's initial guess: registering S_cur against S_ref
// from the guess X_ref^-1 X_pred is the same problem as registering it against S*_ref
// from the identity, and lets every map frame keep one search tree built at load time.
// The reference is the frame whose scan centre is nearest (frame_index.hpp), with its
// neighbours along the drive (submap.hpp: built at load time, one search tree each); when the
// match does not verify (ICP untrusted, or too little of the scan explained), the next
// nearest frames are tried. Up to fuse_frames verified matches of the same scan (against
// different frames) are combined: the ones that agree with each other are averaged,
// so one frame's pose error or one wrong ICP minimum weighs
// less, and a match the others contradict is dropped. A match whose ICP covariance leaves
// a direction unconstrained (a frame inside a tunnel: about 100 m along the axis, the
// pose kept at the prediction there) says nothing along it: matches are compared only in
// the directions both constrain, and the combination's covariance, the members'
// averaged, leaves that direction unconstrained too (filter/pose_measurement.hpp then
// keeps it out of the UKF update).
#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "core/map.hpp"
#include "localization/frame_index.hpp"
#include "localization/submap.hpp"
#include "registration/icp.hpp"

namespace umbra::localization {

/// The mapper's robust ICP, stopping once a step is below 0.5 mm and 0.05 mrad (the
/// mapper: 0.1 mm, 0.01 mrad), well below its sigma floors (5 mm, 0.5 mrad): 18 % fewer
/// iterations per match on belgioioso (8.4 -> 6.9), 16 % less CPU per scan.
registration::IcpConfig per_scan_icp_config();

struct MapMatcherConfig {
  registration::IcpConfig icp = per_scan_icp_config();
  int candidate_frames = 5;        ///< frames tried at most per scan, nearest first
  /// Verified matches combined per scan at most. 2: with submaps (below) neighbouring
  /// candidates' references share most of their points, and a third match cost belgioioso
  /// 0.65 -> 0.95 ms of CPU per scan (median) for 0.000-0.004 m on the real drives.
  int fuse_frames = 2;
  /// Verified matches of one scan agree when their poses differ by less than this.
  double consistency_translation_m = 0.2;
  double consistency_rotation_rad = 0.035;
  /// No frame's scan centre this close to the scan's: no candidate (the scan is not
  /// matched); no frame's position this close to the predicted one: outside the map.
  double max_centre_distance_m = 15.0;
  double min_inlier_ratio = 0.3;   ///< a match explaining less of the scan is not verified
  /// A direction of a match's covariance with a 1-sigma above this is unconstrained
  /// (ICP reports registration::IcpConfig::unconstrained_sigma_m there): it is left out
  /// of comparisons between matches and of the UKF update (filter/pose_measurement.hpp).
  double unobserved_sigma_m = 10.0;
  /// The ICP prior comes from the predicted covariance, kept within these bounds: a
  /// floor so map noise does not fail the prediction test, a cap so a lost filter does
  /// not open the correspondence gates wide (the correlative search handles that).
  double min_prior_sigma_translation_m = 0.10;
  double min_prior_sigma_rotation_rad = 0.02;
  double max_prior_sigma_translation_m = 1.0;
  double max_prior_sigma_rotation_rad = 0.2;
  /// Each frame's reference holds its neighbours along the drive too (submap.hpp).
  SubmapConfig submap;
};

struct MapMatch {
  bool attempted = false;  ///< a frame was in reach and the scan had points
  bool verified = false;   ///< ICP trusted and min_inlier_ratio reached
  int frame_index = -1;    ///< into the map's frames (-1: none); the reference of a combination
  std::uint32_t frame_id = 0;
  int frames_tried = 0;
  int frames_fused = 0;    ///< verified matches combined into pose (0 when not verified)
  int frames_rejected = 0;  ///< verified matches dropped for disagreeing with the others
  /// Mean map covariance of the combined frames' poses (map frame).
  Eigen::Matrix3d frame_covariance = Eigen::Matrix3d::Zero();
  Pose2 pose;  ///< eq. (6), map frame
  /// ICP covariance of pose, map frame (of a combination: the mean of its members',
  /// weighted as the pose, as they share the current scan's noise).
  Eigen::Matrix3d covariance = Eigen::Matrix3d::Identity();
  Pose2 correction;       ///< (tx, ty, tr): the match seen from the predicted pose
  int inliers = 0;        ///< final pairs within the ICP inlier distance
  registration::IcpResult icp;
};

class MapMatcher {
 public:
  /// Builds a search tree per map frame and the frame index (the map's load-time work).
  MapMatcher(const Map& map, const MapMatcherConfig& config);

  const MapMatcherConfig& config() const { return config_; }
  std::size_t size() const { return poses_.size(); }
  const FrameIndex& index() const { return index_; }
  const Pose2& frame_pose(int frame) const { return poses_[static_cast<std::size_t>(frame)]; }
  /// The map's covariance of the frame's pose (zero for maps built from given poses).
  const Eigen::Matrix3d& frame_covariance(int frame) const { return covariances_[static_cast<std::size_t>(frame)]; }
  std::uint32_t frame_id(int frame) const { return ids_[static_cast<std::size_t>(frame)]; }
  const registration::ReferenceScan& reference(int frame) const { return references_[static_cast<std::size_t>(frame)]; }
  std::size_t point_count() const { return points_; }

  /// Frames to try for `scan` at `predicted`, nearest scan centre first.
  std::vector<FrameCandidate> candidates(const ScanPoints& scan, const Pose2& predicted) const;
  /// The predicted position is within max_centre_distance_m of some frame's position (no
  /// candidate for one scan alone is no sign of having left the map).
  bool in_map(const Pose2& predicted) const { return index_.within(predicted.translation(), config_.max_centre_distance_m); }

  /// The ICP prior for a prediction with covariance `predicted_covariance` (bounded).
  registration::IcpPrior prior(const Pose2& predicted, const Eigen::Matrix3d& predicted_covariance) const;

  /// Matches against the candidates in order until fuse_frames verify, and combines
  /// those (see above); with none verified, returns the match that explained most of
  /// the scan (not verified). `attempted` is false when no frame is in reach or the
  /// scan is empty.
  MapMatch match(const ScanPoints& scan, const Pose2& predicted, const Eigen::Matrix3d& predicted_covariance) const;
  MapMatch match(const ScanPoints& scan, const std::vector<FrameCandidate>& candidates,
                 const registration::IcpPrior& prior) const;
  /// The same with another verification threshold and number of matches to combine (the
  /// recovery's: stricter, and as many agreeing frames as it needs).
  MapMatch match(const ScanPoints& scan, const std::vector<FrameCandidate>& candidates,
                 const registration::IcpPrior& prior, double min_inlier_ratio, int fuse_frames) const;

  /// One ICP against one frame; `prior.guess` is the predicted pose in the map frame.
  /// `min_inlier_ratio` decides `verified`.
  MapMatch match_frame(int frame, const ScanPoints& scan, const registration::IcpPrior& prior,
                       double min_inlier_ratio) const;

 private:
  MapMatcherConfig config_;
  std::vector<registration::ReferenceScan> references_;
  std::vector<Pose2> poses_;
  std::vector<Eigen::Matrix3d> covariances_;
  std::vector<std::uint32_t> ids_;
  FrameIndex index_;
  std::size_t points_ = 0;
};

/// Combines verified matches of one scan: the largest group agreeing with one member
/// (ties: the higher inlier ratio) is averaged about that member, each weighted by the
/// share of the scan it explains; two members agree when their poses differ by less than
/// the tolerances in the directions both constrain. The covariances are averaged with
/// the same weights (an upper bound for estimates from one scan; along a direction one
/// member leaves unconstrained the result stays of the order of ICP's unconstrained
/// sigma, so it stays unconstrained). `config` gives the
/// tolerances and the unobserved threshold; `predicted` is the pose the corrections are
/// relative to.
MapMatch combine_matches(const std::vector<MapMatch>& verified, const Pose2& predicted, const MapMatcherConfig& config);

/// Covariance of (x, y, heading) of a pose given in the frame `frame`, expressed in the
/// parent frame: G C G^T with G = diag(R(frame.heading), 1).
Eigen::Matrix3d covariance_in_parent(const Pose2& frame, const Eigen::Matrix3d& covariance);

}  // namespace umbra::localization
