#pragma once
// A map's self-check, without ground truth. A map is good when every place it shows
// twice (a revisit: frames far apart along the drive whose scans overlap) shows it at
// the same spot: the point-to-line residuals between revisit frames, at the map's own
// poses, then stay at the level of those between neighbouring frames, which is the
// sensor's own noise (Yang et al. 2011, section 2, eq. (6) is the same residual). A
// drifted or bent map puts the two passes apart and lifts the revisit residuals above
// that level. Also measured: the GPS residuals (map frames against the fixes that
// anchored them, in sigmas of the fixes) and the share of neighbour registrations that
// are degenerate (a corridor constrains no motion along it: the map rests on odometry
// there), and the map's own uncertainty (its frames' covariances). The thresholds are relative (to the neighbour level, to the GPS sigma), one
// default set for every drive.
#include <Eigen/Core>
#include <vector>

#include "core/map.hpp"
#include "core/self_check.hpp"
#include "mapping/gps_anchor.hpp"
#include "mapping/keyframes.hpp"

namespace umbra::mapping {

struct SelfCheckConfig {
  int neighbour_span = 3;              ///< frames up to this many apart are neighbours
  // Revisits: frames at least this far apart in sequence ...
  int revisit_min_index_gap = 10;
  /// ... and along the path, both at least revisit_min_path_m and revisit_path_ratio
  /// times their distance (the drive went away and came back, not a slow pass) ...
  double revisit_min_path_m = 20.0;
  double revisit_path_ratio = 3.0;
  double revisit_max_distance_m = 5.0;  ///< ... whose poses lie this close
  int revisit_max_per_frame = 3;        ///< nearest earlier frames, one per earlier pass
  // Residuals of one pair: every point of the later frame against the nearest point of
  // the earlier one (map frame), along that point's normal. The gate is wide so that two
  // passes a metre or two apart still count as overlapping (and show their offset)
  // instead of dropping out; the median keeps the far, wrong correspondences out.
  double correspondence_gate_m = 3.0;   ///< nearest point farther than this: no correspondence
  double max_normal_angle_deg = 45.0;   ///< normals must agree this well
  int min_correspondences = 25;         ///< fewer: the pair does not overlap
  double min_overlap = 0.3;             ///< share of the later frame's points with a correspondence
  double degeneracy_ratio = 2e-3;       ///< as registration::IcpConfig: weakest / strongest information
  // Verdict.
  int min_revisit_pairs = 10;           ///< fewer revisits: consistency not tested (noted)
  double max_revisit_ratio = 2.0;       ///< revisit median above this times the neighbour median ...
  /// ... and above the neighbour median plus this: suspect. Neighbouring frames registered to
  /// each other agree to the ICP optimum (intel: 1.4 cm, its ground truth's 2.7 cm), so a
  /// ratio alone calls a map whose revisits agree to 3 cm suspect; the ground truth's own
  /// revisits are 3.2-3.8 cm, a map bent by 2 deg of heading drift shows 10-22 cm.
  double min_revisit_excess_m = 0.03;
  /// A revisit pair above this times the neighbour median counts as inconsistent (a
  /// figure only: single pairs of a good map reach it where the passes saw different things).
  double inconsistent_pair_ratio = 4.0;
  double max_gps_normalised_rms = 3.0;  ///< RMS Mahalanobis distance of the GPS residuals
  double max_degenerate_share = 0.5;    ///< more degenerate neighbour registrations: suspect
  /// A frame whose own position sigma (sqrt of var x + var y) exceeds this: suspect. The
  /// map then cannot vouch for that frame to a metre at 2 sigma, whatever the revisits say
  /// (a stretch seen only once, or passes that drifted together, rests on its covariance).
  /// 0.5 m when the frames' covariances counted the registrations of one scan as
  /// independent; they count them as one now (mapping/covariance_calibration.hpp), which
  /// makes the largest sigma of the real drives' maps 1.1-1.6x what it was: 0.8 m keeps
  /// the verdicts those maps had.
  double max_frame_sigma_m = 0.8;
};

/// One GPS fix against the map: fix position minus the map's position for it.
struct GpsResidual {
  Eigen::Vector2d residual_m = Eigen::Vector2d::Zero();
  Eigen::Matrix2d covariance = Eigen::Matrix2d::Identity();  ///< of the fix, m^2
};

/// The self-check of the frames of `map` (poses and scans; nothing else is used).
/// `revisits`: frames of later passes that the mapper's frame budget kept out of the map
/// (mapping/frame_budget.hpp), at their final poses. They take part in the neighbour and
/// revisit residuals, in time order with the map frames, as they would had every frame been
/// kept: a map of one frame per place would otherwise show only the pairs the budget did
/// not take (passes in other directions, farther apart), whose residuals are higher.
MapSelfCheck self_check(const Map& map, const std::vector<GpsResidual>& gps, const SelfCheckConfig& config = {},
                        const std::vector<MapFrame>& revisits = {});

/// The residuals of the fixes the mapper uses (those reject_gps_outliers keeps, each on
/// the frame nearest in time within config.max_time_to_frame_s, moved to the fix's time
/// by the odometry), with `poses[k]` the map pose of `frames[k]`.
std::vector<GpsResidual> gps_residuals(const std::vector<KeyFrame>& frames, const std::vector<Pose2>& poses,
                                       const std::vector<GpsObservation>& gps, const GpsAnchorConfig& config);

}  // namespace umbra::mapping
