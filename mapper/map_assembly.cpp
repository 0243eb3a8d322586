#include "mapper/map_assembly.hpp"

#include <cmath>
#include <cstdio>

#include "core/time_index.hpp"
#include "geo/local_frame.hpp"

namespace umbra::mapper {

namespace {

template <typename Frames, typename TakeScan>
Map assemble(Frames& frames, const FramePoses& poses, bool georeferenced, const GeodeticPoint& origin,
             const SensorMounting& mounting, std::vector<std::pair<std::string, std::string>> provenance,
             TakeScan take_scan) {
  Map map;
  map.georeferenced = georeferenced;
  map.origin = origin;
  map.mounting = mounting;
  map.provenance = std::move(provenance);
  map.frames.reserve(frames.size());
  for (std::size_t k = 0; k < frames.size(); ++k) {
    MapFrame f;
    f.id = static_cast<std::uint32_t>(k);
    f.timestamp_s = frames[k].timestamp_s;
    f.pose = poses.poses[k];
    f.covariance = k < poses.covariances.size() ? poses.covariances[k] : Eigen::Matrix3d::Zero();
    f.scan = take_scan(frames[k]);
    f.drive = static_cast<std::uint32_t>(frames[k].drive);
    map.frames.push_back(std::move(f));
  }
  return map;
}

}  // namespace

Map assemble_map(const std::vector<mapping::KeyFrame>& frames, const FramePoses& poses, bool georeferenced,
                 const GeodeticPoint& origin, const SensorMounting& mounting,
                 std::vector<std::pair<std::string, std::string>> provenance) {
  return assemble(frames, poses, georeferenced, origin, mounting, std::move(provenance),
                  [](const mapping::KeyFrame& f) { return f.scan; });
}

Map assemble_map(std::vector<mapping::KeyFrame>* frames, const FramePoses& poses, bool georeferenced,
                 const GeodeticPoint& origin, const SensorMounting& mounting,
                 std::vector<std::pair<std::string, std::string>> provenance) {
  return assemble(*frames, poses, georeferenced, origin, mounting, std::move(provenance),
                  [](mapping::KeyFrame& f) { return std::move(f.scan); });
}

namespace {
std::string fixed(double v, int decimals) {
  char buf[64];
  std::snprintf(buf, sizeof(buf), "%.*f", decimals, v);
  return buf;
}

// One row of frame_pose_table: frame f with `points` points.
io::PoseRow frame_row(const MapFrame& f, std::size_t points, const geo::LocalFrame& frame, bool georeferenced) {
  io::PoseRow row;
  row.timestamp_s = f.timestamp_s;
  row.pose = f.pose;
  if (georeferenced) {
    const GeodeticPoint g = frame.to_geodetic(Eigen::Vector2d(f.pose.x, f.pose.y));
    row.latitude_deg = g.latitude_deg, row.longitude_deg = g.longitude_deg;
  }
  row.extra = {std::to_string(f.id), fixed(std::sqrt(std::max(0.0, f.covariance(0, 0))), 4),
               fixed(std::sqrt(std::max(0.0, f.covariance(1, 1))), 4),
               fixed(std::sqrt(std::max(0.0, f.covariance(2, 2))), 6), std::to_string(points),
               std::to_string(f.drive)};
  return row;
}

const std::vector<std::string> kFrameColumns = {"frame_id", "sigma_x", "sigma_y", "sigma_heading", "points", "drive"};

}  // namespace

io::PoseTable frame_pose_table(const Map& map) {
  io::PoseTable table;
  table.extra_columns = kFrameColumns;
  const geo::LocalFrame frame(map.origin);
  for (const MapFrame& f : map.frames) table.rows.push_back(frame_row(f, f.scan.size(), frame, map.georeferenced));
  return table;
}

io::PoseTable every_frame_table(const std::vector<mapping::FinalFramePose>& frames, const Map& map) {
  io::PoseTable table;
  table.extra_columns = kFrameColumns;
  table.extra_columns.push_back("map_frame");
  const geo::LocalFrame frame(map.origin);
  std::size_t slot = 0;  // the map's frames are the map frames among `frames`, in order
  for (std::size_t k = 0; k < frames.size(); ++k) {
    const bool in_map = frames[k].map_frame && slot < map.frames.size();
    const MapFrame* held = in_map ? &map.frames[slot++] : nullptr;
    MapFrame f;
    f.id = static_cast<std::uint32_t>(k);
    f.timestamp_s = frames[k].timestamp_s;
    f.pose = frames[k].pose;
    f.covariance = held ? held->covariance : Eigen::Matrix3d::Zero();
    f.drive = static_cast<std::uint32_t>(frames[k].drive);
    io::PoseRow row = frame_row(f, held ? held->scan.size() : 0, frame, map.georeferenced);
    row.extra.push_back(frames[k].map_frame ? "1" : "0");
    table.rows.push_back(std::move(row));
  }
  return table;
}

void store_network(const mapping::MappingResult& result, Map* map) {
  static_assert(static_cast<int>(mapping::NetworkEdge::Kind::kDense) == 3 && kMapLinkKinds == 4,
                "MapLink::kind numbers the link kinds as mapping::NetworkEdge::Kind does");
  std::vector<int> node(result.every_frame.size(), -1);
  for (std::size_t s = 0; s < result.map_frames.size(); ++s) node[result.map_frames[s]] = static_cast<int>(s);
  const std::size_t frames = result.map_frames.size();
  map->visitors.clear();
  map->links.clear();
  for (std::size_t k : result.network_visitors) {
    const mapping::FinalFramePose& f = result.every_frame[k];
    node[k] = static_cast<int>(frames + map->visitors.size());
    map->visitors.push_back({static_cast<std::uint32_t>(f.drive), f.timestamp_s, f.pose});
  }
  for (const mapping::Link& l : result.network_links) {
    const int a = node[static_cast<std::size_t>(l.from)], b = node[static_cast<std::size_t>(l.to)];
    if (a < 0 || b < 0 || l.kind == mapping::NetworkEdge::Kind::kGps) continue;
    map->links.push_back({static_cast<std::uint32_t>(a), static_cast<std::uint32_t>(b),
                          static_cast<std::uint32_t>(l.kind), l.measurement, l.covariance});
  }
  // Each kept fix on the node nearest in time of its drive, by the odometry between.
  TimeIndex nodes;
  for (std::size_t k = 0; k < result.every_frame.size(); ++k)
    if (node[k] >= 0) nodes.add(result.every_frame[k].drive, result.every_frame[k].timestamp_s, k);
  map->fix_nodes.clear();
  for (const MapFix& m : map->fixes) {
    const mapping::FinalFramePose& at = result.every_frame[result.map_frames[m.frame]];
    const Pose2 fix_odometry = at.odometry * m.offset;
    const std::size_t best = nodes.nearest(at.drive, m.timestamp_s).value_or(result.map_frames[m.frame]);
    map->fix_nodes.push_back({static_cast<std::uint32_t>(node[best]), result.every_frame[best].odometry.between(fix_odometry)});
  }
}

}  // namespace umbra::mapper
