#pragma once
// "Never a silently wrong map": a map may be worse after a fault, but it must say so.
// Every frame's position error against the truth, per map axis, is compared with the
// frame's own 1-sigma from the mapper's covariance (the poses CSV's sigma_x, sigma_y),
// with a floor of kSigmaFloor_m for what the truth and the float32 map resolve.
#include <cmath>
#include <map>
#include <string>

#include "core/timed_pose.hpp"
#include "faults/fault_support.hpp"
#include "geo/local_frame.hpp"
#include "io/pose_file.hpp"

namespace umbra::faults {

inline constexpr double kSigmaFloor_m = 0.05;
/// Worse than this many sigmas on an axis is a gross inconsistency (p < 1e-6 per frame
/// for a Gaussian error): the map claims a precision it does not have.
inline constexpr double kMaxSigmas = 5.0;

struct Consistency {
  long frames = 0;         ///< frames compared with the truth
  double worst_sigmas = 0.0;
  double worst_time_s = 0.0, worst_error_m = 0.0, worst_sigma_m = 0.0;
  double max_sigma_m = 0.0;  ///< the largest sigma the map states for any frame
};

inline Consistency frame_consistency(const std::string& frames_csv, const std::string& truth_tum,
                                     const std::string& origin_file) {
  const io::PoseTable table = io::read_pose_csv(frames_csv);
  int sx = -1, sy = -1;
  for (std::size_t c = 0; c < table.extra_columns.size(); ++c) {
    if (table.extra_columns[c] == "sigma_x") sx = static_cast<int>(c);
    if (table.extra_columns[c] == "sigma_y") sy = static_cast<int>(c);
  }
  if (sx < 0 || sy < 0) throw std::runtime_error(frames_csv + ": no sigma_x / sigma_y columns");
  std::map<long long, Pose2> truth;
  for (const auto& p : io::read_tum(truth_tum)) truth[std::llround(p.timestamp_s * 1e3)] = p.pose;
  const geo::LocalFrame frame(io::read_origin(origin_file));
  Consistency c;
  for (const auto& row : table.rows) {
    const auto it = truth.find(std::llround(row.timestamp_s * 1e3));
    if (it == truth.end()) continue;
    ++c.frames;
    const Eigen::Vector3d enu = frame.to_enu({row.latitude_deg, row.longitude_deg, 0.0});
    const double sigma[2] = {std::stod(row.extra[static_cast<std::size_t>(sx)]),
                             std::stod(row.extra[static_cast<std::size_t>(sy)])};
    const double error[2] = {enu.x() - it->second.x, enu.y() - it->second.y};
    for (int a = 0; a < 2; ++a) {
      const double s = std::hypot(sigma[a], kSigmaFloor_m);
      c.max_sigma_m = std::max(c.max_sigma_m, sigma[a]);
      if (std::abs(error[a]) / s > c.worst_sigmas)
        c.worst_sigmas = std::abs(error[a]) / s, c.worst_time_s = row.timestamp_s, c.worst_error_m = error[a],
        c.worst_sigma_m = sigma[a];
    }
  }
  return c;
}

inline std::string describe(const Consistency& c) {
  char buf[240];
  std::snprintf(buf, sizeof buf,
                "%ld frames, worst %.2f sigma (error %.3f m against a stated sigma %.3f m at t=%.1f s), largest "
                "stated sigma %.3f m",
                c.frames, c.worst_sigmas, c.worst_error_m, c.worst_sigma_m, c.worst_time_s, c.max_sigma_m);
  return buf;
}

}  // namespace umbra::faults
