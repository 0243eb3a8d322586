#include "map_summary.hpp"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <charconv>

#include "app/options.hpp"

namespace umbra::map_tool {
namespace {

double largest_position_sigma_m(const Eigen::Matrix3d& covariance) {
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> eig(covariance.topLeftCorner<2, 2>(), Eigen::EigenvaluesOnly);
  if (eig.info() != Eigen::Success) return std::numeric_limits<double>::quiet_NaN();
  return std::sqrt(std::max(0.0, eig.eigenvalues()(1)));
}

std::uint32_t parse_id(const std::string& text, const std::string& whole) {
  std::uint32_t v = 0;
  const auto r = std::from_chars(text.data(), text.data() + text.size(), v);
  if (text.empty() || r.ec != std::errc() || r.ptr != text.data() + text.size())
    throw app::UsageError("option --frames: expected A:B with frame ids A <= B, got '" + whole + "'");
  return v;
}

}  // namespace

MapSummary summarize(const Map& map) {
  MapSummary s;
  s.frames = map.frames.size();
  if (map.frames.empty()) return s;
  s.min_points_per_frame = std::numeric_limits<std::size_t>::max();
  s.min_id = std::numeric_limits<std::uint32_t>::max();
  s.first_timestamp_s = map.frames.front().timestamp_s;
  s.last_timestamp_s = map.frames.back().timestamp_s;
  for (std::size_t i = 0; i < map.frames.size(); ++i) {
    const MapFrame& f = map.frames[i];
    s.points += f.scan.size();
    s.min_points_per_frame = std::min(s.min_points_per_frame, f.scan.size());
    s.max_points_per_frame = std::max(s.max_points_per_frame, f.scan.size());
    s.min_id = std::min(s.min_id, f.id);
    s.max_id = std::max(s.max_id, f.id);
    if (i > 0) s.path_length_m += translation_distance(map.frames[i - 1].pose, f.pose);
    s.frame_extent.extend(f.pose.translation());
    for (const Eigen::Vector2d& p : f.scan.points) s.point_extent.extend(f.pose.transform(p));
    s.largest_sigma_xy_m = std::max(s.largest_sigma_xy_m, largest_position_sigma_m(f.covariance));
    s.largest_sigma_heading_rad = std::max(s.largest_sigma_heading_rad, std::sqrt(std::max(0.0, f.covariance(2, 2))));
  }
  return s;
}

std::vector<Eigen::Vector2d> map_points(const std::vector<const MapFrame*>& frames) {
  std::vector<Eigen::Vector2d> out;
  for (const MapFrame* f : frames)
    for (const Eigen::Vector2d& p : f->scan.points) out.push_back(f->pose.transform(p));
  return out;
}

FrameRange parse_frame_range(const std::string& text) {
  FrameRange r;
  r.text = text;
  const std::size_t colon = text.find(':');
  if (colon == std::string::npos) {
    r.first_id = r.last_id = parse_id(text, text);
    return r;
  }
  const std::string a = text.substr(0, colon), b = text.substr(colon + 1);
  if (!a.empty()) r.first_id = parse_id(a, text);
  if (!b.empty()) r.last_id = parse_id(b, text);
  if (r.first_id > r.last_id) throw app::UsageError("option --frames: A > B in '" + text + "'");
  return r;
}

std::vector<const MapFrame*> select_frames(const Map& map, const FrameRange& range, const std::string& map_path) {
  std::vector<const MapFrame*> out;
  for (const MapFrame& f : map.frames)
    if (range.contains(f.id)) out.push_back(&f);
  if (out.empty())
    throw app::UsageError(map_path + ": no frame has an id in --frames " + range.text);
  return out;
}

}  // namespace umbra::map_tool
