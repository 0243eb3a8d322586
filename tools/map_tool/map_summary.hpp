#pragma once
// What umbra-map says about a map: counts, time span, path length, extents, the
// largest pose uncertainty; and the --frames A:B selection shared by the commands.
#include <Eigen/Core>
#include <cmath>
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include "core/map.hpp"

namespace umbra::map_tool {

struct Extent {
  Eigen::Vector2d min = Eigen::Vector2d::Constant(HUGE_VAL);
  Eigen::Vector2d max = Eigen::Vector2d::Constant(-HUGE_VAL);
  bool valid() const { return min.x() <= max.x() && min.y() <= max.y(); }
  void extend(const Eigen::Vector2d& p) {
    min = min.cwiseMin(p);
    max = max.cwiseMax(p);
  }
};

struct MapSummary {
  std::size_t frames = 0;
  std::size_t points = 0;
  std::size_t min_points_per_frame = 0, max_points_per_frame = 0;
  std::uint32_t min_id = 0, max_id = 0;
  double first_timestamp_s = std::numeric_limits<double>::quiet_NaN();
  double last_timestamp_s = std::numeric_limits<double>::quiet_NaN();
  double path_length_m = 0.0;     ///< along the frame poses, in file order
  Extent frame_extent;            ///< of the frame positions, map frame
  Extent point_extent;            ///< of the points, map frame
  double largest_sigma_xy_m = 0.0;          ///< sqrt of the largest eigenvalue of a position block
  double largest_sigma_heading_rad = 0.0;
};

MapSummary summarize(const Map& map);

/// The map-frame positions of the points of `frames` (frame.pose.transform(point)).
std::vector<Eigen::Vector2d> map_points(const std::vector<const MapFrame*>& frames);

/// --frames A:B: frame ids from A to B inclusive; either end may be left out ("A:", ":B"),
/// and a single id "A" means A:A.
struct FrameRange {
  std::uint32_t first_id = 0;
  std::uint32_t last_id = std::numeric_limits<std::uint32_t>::max();
  std::string text;  ///< as given
  bool contains(std::uint32_t id) const { return id >= first_id && id <= last_id; }
};

/// Throws app::UsageError naming the option.
FrameRange parse_frame_range(const std::string& text);
/// The frames in range, in file order; throws app::UsageError when there are none.
std::vector<const MapFrame*> select_frames(const Map& map, const FrameRange& range, const std::string& map_path);

}  // namespace umbra::map_tool
