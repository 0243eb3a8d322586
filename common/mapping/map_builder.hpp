#pragma once
// The mapping pipeline of Yang et al. 2011, section 3, on frames already preprocessed:
//  1. map initialisation: odometry dead reckoning, aligned to the map frame by the GPS
//     fixes of the entry window (section 3.3);
//  2. the front end (front_end.hpp): each frame registered against a local map of the
//     recent frames and with its predecessors (section 2), the odometry between
//     consecutive frames, and the GPS constraints (section 3.4);
//  3. the loop closer (loop_closer.hpp): the network grows with every earlier map frame
//     that overlaps under the current estimate; a small closure moves the newest frames
//     onto the map (a solve of the last frames only), a confirmed large one re-optimises
//     the whole network so the next search starts from corrected poses;
//  3b. the frame budget (frame_budget.hpp): a frame that only revisits a map frame's
//     place is no map frame itself; over a place driven more often than the budget
//     allows, frames follow the drive on the map and leave no link, so the network
//     grows with the area covered, not with the hours driven;
//  4. a final pass registers every overlapping pair left, then the Lu-Milios
//     optimisation of all poses together (section 3.4), re-linearised until the update
//     vanishes, with the marginal covariance of every frame.
#include <functional>
#include <string>
#include <vector>

#include "filter/motion_model.hpp"
#include "mapping/covariance_calibration.hpp"
#include "mapping/gps_anchor.hpp"
#include "mapping/drives.hpp"
#include "mapping/frame_budget.hpp"
#include "mapping/front_end.hpp"
#include "mapping/gps_report.hpp"
#include "mapping/loop_closer.hpp"
#include "mapping/network.hpp"
#include "mapping/registration_agreement.hpp"
#include "mapping/keyframes.hpp"
#include "optimization/lu_milios.hpp"
#include "optimization/scan_adjustment.hpp"

namespace umbra::mapping {

struct MappingConfig {
  filter::MotionNoiseConfig odometry_noise;
  registration::IcpConfig icp;
  double icp_covariance_scale = 4.0;  ///< ICP covariances are optimistic; inflate before use
  SequentialConfig sequential;
  LoopClosureConfig loops;
  FrameBudgetConfig budget;
  DenseConfig dense;
  GpsAnchorConfig gps;
  optimization::OptimizerConfig optimizer;
  double robust_scale = 3.0;      ///< Cauchy kernel on registration constraints (Mahalanobis)
  double max_mahalanobis = 4.0;   ///< registration constraints beyond this after the solve are dropped
  /// The registration covariances' level from their residuals, and the registrations of
  /// one scan fused as correlated (covariance_calibration.hpp).
  CovarianceCalibrationConfig calibration;
  bool odometry_constraints = true;    ///< keep consecutive frames tied where registration fails
  /// Frames with a pose prior (an earlier map's, mapper --update): their stored poses as
  /// odometry constraints between consecutive frames.
  bool odometry_between_prior_frames = false;
  /// The solves before the final one (while closing loops, the robust, dense-pass and
  /// calibration solves) find outliers and variance factors, not the map: they stop once
  /// no pose moves more than this (the final solve converges to optimizer's tolerances).
  double working_convergence_m = 1e-4;
  double working_convergence_deg = 1e-3;
  /// After the final solve: the map frames' scans fitted to each other directly
  /// (optimization/scan_adjustment.hpp), with the GPS, the odometry and the registrations
  /// at registration_weight (0: left out: the scans carry what they summarised).
  optimization::ScanAdjustmentConfig scan_adjustment;
  double scan_adjustment_registration_weight = 0.0;
  /// ... and the odometry at this share of its information (0: left out).
  double scan_adjustment_odometry_weight = 1.0;
  /// The adjustment is undone (the map keeps the final solve's poses) when the
  /// registrations, which it leaves out, contradict it: their median Mahalanobis square
  /// against the adjusted poses above this (chi-square 3 dof: median 2.37; 0: never undone;
  /// registration_agreement.hpp).
  double scan_adjustment_max_registration_d2 = 11.0;
};

/// Frames one at a time, in build_map's order (drives 0, 1, ... in turn, each drive's
/// frames in time order): the mapper feeds a drive as it reads the log, so that a frame
/// that is no map frame is freed once the build has passed it.
class FrameFeed {
 public:
  virtual ~FrameFeed() = default;
  /// The next frame (in its drive's own time); false at the end. May throw (a log that
  /// cannot be read): the build stops with it.
  virtual bool next(KeyFrame* out) = 0;
  /// Frames expected in all, for the registration's progress (0: unknown, not reported).
  virtual std::size_t expected() const { return 0; }
};

/// The frames of a vector, copied one at a time (the build frees those it no longer needs);
/// the vector must outlive the feed.
class VectorFeed : public FrameFeed {
 public:
  explicit VectorFeed(const std::vector<KeyFrame>& frames) : frames_(frames) {}
  bool next(KeyFrame* out) override {
    if (next_ >= frames_.size()) return false;
    *out = frames_[next_++];
    return true;
  }
  std::size_t expected() const override { return frames_.size(); }

 private:
  const std::vector<KeyFrame>& frames_;
  std::size_t next_ = 0;
};

/// What a streamed build needs before its first frame: how many drives, and (several
/// drives) the timeline their frames and fixes go on (drives.hpp).
struct StreamLayout {
  int drives = 1;
  DriveTimeline timeline;
  /// Revisits (frames that are no map frame) whose scans are kept for the self-check;
  /// the scans of later ones are freed once the front end has passed them.
  std::size_t max_revisit_scans = 5000;
  /// Drives known to have no frames (an updated map's drive whose frames all only revisited
  /// its other drives' places, so that none is in the map): the frames skip their numbers,
  /// and they are no part of the drives' connectivity.
  std::vector<int> frameless_drives;
};

/// Progress of a long stage: (stage name, done, total).
using ProgressCallback = std::function<void(const std::string&, std::size_t, std::size_t)>;

struct StageTime {
  std::string name;
  double seconds = 0.0;
};

/// Where the registration stage's time went (process CPU time, s: it does not grow when
/// other programs share the core), and how many frames took each path.
struct RegistrationCosts {
  double front_end_s = 0.0;     ///< sequential registration (local map, predecessors, long links)
  double loop_closing_s = 0.0;  ///< loop candidates, correlative searches, loop ICP
  double following_s = 0.0;     ///< ghosts following the drive on the map, failed attempts included
  double global_solves_s = 0.0;  ///< whole-network solves while closing loops
  double local_solves_s = 0.0;   ///< solves of the last frames only
  std::size_t full_steps = 0;      ///< frames through the front end and the loop closer
  std::size_t follow_attempts = 0;  ///< frames after a ghost that tried to follow on the map
  std::size_t whole_for_news = 0;   ///< whole-network solves: a closure onto a place never revisited,
  std::size_t whole_for_large = 0;  ///< a confirmed large correction,
  std::size_t whole_for_gps = 0;    ///< a new GPS window
  std::size_t large_made_local = 0;  ///< large corrections of the drive's own drift, solved locally
  /// The lead into a GPS window the chain's measured uncertainty gives at the end of the
  /// registration (the path over which its sigma reaches budget.gps_lead_sigma_m, at most
  /// budget.gps_lead_m).
  double gps_lead_m = 0.0;
  /// The budget's share by the map's uncertainty (budget.thin_sigma_m): the marginals of the
  /// whole-network solves while registering (their CPU time, inside global_solves_s) and
  /// the visitors a fixed share of visits_per_frame would have made ghosts.
  double marginals_s = 0.0;
  std::size_t thin_visitors = 0;
  std::size_t marginal_solves = 0;  ///< whole-network solves whose marginals were read for the budget
};

/// One input frame's final pose: its drive, its own timestamp (before the drives'
/// timeline) and whether it holds its place in the map (a map frame) or only revisited one.
struct FinalFramePose {
  int drive = 0;
  double timestamp_s = 0.0;
  Pose2 pose;
  bool map_frame = false;
  Pose2 odometry;  ///< as the frame came in: its drive's odometry frame
};

struct MappingResult {
  bool ok = false;
  std::string message;              ///< why not ok
  bool georeferenced = false;       ///< GPS anchored the map
  GpsAlignment initial_alignment;   ///< odometry -> map from the entry window
  /// The input frames that became map frames (ascending); the others only revisited a
  /// place a map frame already holds (frame_budget.hpp). The vectors below and the
  /// edges' indices are per map frame.
  std::vector<std::size_t> map_frames;
  /// The map frames themselves (scans included, their own timestamps), per map frame.
  std::vector<KeyFrame> frames;
  /// Frames that are no map frame: their scans were freed during the build (count, bytes).
  std::size_t scans_released = 0, scan_bytes_released = 0;
  std::size_t revisits = 0;  ///< frames that only revisited a map frame's place ...
  std::size_t ghosts = 0;    ///< ... of which these left no link in the network
  std::size_t followed = 0;  ///< ghosts placed by following the drive on the map alone
  std::vector<Pose2> initial_poses;  ///< dead reckoning in the map frame
  std::vector<Pose2> poses;          ///< optimised
  std::vector<Eigen::Matrix3d> covariances;
  ConstraintCounts sequential, loops, dense;
  std::size_t loops_unconfirmed = 0;  ///< large-correction closures no other closure confirmed
  std::size_t correlative_searches = 0;
  std::size_t correlative_found = 0;
  std::size_t fallback_searches = 0;  ///< sequential matches retried by a correlative search
  std::size_t fallback_found = 0;
  double odometry_inflation = 1.0;    ///< the odometry's measured spread / its model
  std::size_t outliers_dropped = 0;  ///< registration constraints the final solve contradicted
  double registration_scale = 1.0;  ///< final covariance factor of the registration constraints
  double odometry_scale = 1.0;      ///< and of the odometry constraints
  std::size_t incremental_solves = 0;  ///< of the whole network while closing loops
  std::size_t local_solves = 0;        ///< of the last frames only
  double incremental_solve_s = 0.0, local_solve_s = 0.0;  ///< their time
  GpsConstraintStats gps;
  std::size_t gps_outliers = 0;  ///< fixes inconsistent with their window's odometry track
  GpsFitReport gps_fit;          ///< the solved map against the fixes it used
  optimization::OptimizationResult final_solve;  ///< rounds, chi2, status
  /// The registrations against the final solve's poses and against the scan adjustment's
  /// (when it ran); undone: the adjustment contradicted them and the map kept the solve's.
  RegistrationAgreement agreement_solved, agreement_adjusted;
  bool scan_adjustment_undone = false;
  std::vector<NetworkEdge> edges;
  std::vector<StageTime> times;
  RegistrationCosts costs;
  std::vector<GpsAlignment> drive_alignments;  ///< per drive, of its first GPS window
  DriveParts drive_parts;  ///< several drives: which the registration links join
  /// The input frames that only revisited (ascending) and their final poses: the self-check
  /// compares them with the map frames of their place (mapping/self_check.hpp). Only the
  /// first StreamLayout::max_revisit_scans revisits keep their scans for it (the others
  /// are freed as the build passes them): those, with their frames (scans, own timestamps).
  std::vector<std::size_t> revisit_frames;
  std::vector<Pose2> revisit_poses;
  std::vector<KeyFrame> revisit_keyframes;
  /// Every input frame's final pose, in input order (map frames and revisits alike), so
  /// that every drive can be scored, also one whose frames all revisit (mapper --all-poses).
  /// A ghost is placed again by its closures on the final poses of its map frames.
  std::vector<FinalFramePose> every_frame;
  /// Lu-Milios rounds of the whole-network solves before the final one (the robust,
  /// dense-pass and calibration solves, and while closing loops).
  std::size_t working_rounds = 0;
  /// The network the map stores for mapper --update: every link of the final solve (input
  /// frame indices, the registration's own covariances), and the frames that hold links
  /// but are no map frame (ascending input indices; MappingResult::every_frame has their
  /// poses).
  std::vector<Link> network_links;
  std::vector<std::size_t> network_visitors;
  /// MappingConfig::scan_adjustment, when enabled: what it did (the frames' covariances
  /// stay those of the final solve).
  optimization::ScanAdjustmentResult scan_adjustment;
};

MappingResult build_map(const std::vector<KeyFrame>& frames, const std::vector<GpsObservation>& gps,
                        const MappingConfig& config, const ProgressCallback& progress = {});

/// Several drives (KeyFrame::drive, GpsObservation::drive; drives.hpp) and pose priors on
/// frames of an earlier map. Each drive is aligned by its own GPS, the front end never
/// links across drives, the loop closer and the dense pass link them, and one solve
/// places all. Not ok, naming them, when drives share no place with the others and GPS
/// cannot hold every part; with GPS on every part, ok and a map in parts (drive_parts).
MappingResult build_map(const std::vector<KeyFrame>& frames, const std::vector<GpsObservation>& gps,
                        const std::vector<FramePrior>& priors, const MappingConfig& config,
                        const ProgressCallback& progress = {});

/// The same, the frames streamed from `frames` (the result is identical to the vector's),
/// `gps` (every drive's fixes, in their drives' own time) known before the first frame.
/// The frames that are no map frame are freed as the build passes them; the map frames
/// come back in MappingResult::frames.
MappingResult build_map(FrameFeed& frames, const std::vector<GpsObservation>& gps,
                        const std::vector<FramePrior>& priors, const StreamLayout& layout,
                        const MappingConfig& config, const ProgressCallback& progress = {});

}  // namespace umbra::mapping
