#pragma once
// The vehicle's path: a base polyline through waypoints whose corners are rounded by
// circular arcs, plus a lateral offset along its left normal: a constant (another lane)
// and a sinusoid (the "waved curve" of Yang et al. 2011, section 5.1). The robot
// origin follows the curve with its heading along the tangent. Sampled by arc length.
#include <Eigen/Core>
#include <vector>

#include "core/pose2.hpp"

namespace umbra::sim {

struct PathSpec {
  std::vector<Eigen::Vector2d> waypoints;  ///< map frame, m; at least 2
  double corner_radius_m = 10.0;           ///< radius of the arc at every interior waypoint
  double lateral_offset_m = 0.0;           ///< + to the left of the direction of travel
  double wave_amplitude_m = 0.0;
  double wave_length_m = 100.0;            ///< along the base line
  double wave_phase_rad = 0.0;
};

class Path {
 public:
  /// Throws std::invalid_argument (with the reason) when the corners do not fit
  /// between the waypoints, a corner turns back on itself, or the offset reaches past
  /// a corner's centre.
  explicit Path(const PathSpec& spec);

  double length_m() const { return s_.back(); }
  double base_length_m() const { return u_.back(); }
  /// Pose at arc length s (clamped to [0, length]).
  Pose2 pose_at(double s_m) const;

 private:
  struct Element {  // constant curvature: a line (0) or an arc
    double u0 = 0.0, length = 0.0, curvature = 0.0, heading0 = 0.0;
    Eigen::Vector2d start = Eigen::Vector2d::Zero();
  };
  struct BasePoint {
    Eigen::Vector2d p;
    double heading, curvature;
  };
  void check_spec() const;
  bool build_elements();  ///< true when the path has corner arcs
  void build_arc_length_table();
  const Element& element_at(double u) const;
  static BasePoint point_on(const Element& e, double u);
  Pose2 offset_pose_at(double u) const;
  double speed_factor(const Element& e, double u) const;  ///< |d position / d u| on element e

  PathSpec spec_;
  std::vector<Element> elements_;
  std::vector<double> u_, s_;  ///< arc-length table: base parameter -> arc length
};

struct SpeedKnot {
  double s_m = 0.0;        ///< arc length along the path
  double speed_mps = 3.0;  ///< > 0
};

/// Speed as a piecewise-linear function of arc length (constant before the first and
/// after the last knot). Time and distance follow exactly: on a knot interval
/// dv/ds = a, so v grows as exp(a t).
class SpeedProfile {
 public:
  /// Throws std::invalid_argument when empty, unsorted or a speed is not positive.
  explicit SpeedProfile(std::vector<SpeedKnot> knots);

  double speed_at(double s_m) const;
  /// Time to drive from s = 0 to s (s >= 0).
  double time_at(double s_m) const;
  /// Arc length reached after t seconds (t >= 0).
  double distance_at(double t_s) const;

 private:
  std::vector<SpeedKnot> knots_;  ///< with a knot at s = 0
  std::vector<double> t_;        ///< time at each knot
};

}  // namespace umbra::sim
