#pragma once
// Exact ray casting against wall segments and discs, accelerated by a uniform grid.
#include <Eigen/Core>
#include <cmath>
#include <cstddef>
#include <limits>
#include <vector>

#include "sim/grid.hpp"
#include "sim/world.hpp"

namespace umbra::sim {

struct RayHit {
  enum class Surface { kNone, kSegment, kCircle, kMover };
  bool hit = false;
  double range_m = std::numeric_limits<double>::infinity();  ///< distance from the ray origin
  Surface surface = Surface::kNone;
  std::size_t index = 0;  ///< into the segments or the circles (kMover: 0)
};

/// Distance along the ray origin + t * dir (dir unit) to the segment, or +infinity.
double ray_segment_distance(const Eigen::Vector2d& origin, const Eigen::Vector2d& dir, const Segment& s);
/// Distance to the first crossing of the circle at t > 0 (the exit when the origin is
/// inside), or +infinity.
double ray_circle_distance(const Eigen::Vector2d& origin, const Eigen::Vector2d& dir, const Circle& c);

/// Unit direction of an angle in the map frame.
inline Eigen::Vector2d direction_of(double angle_rad) { return {std::cos(angle_rad), std::sin(angle_rad)}; }

class Raycaster {
 public:
  Raycaster(std::vector<Segment> segments, std::vector<Circle> circles, GridConfig grid = {});
  explicit Raycaster(const World& world, GridConfig grid = {});

  /// Nearest surface hit within max_range_m (dir unit).
  RayHit cast(const Eigen::Vector2d& origin, const Eigen::Vector2d& dir, double max_range_m) const;

  const std::vector<Segment>& segments() const { return segments_; }
  const std::vector<Circle>& circles() const { return circles_; }

 private:
  double distance_to(std::uint32_t item, const Eigen::Vector2d& origin, const Eigen::Vector2d& dir) const;

  std::vector<Segment> segments_;
  std::vector<Circle> circles_;
  UniformGrid grid_;
};

/// The same answer by testing every primitive (reference for tests).
RayHit cast_brute_force(const std::vector<Segment>& segments, const std::vector<Circle>& circles,
                        const Eigen::Vector2d& origin, const Eigen::Vector2d& dir, double max_range_m);

}  // namespace umbra::sim
