#pragma once
// The online localizer of Yang et al. 2011, section 4, scan by scan and without
// look-ahead:
//   predict (eq. (5), the UKF's process model eq. (7)) -> preprocess the scan as the
//   mapper does (section 3.2) -> pick the map frame by scan centre (section 4.2) ->
//   robust ICP against it, measured pose eq. (6) -> fuse in the UKF (eq. (8)) with the
//   ICP covariance as measurement noise (very large when section 2's trust tests fail),
//   gated by the Mahalanobis distance of the innovation.
// The UKF also estimates the odometry's scale and heading bias per metre
// (filter/calibrated_ukf.hpp): observable while matches constrain the pose, they keep
// the prediction right, and their uncertainty keeps the reported sigma honest, where
// the map constrains a direction no more (a tunnel's axis). Each match enters the
// update only in the directions its covariance constrains (filter/pose_measurement.hpp).
// Where tracking ICP does not verify (the prediction a few degrees or a metre off after
// some coasting), a correlative search over the prediction's uncertainty, refined by ICP,
// gives the scan's match instead (tracking_search.hpp); it is fused as any match.
// Status per scan: `matched` (a verified match was fused), `odometry` (coasting, the
// covariance growing), `lost` (no accepted match for lost_after_scans scans, the
// position uncertainty above lost_sigma_m, or no map frame's position within reach of the
// predicted one: a scan without a candidate frame is only not matched). The position
// uncertainty of that test leaves out the directions the scan's fused match could not
// constrain: in a tunnel the sigma along the axis grows with the distance, honestly,
// while matching across it goes on; the search could not do better there.
// Two modes: tracking (the above) and searching. The localizer searches from its start
// until the first verified match, and whenever lost: each scan runs one step of the
// widening correlative search about the dead-reckoned prediction (recovery.hpp) instead
// of tracking ICP; once its widest window has failed, every other searching scan goes to
// a search over the whole map (map_wide_search.hpp) instead. (After a first verified
// match, a lost filter first tries tracking ICP, and fuses its match if the position sigma across the directions the match constrains
// is within lost_sigma_m: coasting through an unmapped or featureless stretch ends as
// soon as a match passes the gate). A verified hit that the prediction's uncertainty explains (inside the gate) is
// fused as any match. A hit beyond it (a jump: kidnapped, or lost for
// long) resets the filter there and tracking resumes on probation: confirm_scans
// matchable scans must verify, fuse and explain as much of the scan as a re-acquisition
// must (recovery.min_inlier_ratio) before the status says `matched`; after more than
// probation_max_misses scans that do not, the filter returns to the dead-reckoned
// estimate it had before the jump (propagated meanwhile) and the search goes on. Places that look
// alike (a building's repeated rooms, corridors crossing at right angles) can give a
// verified single-scan hit; they rarely survive several scans of motion.
// Both searches are spread over scans: a scan builds the map's likelihood grid about the
// search (kept while it covers the next ones, search_grid.hpp), or searches one window
// or heading part, or verifies the last scan's hit, never more than one of these, so
// the latency of a searching scan stays that of one piece.
// Scans that cannot be matched (NaN ranges, no returns, too few points) only predict; a
// scan whose time does not advance is dropped and changes nothing.
// A start that knows the position but not the heading (initialize_position: GPS fixes
// before the heading fit is ready, an explicit position without heading) reports
// `initializing`: the position (updated by each new fix, update_position) with the
// heading unknown (heading_search.hpp's wide sigma), while each scan searches one part
// of the heading circle about that position. A hit that verifies restarts the filter
// there on probation; the next confirm_scans matchable scans must verify as after a
// jump (a fix far from the estimate fails it too), and the status stays `initializing`
// until they have; a hit that is not confirmed returns to the heading search.
// Item 3 of issue 9: the reported covariance adds the matched map frame's own
// covariance (the last fused match's, from the map) to the filter's: the vehicle is not
// told it is surer of its place than the map is (the filter's own covariance, which the
// lost test uses, is relative to the map).
#include <Eigen/Core>
#include <cstdint>
#include <memory>

#include "core/map.hpp"
#include "core/sensor_data.hpp"
#include "filter/calibrated_ukf.hpp"
#include "filter/motion_model.hpp"
#include "filter/odometry_calibration.hpp"
#include "filter/pose_measurement.hpp"
#include "filter/unscented.hpp"
#include "localization/heading_search.hpp"
#include "localization/map_cloud.hpp"
#include "localization/map_matcher.hpp"
#include "localization/map_wide_search.hpp"
#include "localization/process_model.hpp"
#include "localization/recovery.hpp"
#include "localization/tracking_search.hpp"
#include "scan/preprocess.hpp"

namespace umbra::localization {

enum class LocalizationStatus { kMatched, kOdometry, kLost, kInitializing };
/// "matched" / "odometry" / "lost" / "initializing".
const char* to_string(LocalizationStatus status);

struct LocalizerConfig {
  scan::PreprocessConfig scan;  ///< the mapper's preprocessing, same defaults
  ProcessModel process_model = ProcessModel::kRelativePose;  ///< see process_model.hpp
  filter::MotionNoiseConfig motion;
  filter::UkfConfig ukf;
  filter::OdometryCalibrationConfig calibration;  ///< the odometry errors the UKF estimates
  MapMatcherConfig matcher;
  RecoveryConfig recovery;
  MapWideConfig map_wide;  ///< the recovery over the whole map once lost for long
  HeadingSearchConfig heading_search;  ///< a start without a heading
  /// The ICP covariance is optimistic (correlated residuals, map errors): it is
  /// multiplied by this to become the UKF's measurement noise.
  double measurement_covariance_scale = 4.0;
  /// Uncertainty of a map frame's pose, added to every match's measurement noise with
  /// the frame's own covariance from the map: a match can be no better than the frame
  /// it was made against (maps from surveyed or SLAM poses carry a few cm and tenths of
  /// a degree of error per frame).
  double map_sigma_translation_m = 0.03;
  double map_sigma_rotation_rad = 0.006;
  /// Measurement noise of an untrusted match (section 2's tests failed): very large.
  double untrusted_sigma_m = 1000.0;
  double untrusted_sigma_rad = 1000.0;
  /// A match constraining a position direction along which the prediction's 1-sigma is
  /// above new_direction_sigma_m (a tunnel's axis after a long coast) and moving the
  /// estimate along it by more than new_direction_max_sigmas of that sigma must have
  /// been agreed by new_direction_min_frames frames, or that direction is left out (its
  /// variance raised above the unobserved level): one frame's ICP minimum far out in a
  /// wide prediction is likely one of several there, and its covariance (the curvature
  /// at that minimum) says nothing of the others (a tunnel exit: 1.3 m wrong at 1.4 cm
  /// sigma, 2.5 predicted sigmas out). Matches near the prediction (a lamp niche seen
  /// where the filter expects it) are fused as always.
  double new_direction_sigma_m = 0.25;
  double new_direction_max_sigmas = 2.0;
  int new_direction_min_frames = 2;
  int lost_after_scans = 25;       ///< scans without an accepted match before `lost`
  double lost_sigma_m = 1.0;       ///< position 1-sigma (major axis) above this: `lost`
  double max_invalid_beam_ratio = 0.0;  ///< a scan with more NaN / invalid beams is not matched
  int min_scan_points = 20;        ///< preprocessed points needed to match
  int confirm_scans = 3;           ///< matchable scans that must confirm a re-acquisition jump
  int probation_max_misses = 1;    ///< scans that fail to confirm it, at most
  /// Where tracking ICP does not verify: a correlative search over the prediction's
  /// uncertainty, refined by ICP (tracking_search.hpp).
  TrackingSearchConfig tracking_search;
};

struct ScanResult {
  bool initialized = false;  ///< false: the localizer had no start yet, nothing else is valid
  double timestamp_s = 0.0;
  Pose2 pose;  ///< fused estimate, map frame
  Eigen::Matrix3d covariance = Eigen::Matrix3d::Zero();  ///< of pose
  filter::OdometryCalibration calibration;  ///< the estimated odometry scale and heading bias
  /// Directions of the fused match that entered the update (3: all; 2: e.g. a tunnel,
  /// across the axis and in heading; 0: nothing fused).
  int observed_dimensions = 0;
  /// Position 1-sigma without the directions this scan's fused match left unconstrained
  /// (all of it when nothing was fused): the one the lost test uses, m.
  double constrained_sigma_m = 0.0;
  LocalizationStatus status = LocalizationStatus::kLost;
  bool dropped = false;       ///< time did not advance: the scan was ignored, the estimate unchanged
  bool scan_skipped = false;  ///< unusable for matching (invalid ranges, no returns, too few points)
  bool outside_map = false;   ///< no map frame centre within reach
  bool matched = false;       ///< a verified map match this scan
  bool fused = false;         ///< the UKF accepted it (or the recovery reset the filter to it)
  bool gated = false;         ///< a verified match the Mahalanobis gate rejected
  bool searching = false;     ///< the scan was handled in searching mode
  bool searched = false;      ///< a correlative recovery search ran
  double search_window_m = 0.0;  ///< its translation half-width
  double search_score = 0.0;     ///< its best score (0..1; 0 when nothing found)
  bool map_wide = false;      ///< the search was a piece of the map-wide search (map_wide_search.hpp)
  bool recovered = false;     ///< the recovery re-acquired the map this scan
  bool heading_search = false;  ///< the scan was handled by the heading search of a start without heading
  bool on_probation = false;  ///< after a re-acquisition jump, not yet confirmed
  bool probation_failed = false;  ///< a jump was not confirmed: back to dead reckoning
  int frame_id = -1;          ///< map frame matched against (-1: none)
  int frames_tried = 0;
  int frames_fused = 0;       ///< verified matches of this scan combined (matcher)
  int icp_inliers = 0;
  int icp_correspondences = 0;
  unsigned icp_trust_failures = 0;  ///< registration::TrustFailure bits of the match
  int icp_iterations = 0;
  double inlier_ratio = 0.0;
  double mahalanobis2 = 0.0;
  int scan_points = 0;        ///< after preprocessing
  Pose2 predicted;            ///< eq. (5) prediction before the update
  /// The raw map-matching pose, eq. (6), of this scan when the match verified (the
  /// "without UKF" measurement); otherwise the prediction.
  Pose2 map_match_pose;
  bool map_match_valid = false;
  bool tracking_searched = false;  ///< tracking ICP did not verify: the tracking search ran
  bool tracking_found = false;     ///< ... and its refined hit verified
};

struct LocalizerStats {
  std::uint64_t scans = 0;
  std::uint64_t dropped = 0;
  std::uint64_t skipped = 0;
  std::uint64_t outside_map = 0;
  std::uint64_t matched = 0, odometry = 0, lost = 0, initializing = 0;
  std::uint64_t gated = 0;
  std::uint64_t searches = 0, recoveries = 0, jumps_confirmed = 0, jumps_rejected = 0;
  std::uint64_t map_wide_searches = 0, map_wide_recoveries = 0;  ///< of the searches and recoveries: map-wide ones
  std::uint64_t heading_hits = 0, heading_rejected = 0;  ///< heading-search hits, and those not confirmed
  std::uint64_t numerical_failures = 0;
  std::uint64_t tracking_searches = 0, tracking_hits = 0;  ///< tracking searches, and those whose hit verified
};

class Localizer {
 public:
  /// Builds the matcher's per-frame search trees and the frame index (load-time work).
  Localizer(const Map& map, const LocalizerConfig& config);

  void set_mounting(const SensorMounting& mounting) { mounting_ = mounting; }
  /// Starts at `pose` (map frame) with `covariance`, the vehicle's pose when the
  /// odometry read `odometry`. The next scans predict from that reading. The first
  /// verified match is still searched for (kidnapped starts recover).
  void initialize(const Pose2& pose, const Eigen::Matrix3d& covariance, const Pose2& odometry);
  bool initialized() const { return initialized_; }
  /// Starts at `position` (map frame, 1-sigma `sigma_m`) with the heading unknown, the
  /// robot's position when the odometry read `odometry`: status `initializing` until a
  /// heading search hit is confirmed. Builds the map grid about the position (a few ms,
  /// once), so the first scan already searches.
  void initialize_position(const Eigen::Vector2d& position, double sigma_m, const Pose2& odometry);
  /// A newer position (a GPS fix) while initializing: the heading search's anchor, or,
  /// on probation, a check of the hit (a fix beyond heading_search.fix_gate_sigmas fails it).
  void update_position(const Eigen::Vector2d& position, double sigma_m, const Pose2& odometry);
  /// While the heading is unknown, a guess of it (map heading = odometry heading +
  /// offset_rad, e.g. a tentative GPS fit): reported, and searched first.
  void set_heading_guess(double offset_rad) {
    if (heading_unknown_) heading_search_.set_heading_guess(offset_rad);
  }
  /// Started without a heading, and not yet confirmed.
  bool initializing() const { return initialized_ && (heading_unknown_ || initial_probation_); }

  /// One scan with the odometry pose at its time.
  ScanResult process(const LaserScan& scan, const Pose2& odometry);

  /// The last scan's preprocessed points (robot frame) and whether they were usable.
  const ScanPoints& last_points() const { return points_; }
  bool last_points_usable() const { return points_usable_; }
  const MapMatcher& matcher() const { return *matcher_; }
  const LocalizerStats& stats() const { return stats_; }
  const LocalizerConfig& config() const { return config_; }
  const filter::CalibratedUkf& filter() const { return ukf_; }

 private:
  void predict(const Pose2& odometry);
  bool usable(const scan::PreprocessResult& pre) const;
  void fuse(const MapMatch& m, double max_sigma_m, ScanResult* r);
  void track(double max_sigma_m, ScanResult* r);
  void search(ScanResult* r);
  void restart_search();
  bool map_wide_due();
  RecoveryAttempt map_wide_piece(ScanResult* r);
  void search_heading(const Pose2& odometry, ScanResult* r);
  void record(const MapMatch& m, ScanResult* r);
  void back_to_heading_search();
  void finish(const Pose2& odometry, ScanResult* r);
  void finish_tracking(ScanResult* r);

  LocalizerConfig config_;
  std::unique_ptr<MapMatcher> matcher_;
  MapCloud cloud_;
  SearchGrid grid_;  ///< the map grid the recovery and the heading search share (one runs per scan)
  Recovery recovery_;
  MapWideSearch map_wide_;
  SearchGrid map_wide_grid_;  ///< the map-wide search's grid (its own resolution)
  long map_wide_turns_ = 0;  ///< searching scans since the map-wide search became due
  HeadingSearch heading_search_;
  bool heading_unknown_ = false;    ///< started by position alone, no hit yet
  bool initial_probation_ = false;  ///< the probation pending is that of a heading-search hit
  Eigen::Matrix3d map_covariance_ = Eigen::Matrix3d::Zero();  ///< the last fused match's frame covariance
  SensorMounting mounting_;
  filter::CalibratedUkf ukf_;
  bool initialized_ = false;
  bool searching_ = true;  ///< not verified since the start, or lost
  bool verified_once_ = false;  ///< a match was confirmed since the start
  int probation_left_ = 0;  ///< scans still to confirm a re-acquisition jump (0: none pending)
  int probation_misses_ = 0;
  filter::CalibratedUkf fallback_;  ///< the dead-reckoned filter from before the jump
  filter::ObservedPose scan_observed_;  ///< what the current scan's fused match constrained
  bool has_time_ = false;
  double last_time_s_ = 0.0;
  Pose2 last_odometry_;
  int since_accepted_ = 0;
  ScanResult last_;
  ScanPoints points_;
  bool points_usable_ = false;
  LocalizerStats stats_;
};

/// The UKF's measurement noise for a match (map frame): a verified match's ICP
/// covariance times measurement_covariance_scale plus its frames' (mean) covariance and
/// the map floor, not divided by the frames combined (neighbouring frames share their
/// error); an untrusted match's untrusted_sigma_m / _rad. Every term is added: no
/// direction's variance is ever below the ICP's, so an unconstrained direction stays
/// unconstrained.
Eigen::Matrix3d measurement_noise(const MapMatch& match, const LocalizerConfig& config);

/// `noise` (a verified match's measurement noise) with each position direction it
/// constrains (eigen-directions of its position block, 1-sigma below
/// matcher.unobserved_sigma_m) raised above the unobserved level where the prediction's
/// 1-sigma along it (`predicted`, the covariance of `prediction`) is above
/// new_direction_sigma_m, the match moves the estimate along it by more than
/// new_direction_max_sigmas of that sigma, and it combined fewer than
/// new_direction_min_frames frames. Other directions are unchanged.
Eigen::Matrix3d guard_new_directions(const MapMatch& match, const Eigen::Matrix3d& noise, const Pose2& prediction,
                                     const Eigen::Matrix3d& predicted, const LocalizerConfig& config);

}  // namespace umbra::localization
