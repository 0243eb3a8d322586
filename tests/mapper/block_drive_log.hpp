#pragma once
// A CARMEN log of the synthetic city block for the mapper's end-to-end tests: scans at the
// block's ground-truth poses (1 m apart, 1 cm range noise), odometry with a scale error and
// noise in its own frame, RTK fixes (2 cm) over the first and last 12 poses.
#include <filesystem>
#include <random>
#include <string>
#include <vector>

#include "geo/local_frame.hpp"
#include "io/carmen_writer.hpp"
#include "support/synthetic_world.hpp"

namespace umbra::testing {

struct BlockDriveLog {
  std::size_t poses = 0;       ///< the first this many of two laps round the block (0: all)
  unsigned noise_seed = 23;    ///< odometry and GPS noise
  unsigned scan_seed = 5000;   ///< scan k's noise seed is this + k
  double odometry_scale = 1.02;
  Pose2 odometry_start;        ///< the odometry frame's pose at the first scan
  bool gps = true;
  GeodeticPoint origin{31.2060, 121.4420, 14.0};
  std::string comment = "synthetic city block";
};

inline void write_block_drive_log(const std::filesystem::path& path, const BlockDriveLog& spec) {
  const World world = city_block_world();
  const std::vector<Pose2> laps = two_laps_around_the_block();
  const std::size_t count = spec.poses == 0 ? laps.size() : std::min(spec.poses, laps.size());
  const std::vector<Pose2> truth(laps.begin(), laps.begin() + static_cast<std::ptrdiff_t>(count));
  std::mt19937 rng(spec.noise_seed);
  std::normal_distribution<double> n(0.0, 1.0);
  LaserSpec laser;
  laser.range_noise_m = 0.01;
  const geo::LocalFrame frame(spec.origin);
  Drive d;
  Pose2 odometry = spec.odometry_start;
  const double s = spec.odometry_scale;
  for (std::size_t k = 0; k < truth.size(); ++k) {
    if (k > 0) {
      const Pose2 step = truth[k - 1].between(truth[k]);
      odometry = odometry * Pose2(s * step.x + 0.005 * n(rng), s * step.y + 0.005 * n(rng), step.heading + 0.001 * n(rng));
    }
    const double t = 100.0 + static_cast<double>(k);
    LaserScan scan = make_scan(world, truth[k], laser, spec.scan_seed + static_cast<unsigned>(k));
    scan.timestamp_s = t;
    d.scans.push_back(scan);
    OdometryReading o;
    o.timestamp_s = t;
    o.pose = odometry;
    d.odometry.push_back(o);
    if (spec.gps && (k < 12 || k + 12 >= truth.size())) {
      GpsFix f;
      f.timestamp_s = t;
      f.utc_s = t;
      const GeodeticPoint g = frame.to_geodetic(Eigen::Vector2d(truth[k].translation() + 0.02 * Eigen::Vector2d(n(rng), n(rng))));
      f.latitude_deg = g.latitude_deg, f.longitude_deg = g.longitude_deg, f.altitude_m = spec.origin.altitude_m;
      f.quality = 4, f.satellites = 12, f.hdop = 0.8;
      d.gps.push_back(f);
    }
  }
  io::write_drive(path.string(), d, spec.comment, 6);
}

}  // namespace umbra::testing
