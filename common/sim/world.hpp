#pragma once
// The simulated world (Yang et al. 2011, section 5.1, Fig. 9): polygons for buildings
// and walls, circles for tree trunks and pillars, foliage patches that return a beam
// only sometimes, and moving objects that only the laser sees. A horizontal slice at
// the laser's height, in the map frame (x east, y north, metres from the geodetic
// origin).
#include <Eigen/Core>
#include <string>
#include <vector>

#include "core/geodetic.hpp"
#include "sim/path.hpp"

namespace umbra::sim {

/// A polyline: closed (a building footprint) or open (a wall, a fence).
struct Polygon {
  std::vector<Eigen::Vector2d> points;  ///< m, at least 2 (3 when closed)
  bool closed = true;
};

/// A solid disc: a tree trunk, a pillar.
struct Circle {
  Eigen::Vector2d center = Eigen::Vector2d::Zero();  ///< m
  double radius_m = 0.3;
};

/// Vegetation a beam may pass through: every metre travelled inside the patch returns
/// the beam with probability return_rate_per_m (a Poisson process along the beam), so
/// returns change from scan to scan.
struct FoliagePatch {
  enum class Shape { kCircle, kPolygon };
  Shape shape = Shape::kCircle;
  Circle circle;    ///< kCircle
  Polygon polygon;  ///< kPolygon, closed
  double return_rate_per_m = 0.5;  ///< 1/m
};

/// How a mover goes on once it has reached the end of its path.
enum class MoverRepeat {
  kOnce,          ///< it leaves the world there (and was not in it before its start time)
  kBackAndForth,  ///< it turns round and walks (drives) back, retracing its speed profile, forever
  kLoop,          ///< round a closed path again and again
};

/// A moving object (sim/movers.hpp samples its motion). Not part of the static
/// world: only the laser sees it, at the scan's timestamp.
struct Mover {
  enum class Shape { kCircle, kBox };
  Shape shape = Shape::kCircle;
  double radius_m = 0.3;  ///< kCircle: a pedestrian
  double length_m = 4.5;  ///< kBox: a car, along its heading, centred on its path
  double width_m = 1.8;   ///< kBox
  PathSpec path;          ///< open or closed; laps 1 (the repeat decides what follows the end)
  std::vector<SpeedKnot> speed_profile{{0.0, 1.2}};
  double start_time_s = 0.0;  ///< log timestamp at which it sets off from its path's start
  MoverRepeat repeat = MoverRepeat::kOnce;
};

struct World {
  std::string name = "world";
  GeodeticPoint origin;  ///< of the east/north frame
  std::vector<Polygon> polygons;
  std::vector<Circle> circles;
  std::vector<FoliagePatch> foliage;
  /// Pedestrians and cars: the ray caster keeps the static geometry above in its grid
  /// and tests the few moving shapes per scan.
  std::vector<Mover> movers;
};

/// A wall segment of the world.
struct Segment {
  Eigen::Vector2d a = Eigen::Vector2d::Zero();
  Eigen::Vector2d b = Eigen::Vector2d::Zero();
};

/// The edges of a polyline (closed adds the last-to-first edge).
std::vector<Segment> polygon_segments(const Polygon& polygon);
/// Every edge of every polygon of the world.
std::vector<Segment> world_segments(const World& world);
/// Even-odd point-in-polygon test (the polygon taken as closed).
bool point_in_polygon(const Polygon& polygon, const Eigen::Vector2d& p);

}  // namespace umbra::sim
