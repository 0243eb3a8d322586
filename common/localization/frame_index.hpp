#pragma once
// Yang et al. 2011, section 4.2: the reference map frame is the one whose scan centre
// (the centre of its points in the map frame) is nearest the centre of the current
// scan placed at the predicted pose. The index ranks the few nearest so the matcher can
// fall back to the next one when the overlap with the first is poor; no frame within
// the distance limit means the vehicle is outside the map.
#include <Eigen/Core>
#include <vector>

#include "core/map.hpp"
#include "core/pose2.hpp"
#include "core/scan_points.hpp"
#include "registration/kdtree2d.hpp"

namespace umbra::localization {

/// Centre of the scan's points placed at `pose`, map frame (the pose's position when
/// the scan is empty).
Eigen::Vector2d scan_centre(const ScanPoints& scan, const Pose2& pose);

struct FrameCandidate {
  int index = -1;           ///< into the map's frames
  double distance_m = 0.0;  ///< between the scan centres
};

class FrameIndex {
 public:
  FrameIndex() = default;
  explicit FrameIndex(const std::vector<MapFrame>& frames);

  std::size_t size() const { return centres_.size(); }
  const Eigen::Vector2d& centre(int index) const { return centres_[static_cast<std::size_t>(index)]; }

  /// At most `count` frames whose centre lies within max_distance_m of `centre`,
  /// nearest first (equal distances: lower index first). Empty: outside the map.
  std::vector<FrameCandidate> nearest(const Eigen::Vector2d& centre, int count, double max_distance_m) const;
  /// Some frame's robot position lies within max_distance_m of `position`: the vehicle is
  /// in the map (whatever one scan's centre says: a scan seeing mostly far points in one
  /// direction has a centre far from every frame's).
  bool within(const Eigen::Vector2d& position, double max_distance_m) const;

 private:
  std::vector<Eigen::Vector2d> centres_;
  registration::KdTree2D tree_;
  registration::KdTree2D positions_;  ///< the frames' robot positions
};

}  // namespace umbra::localization
