#pragma once
// The simulated world (Yang et al. 2011, section 5.1, Fig. 9): polygons for buildings
// and walls, circles for tree trunks and pillars, foliage patches that return a beam
// only sometimes. A horizontal slice at the laser's height, in the map frame (x east,
// y north, metres from the geodetic origin).
#include <Eigen/Core>
#include <string>
#include <vector>

#include "core/geodetic.hpp"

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

struct World {
  std::string name = "world";
  GeodeticPoint origin;  ///< of the east/north frame
  std::vector<Polygon> polygons;
  std::vector<Circle> circles;
  std::vector<FoliagePatch> foliage;
  // Next issue: moving objects (pedestrians, cars on their own paths) go here as
  // shapes with a trajectory; the ray caster keeps this static geometry in its grid
  // and tests the few moving shapes per scan.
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
