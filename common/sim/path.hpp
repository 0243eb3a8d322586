#pragma once
// The vehicle's path: a base polyline through waypoints whose corners are rounded by
// circular arcs, plus a lateral offset along its left normal: a constant (another lane)
// and a sinusoid (the "waved curve" of Yang et al. 2011, section 5.1). The robot
// origin follows the curve with its heading along the tangent. Sampled by arc length.
// A closed path is a loop (the last waypoint joins the first, every corner rounded)
// that may be driven more than once round: the wave goes on across the seam, so
// position and heading stay continuous there.
#include <Eigen/Core>
#include <vector>

#include "core/pose2.hpp"

namespace umbra::sim {

struct PathSpec {
  std::vector<Eigen::Vector2d> waypoints;  ///< map frame, m; at least 2 (3 distinct when closed)
  double corner_radius_m = 10.0;           ///< radius of the arc at every interior waypoint
  /// A loop: the last waypoint joins the first (repeating the first at the end is
  /// allowed) and every waypoint's corner is rounded, the first one too. The path
  /// starts and ends where the loop passes waypoint 0: waypoint 0 itself when the
  /// loop runs straight through it, else the middle of its corner arc.
  bool closed = false;
  double laps = 1.0;                       ///< closed paths: times round (> 0; 1.2 = once and a fifth)
  double lateral_offset_m = 0.0;           ///< + to the left of the direction of travel
  double wave_amplitude_m = 0.0;
  double wave_length_m = 100.0;            ///< along the base line
  double wave_phase_rad = 0.0;
};

class Path {
 public:
  /// Throws std::invalid_argument (with the reason) when the corners do not fit
  /// between the waypoints, a corner turns back on itself, the offset reaches past
  /// a corner's centre, or laps is not positive (or not 1 on an open path).
  explicit Path(const PathSpec& spec);

  double length_m() const { return s_.back(); }
  /// Length of the base line over all laps.
  double base_length_m() const { return u_.back(); }
  /// Length of one lap of the base line (open: the whole base line).
  double lap_base_length_m() const { return lap_u_; }
  bool closed() const { return spec_.closed; }
  /// Arc lengths at which each lap starts (0 first; a closed path passes its start
  /// again there); an open path: {0}.
  std::vector<double> lap_starts_m() const;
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
  bool build_elements();         ///< open path; true when it has corner arcs
  bool build_closed_elements();  ///< one lap of a loop; true when it has corner arcs
  void add_line(const Eigen::Vector2d& from, const Eigen::Vector2d& to, double heading, double* u);
  void build_arc_length_table();
  const Element& element_at(double u_lap) const;
  static BasePoint point_on(const Element& e, double u_lap);
  double lap_position(double u) const;  ///< u folded into one lap (closed), else u
  Pose2 offset_pose_at(double u) const;
  /// |d position / d u| on element e at u (u_lap: the same point within its lap).
  double speed_factor(const Element& e, double u_lap, double u) const;

  PathSpec spec_;
  std::vector<Element> elements_;  ///< one lap
  double lap_u_ = 0.0;             ///< base length of one lap
  std::vector<double> u_, s_;      ///< arc-length table: base parameter (all laps) -> arc length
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
