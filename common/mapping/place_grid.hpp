#pragma once
// The map frames by place (issue 11: the map grows with the area covered, not with the
// hours driven): a hash grid of square cells over the map frames' robot positions, so
// that "is there a map frame here, facing this way?" costs a few cells whatever the
// size of the map. It answers the frame budget's revisit test (a frame placed by its
// closures within radius_m and heading_deg of a map frame only revisits that place,
// whichever map frame its closures happened to reach) and finds the map frames a ghost
// follows the drive on.
#include <cstdint>
#include <unordered_map>
#include <vector>

#include "core/pose2.hpp"

namespace umbra::mapping {

class PlaceGrid {
 public:
  explicit PlaceGrid(double cell_m = 2.5) : cell_m_(cell_m > 0.0 ? cell_m : 2.5) {}

  /// Adds frame `frame` at position `pose` (its heading is looked up in `poses` at query time).
  void add(int frame, const Pose2& pose);
  /// Drops every frame and files `frames` again at their positions in `poses` (after a
  /// solve has moved them).
  void rebuild(const std::vector<int>& frames, const std::vector<Pose2>& poses);
  std::size_t size() const { return size_; }

  /// Frames whose position in `poses` is within radius_m of `pose` and whose heading
  /// differs from it by at most max_heading_rad (wrapped), nearest first, at most `max`.
  /// With last_frame >= 0, only frames up to last_frame count (the frames of earlier passes).
  std::vector<int> near(const Pose2& pose, double radius_m, double max_heading_rad, const std::vector<Pose2>& poses,
                        std::size_t max = 1, int last_frame = -1) const;
  /// The nearest of near(), -1 when there is none.
  int nearest(const Pose2& pose, double radius_m, double max_heading_rad, const std::vector<Pose2>& poses,
              int last_frame = -1) const;

 private:
  std::int64_t key(double x, double y) const;
  double cell_m_;
  std::unordered_map<std::int64_t, std::vector<int>> cells_;
  std::size_t size_ = 0;
};

}  // namespace umbra::mapping
