#pragma once
// Several drives, one map (issue 11): each drive has its own odometry frame and its own
// GPS windows, so the initial alignment of Yang et al. 2011, section 3.3 (dead reckoning
// aligned by the entry window's fixes) is made per drive; the drives meet only through
// the registration links the loop closer and the dense pass find between them, and one
// global solve. Here: the drives' layout in the frame list, one timeline on which the
// time-based steps (GPS windows, the frame nearest a fix) never mix drives, the per-drive
// alignment, pose priors on frames of an earlier map, and the connectivity of the drives.
#include <Eigen/Core>
#include <string>
#include <vector>

#include "core/pose2.hpp"
#include "mapping/gps_anchor.hpp"
#include "mapping/keyframes.hpp"
#include "mapping/network.hpp"

namespace umbra::mapping {

/// The frames [begin, end) of one drive.
struct DriveSpan {
  int drive = 0;
  int begin = 0, end = 0;
};

struct DriveLayout {
  bool ok = false;
  std::string message;  ///< why not ok
  std::vector<DriveSpan> spans;  ///< one per drive 0, 1, ... in order
};

/// The frames must hold drives 0, 1, ..., D-1 in that order, each drive's frames together
/// and in strictly increasing time, and every drive at least one frame.
DriveLayout drive_layout(const std::vector<KeyFrame>& frames);

/// Per drive, the shift added to its timestamps so that the drives follow one another
/// on one timeline with at least gap_s between them.
struct DriveTimeline {
  std::vector<double> offset_s;
  double shift(int drive) const { return offset_s[static_cast<std::size_t>(drive)]; }
};
DriveTimeline make_timeline(const std::vector<KeyFrame>& frames, const std::vector<GpsObservation>& gps,
                            int drives, double gap_s);
/// The same from each drive's first and last time (its frames' and fixes'; infinity and
/// -infinity for a drive with neither).
DriveTimeline make_timeline(const std::vector<double>& first_s, const std::vector<double>& last_s, double gap_s);
/// The gap between drives on the timeline the map builder uses.
double timeline_gap_s(const GpsAnchorConfig& config);
std::vector<KeyFrame> on_timeline(const std::vector<KeyFrame>& frames, const DriveTimeline& timeline);
std::vector<GpsObservation> on_timeline(const std::vector<GpsObservation>& gps, const DriveTimeline& timeline);

/// Odometry-to-map transform of one drive (section 3.3): the rigid fit of its first GPS
/// window; with too short a window the first fix's position and the odometry heading;
/// without GPS, identity (the drive stays in its odometry frame).
struct DriveAlignment {
  bool has_gps = false;
  GpsAlignment fit;  ///< of the first window, when the drive has GPS
  Pose2 odometry_to_map;
};
/// `gps` on one timeline (windows never span two drives).
DriveAlignment align_drive(const std::vector<GpsObservation>& gps, int drive, const GpsAnchorConfig& config);

/// A pose prior on a frame: a frame of an earlier map (mapper --update) enters the network
/// with its stored pose and covariance and may move within that uncertainty.
struct FramePrior {
  int frame = 0;
  Pose2 pose;
  Eigen::Matrix3d covariance = Eigen::Matrix3d::Identity();
  /// A frame of an earlier map that stored its network (mapper --update): held by the
  /// stored `links` to earlier such frames (input frame indices; the registration's own
  /// covariances), not registered again, and a pose prior only with `anchor`.
  bool stored = false;
  bool visitor = false;  ///< a stored frame that only revisited (no scan): no map frame
  bool anchor = true;    ///< the prior enters the solve
  std::vector<Link> links = {};
};
/// The covariance a prior can use: symmetric, with every variance at least the floor
/// (a map made from a given trajectory stores zero covariances).
Eigen::Matrix3d prior_covariance(const Eigen::Matrix3d& stored, double min_sigma_m, double min_sigma_rad);

/// Which drives the registration links join (GPS is no link): connected parts of drives.
struct DriveParts {
  std::vector<std::vector<int>> parts;  ///< drive indices, the part holding drive 0 first
  std::size_t links_between = 0;        ///< links between frames of different drives
  std::vector<bool> anchored;           ///< per part: GPS or a pose prior holds it
  bool connected() const { return parts.size() <= 1; }
  /// Every part is held in the map frame (a map in parts, each by its own GPS).
  bool all_anchored() const;
};
/// `anchored_drive[d]`: drive d has GPS fixes or frames with a pose prior.
DriveParts drive_parts(const std::vector<KeyFrame>& frames, const std::vector<Link>& links,
                       const std::vector<bool>& anchored_drive, int drives);

/// "drive 2" / "drives 1 and 3" / "drives 1, 2 and 4".
std::string name_drives(const std::vector<int>& drives);

}  // namespace umbra::mapping
