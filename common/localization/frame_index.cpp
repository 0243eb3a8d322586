#include "localization/frame_index.hpp"

#include <algorithm>

namespace umbra::localization {

Eigen::Vector2d scan_centre(const ScanPoints& scan, const Pose2& pose) {
  if (scan.empty()) return pose.translation();
  Eigen::Vector2d sum = Eigen::Vector2d::Zero();
  for (const auto& p : scan.points) sum += p;
  return pose.transform(sum / static_cast<double>(scan.size()));
}

FrameIndex::FrameIndex(const std::vector<MapFrame>& frames) {
  centres_.reserve(frames.size());
  for (const MapFrame& f : frames) centres_.push_back(scan_centre(f.scan, f.pose));
  tree_.build(centres_);
  std::vector<Eigen::Vector2d> positions;
  positions.reserve(frames.size());
  for (const MapFrame& f : frames) positions.push_back(f.pose.translation());
  positions_.build(positions);
}

std::vector<FrameCandidate> FrameIndex::nearest(const Eigen::Vector2d& centre, int count, double max_distance_m) const {
  std::vector<FrameCandidate> out;
  if (count <= 0 || centres_.empty() || !(max_distance_m >= 0.0)) return out;
  std::vector<int> hits;
  tree_.radius(centre, max_distance_m, &hits);
  out.reserve(hits.size());
  for (int i : hits) out.push_back({i, (centres_[static_cast<std::size_t>(i)] - centre).norm()});
  const auto closer = [](const FrameCandidate& a, const FrameCandidate& b) {
    return a.distance_m < b.distance_m || (a.distance_m == b.distance_m && a.index < b.index);
  };
  const std::size_t keep = std::min(out.size(), static_cast<std::size_t>(count));
  std::partial_sort(out.begin(), out.begin() + static_cast<std::ptrdiff_t>(keep), out.end(), closer);
  out.resize(keep);
  return out;
}

bool FrameIndex::within(const Eigen::Vector2d& position, double max_distance_m) const {
  return max_distance_m >= 0.0 && positions_.nearest(position, max_distance_m) >= 0;
}

}  // namespace umbra::localization
