#pragma once
// Several drives for one map (issue 11): `mapper --log A --log B ...` and `mapper --update
// OLD --log NEW`. The frames of every drive, drive by drive (KeyFrame::drive: the 0-based
// index among the map's drives), every drive's accepted GPS fixes in one east/north frame
// about one origin, pose priors on the frames of an earlier map, and the statistics of
// every log read.
#include <string>
#include <vector>

#include "core/geodetic.hpp"
#include "core/map.hpp"
#include "mapper/frame_collector.hpp"
#include "mapping/drives.hpp"
#include "mapping/self_check.hpp"

namespace umbra::mapper {

struct DriveSet {
  std::vector<mapping::KeyFrame> frames;
  std::vector<mapping::GpsObservation> gps;   ///< about `origin`
  std::vector<mapping::FramePrior> priors;    ///< on frames of an earlier map
  bool has_origin = false;
  GeodeticPoint origin;       ///< the earlier map's, else the first drive's with GPS
  SensorMounting mounting;    ///< the earlier map's, else the first drive's
  std::vector<std::string> labels;             ///< per drive: its log (or the earlier map's label)
  std::vector<std::size_t> frames_per_drive;
  std::vector<std::size_t> fixes_per_drive;    ///< accepted fixes
  std::vector<CollectedDrive> logs;            ///< statistics of each log read (frames moved out)
  std::size_t loaded_drives = 0;               ///< drives that came from the earlier map
  bool stored_network = false;                 ///< ... held by the links it stored (map_update.hpp)
  int drives() const { return static_cast<int>(labels.size()); }
};

/// Appends a drive read from a log: its frames and fixes take the next drive index, its
/// fixes move into the set's east/north frame (unchanged when it sets the origin).
void add_drive(DriveSet* set, CollectedDrive&& drive, const std::string& label);

/// add_drive for a log's drive, with a note on stderr when its laser mounting is not the
/// set's (the map keeps the first drive's).
void add_log_drive(DriveSet* set, CollectedDrive&& drive, const std::string& log);

/// The statistics of every log read, summed, for the summary.
CollectedDrive totals(const DriveSet& set);

/// The set's fixes as the map keeps them (Map::fixes): each on the frame of its drive
/// nearest in time, with the odometry from that frame to the fix.
std::vector<MapFix> map_fixes(const DriveSet& set);

/// The GPS residuals of the self-check, each fix against the frames of its own drive.
std::vector<mapping::GpsResidual> drive_gps_residuals(const DriveSet& set, const std::vector<Pose2>& poses,
                                                      const mapping::GpsAnchorConfig& config);

}  // namespace umbra::mapper
