#pragma once
// Moving objects: pedestrians (discs) and cars (boxes along their direction of
// travel), each on its own path at its own speed profile from its own start time.
// They are not part of the static world the maps are scored against: the laser sees
// them at the scan's timestamp, exactly, and nothing else does. Their motion has no
// randomness: a world file gives the same movers at every seed.
#include <Eigen/Core>
#include <optional>
#include <vector>

#include "core/pose2.hpp"
#include "sim/path.hpp"
#include "sim/world.hpp"  // Mover, Circle, Segment

namespace umbra::sim {

/// One mover's motion, ready to sample.
class MoverTrack {
 public:
  /// Throws std::invalid_argument on a bad path, speed profile or size, or a loop on
  /// an open path.
  explicit MoverTrack(const Mover& mover);

  const Mover& mover() const { return mover_; }
  /// Where it is at log time t (heading: its direction of travel), or nullopt while
  /// it is not in the world (before its start time; after the end with kOnce).
  std::optional<Pose2> pose_at(double timestamp_s) const;
  /// Radius of the disc around its pose that holds its shape.
  double reach_m() const;

 private:
  Mover mover_;
  Path path_;
  SpeedProfile speed_;
  double one_way_s_;  ///< time from the path's start to its end
};

/// The movers' shapes at one instant, as the laser sees them.
struct MoverSnapshot {
  std::vector<Circle> circles;
  std::vector<Segment> segments;  ///< four per box
  bool empty() const { return circles.empty() && segments.empty(); }
};

/// The four edges of a box of the given length (along heading) and width centred on pose.
std::vector<Segment> box_edges(const Pose2& pose, double length_m, double width_m);

/// The shapes of the movers present at timestamp_s whose reach comes within
/// within_m of `near` (the others cannot be hit by a beam of that range).
MoverSnapshot snapshot_at(const std::vector<MoverTrack>& movers, double timestamp_s, const Eigen::Vector2d& near,
                          double within_m);

/// Distance along origin + t * dir (dir unit) to the nearest shape of the snapshot,
/// or +infinity.
double ray_snapshot_distance(const Eigen::Vector2d& origin, const Eigen::Vector2d& dir, const MoverSnapshot& shapes);

}  // namespace umbra::sim
