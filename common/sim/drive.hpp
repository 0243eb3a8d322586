#pragma once
// One simulated drive (Yang et al. 2011, section 5.1): the vehicle follows its path at
// its speed profile; the laser scans at a fixed rate (seeing the world's movers where
// they are at each scan), the odometer integrates eq. (5) with its errors, the GPS
// reports once a second, with the drive's faults. Output: the drive as a log would
// hold it, the ground truth at every scan and statistics. Deterministic for a seed.
#include <cstdint>
#include <string>
#include <vector>

#include "core/sensor_data.hpp"
#include "core/timed_pose.hpp"
#include "sim/gps_model.hpp"
#include "sim/laser_model.hpp"
#include "sim/odometry_model.hpp"
#include "sim/path.hpp"
#include "sim/world.hpp"

namespace umbra::sim {

struct DriveScenario {
  std::string name = "map";
  std::uint64_t seed_stream = 0;  ///< separates the drives of one seed (0 map, 1 localization)
  PathSpec path;
  std::vector<SpeedKnot> speed_profile{{0.0, 3.0}};
  double start_time_s = 100.0;    ///< timestamp of the first scan
  double laser_rate_hz = 3.0;
  GpsWindows gps_windows;
  std::vector<GpsFault> gps_faults;  ///< float fixes, multipath jumps, dropouts (the last that covers a fix wins)
  LaserConfig laser;
  SensorMounting mounting;        ///< laser on the robot (robot origin: middle of the rear axle)
  OdometryConfig odometry;
  GpsConfig gps;
};

/// A world file: the world and its two drives over the same area.
struct SimulationSpec {
  World world;
  DriveScenario map_drive;
  DriveScenario loc_drive;
};

struct DriveStats {
  std::size_t scans = 0;
  std::size_t gps_fixes = 0;      ///< good + float + multipath + dropout + blocked
  std::size_t gps_good = 0;       ///< nominal RTK fixes (inside a window, no fault)
  std::size_t gps_float = 0;      ///< faults: RTK float
  std::size_t gps_multipath = 0;  ///< faults: jumped position with a good-looking quality
  std::size_t gps_dropout = 0;    ///< faults: no fix
  std::size_t gps_blocked = 0;    ///< no fix: outside the windows, no fault
  double path_length_m = 0.0;
  double duration_s = 0.0;      ///< first to last scan
  double odometry_distance_m = 0.0;
  /// Dead reckoning against the truth at the last scan, with the first poses aligned.
  double dead_reckoning_end_error_m = 0.0;
  double dead_reckoning_end_heading_error_rad = 0.0;
  ScanStats beams;
};

struct SimulatedDrive {
  Drive drive;                 ///< scans (ROBOTLASER1, odometry pose filled), odometry, gps, mounting
  Trajectory ground_truth;     ///< robot pose in the map frame at every scan timestamp
  DriveStats stats;
};

/// Throws std::invalid_argument when the scenario is inconsistent (bad path, speed
/// profile, laser geometry, rates, mover or GPS fault).
SimulatedDrive simulate_drive(const World& world, const DriveScenario& scenario, std::uint64_t seed);

}  // namespace umbra::sim
