#include "sim/path.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "core/angles.hpp"

namespace umbra::sim {
namespace {

constexpr double kTableStep = 0.25;  // m of base line between arc-length nodes

Eigen::Vector2d unit(const Eigen::Vector2d& v) { return v / v.norm(); }
double heading_of(const Eigen::Vector2d& d) { return std::atan2(d.y(), d.x()); }

/// The rounded corner at `here` between the legs from `prev` and to `next`.
struct Corner {
  bool turns = false;
  double h0 = 0.0, alpha = 0.0, tangent = 0.0;  ///< incoming heading, signed turn, arc-to-waypoint distance
  Eigen::Vector2d d0 = Eigen::Vector2d::Zero(), d1 = Eigen::Vector2d::Zero();
  Eigen::Vector2d arc_start = Eigen::Vector2d::Zero(), arc_end = Eigen::Vector2d::Zero();
};

Corner corner_at(const Eigen::Vector2d& prev, const Eigen::Vector2d& here, const Eigen::Vector2d& next, double radius,
                 std::size_t index) {
  Corner c;
  c.d0 = unit(here - prev);
  c.d1 = unit(next - here);
  c.h0 = heading_of(c.d0);
  c.alpha = angle_diff(heading_of(c.d1), c.h0);
  if (std::abs(c.alpha) < 1e-9) return c;  // no turn: the line goes on
  if (std::abs(c.alpha) > kPi - 1e-3)
    throw std::invalid_argument("the path turns back on itself at waypoint " + std::to_string(index));
  // The arc touches both legs `tangent` metres from the waypoint.
  c.tangent = radius * std::tan(0.5 * std::abs(c.alpha));
  c.arc_start = here - c.d0 * c.tangent;
  c.arc_end = here + c.d1 * c.tangent;
  c.turns = true;
  return c;
}

/// A closed path's waypoints without a repeated first point at the end.
std::vector<Eigen::Vector2d> loop_points(const PathSpec& spec) {
  std::vector<Eigen::Vector2d> w = spec.waypoints;
  if (w.size() > 1 && (w.back() - w.front()).norm() < 1e-6) w.pop_back();
  return w;
}

}  // namespace

Path::Path(const PathSpec& spec) : spec_(spec) {
  check_spec();
  const bool has_arcs = spec.closed ? build_closed_elements() : build_elements();
  const double reach = std::abs(spec.lateral_offset_m) + std::abs(spec.wave_amplitude_m);
  if (has_arcs && reach >= spec.corner_radius_m)
    throw std::invalid_argument("|lateral_offset_m| + |wave_amplitude_m| must stay below corner_radius_m");
  build_arc_length_table();
}

void Path::check_spec() const {
  const auto w = spec_.closed ? loop_points(spec_) : spec_.waypoints;
  if (w.size() < 2) throw std::invalid_argument("a path needs at least 2 waypoints");
  if (spec_.closed && w.size() < 3) throw std::invalid_argument("a closed path needs at least 3 distinct waypoints");
  for (std::size_t i = 0; i + 1 < w.size(); ++i)
    if ((w[i + 1] - w[i]).norm() < 1e-6)
      throw std::invalid_argument("waypoints " + std::to_string(i) + " and " + std::to_string(i + 1) + " coincide");
  if (spec_.wave_amplitude_m != 0.0 && !(spec_.wave_length_m > 0.0))
    throw std::invalid_argument("wave_length_m must be positive");
  if (!(spec_.corner_radius_m > 0.0)) throw std::invalid_argument("corner_radius_m must be positive");
  if (!(spec_.laps > 0.0) || !std::isfinite(spec_.laps)) throw std::invalid_argument("laps must be positive");
  if (!spec_.closed && spec_.laps != 1.0) throw std::invalid_argument("laps applies to closed paths only");
}

void Path::add_line(const Eigen::Vector2d& from, const Eigen::Vector2d& to, double heading, double* u) {
  const double len = (to - from).norm();
  if (len > 1e-9) elements_.push_back({*u, len, 0.0, heading, from});
  *u += len;
}

bool Path::build_elements() {
  const auto& w = spec_.waypoints;
  Eigen::Vector2d cur = w[0];  // where the previous element ended
  double u = 0.0;
  bool has_arcs = false;
  for (std::size_t i = 1; i + 1 < w.size(); ++i) {
    const Corner c = corner_at(w[i - 1], w[i], w[i + 1], spec_.corner_radius_m, i);
    if (!c.turns) continue;
    if ((c.arc_start - cur).dot(c.d0) < -1e-9)
      throw std::invalid_argument("the corner arc at waypoint " + std::to_string(i) +
                                  " does not fit between its neighbours (corner_radius_m too large)");
    add_line(cur, c.arc_start, c.h0, &u);
    const double arc_length = spec_.corner_radius_m * std::abs(c.alpha);
    elements_.push_back({u, arc_length, (c.alpha > 0.0 ? 1.0 : -1.0) / spec_.corner_radius_m, c.h0, c.arc_start});
    u += arc_length;
    cur = c.arc_end;
    has_arcs = true;
  }
  const Eigen::Vector2d last_dir = unit(w.back() - w[w.size() - 2]);
  if ((w.back() - cur).dot(last_dir) < -1e-9)
    throw std::invalid_argument("the last corner arc does not fit before the final waypoint");
  add_line(cur, w.back(), heading_of(last_dir), &u);
  if (elements_.empty()) throw std::invalid_argument("the path has no length");
  lap_u_ = u;
  return has_arcs;
}

bool Path::build_closed_elements() {
  const std::vector<Eigen::Vector2d> w = loop_points(spec_);
  const std::size_t n = w.size();
  const double r = spec_.corner_radius_m;
  std::vector<Corner> corners;
  for (std::size_t i = 0; i < n; ++i) corners.push_back(corner_at(w[(i + n - 1) % n], w[i], w[(i + 1) % n], r, i));
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t j = (i + 1) % n;
    if (corners[i].tangent + corners[j].tangent > (w[j] - w[i]).norm() + 1e-9)
      throw std::invalid_argument("the corner arcs at waypoints " + std::to_string(i) + " and " + std::to_string(j) +
                                  " do not fit between them (corner_radius_m too large)");
  }
  auto arc = [&](const Corner& c, double u0) {
    return Element{u0, r * std::abs(c.alpha), (c.alpha > 0.0 ? 1.0 : -1.0) / r, c.h0, c.arc_start};
  };
  double u = 0.0;
  Eigen::Vector2d cur = w[0];
  const Corner& first = corners[0];
  if (first.turns) {  // start in the middle of waypoint 0's arc: its second half first
    const Element whole = arc(first, 0.0);
    const double half = 0.5 * whole.length;
    const BasePoint mid = point_on(whole, half);
    elements_.push_back({0.0, half, whole.curvature, mid.heading, mid.p});
    u = half;
    cur = first.arc_end;
  }
  for (std::size_t i = 1; i < n; ++i) {
    const Corner& c = corners[i];
    if (!c.turns) continue;
    add_line(cur, c.arc_start, c.h0, &u);
    elements_.push_back(arc(c, u));
    u += elements_.back().length;
    cur = c.arc_end;
  }
  add_line(cur, first.turns ? first.arc_start : w[0], first.h0, &u);
  if (first.turns) {  // and end there: the first half of the arc
    Element head = arc(first, u);
    head.length *= 0.5;
    elements_.push_back(head);
    u += head.length;
  }
  lap_u_ = u;
  return true;  // a loop always turns (a straight one turns back and was rejected)
}

void Path::build_arc_length_table() {
  // Nodes at every element boundary and every kTableStep inside; Simpson's rule on
  // each interval (the integrand is smooth inside an element). A closed path repeats
  // its lap's elements until laps * lap length.
  const double total = spec_.closed ? spec_.laps * lap_u_ : lap_u_;
  u_.assign(1, 0.0);
  s_.assign(1, 0.0);
  for (int lap = 0;; ++lap) {
    const double offset = lap * lap_u_;
    for (const auto& e : elements_) {
      const double a0 = offset + e.u0;
      if (a0 >= total) return;
      const double len = a0 + e.length <= total ? e.length : total - a0;
      const int n = std::max(1, static_cast<int>(std::ceil(len / kTableStep)));
      for (int k = 1; k <= n; ++k) {
        const double a = a0 + len * (k - 1) / n, b = a0 + len * k / n;
        const double m = 0.5 * (a + b);
        const double ds = (b - a) / 6.0 *
                          (speed_factor(e, a - offset, a) + 4.0 * speed_factor(e, m - offset, m) +
                           speed_factor(e, b - offset, b));
        u_.push_back(b);
        s_.push_back(s_.back() + ds);
      }
    }
    if (!spec_.closed) return;
  }
}

const Path::Element& Path::element_at(double u_lap) const {
  auto it = std::upper_bound(elements_.begin(), elements_.end(), u_lap,
                             [](double value, const Element& e) { return value < e.u0; });
  return it == elements_.begin() ? elements_.front() : *std::prev(it);
}

Path::BasePoint Path::point_on(const Element& e, double u) {
  const double v = std::clamp(u - e.u0, 0.0, e.length);
  const double h = e.heading0 + e.curvature * v;
  Eigen::Vector2d p;
  if (e.curvature == 0.0) {
    p = e.start + v * Eigen::Vector2d(std::cos(e.heading0), std::sin(e.heading0));
  } else {
    p = e.start + Eigen::Vector2d(std::sin(h) - std::sin(e.heading0), std::cos(e.heading0) - std::cos(h)) / e.curvature;
  }
  return {p, h, e.curvature};
}

double Path::lap_position(double u) const {
  if (!spec_.closed) return u;
  return u - lap_u_ * std::floor(u / lap_u_);
}

double Path::speed_factor(const Element& e, double u_lap, double u) const {
  const BasePoint b = point_on(e, u_lap);
  const double k = 2.0 * kPi / spec_.wave_length_m;
  const double d = spec_.lateral_offset_m + spec_.wave_amplitude_m * std::sin(k * u + spec_.wave_phase_rad);
  const double dd = spec_.wave_amplitude_m * k * std::cos(k * u + spec_.wave_phase_rad);
  return std::hypot(1.0 - b.curvature * d, dd);
}

Pose2 Path::offset_pose_at(double u) const {
  const double u_lap = lap_position(u);
  const BasePoint b = point_on(element_at(u_lap), u_lap);
  const double k = 2.0 * kPi / spec_.wave_length_m;
  const double d = spec_.lateral_offset_m + spec_.wave_amplitude_m * std::sin(k * u + spec_.wave_phase_rad);
  const double dd = spec_.wave_amplitude_m * k * std::cos(k * u + spec_.wave_phase_rad);
  const Eigen::Vector2d normal(-std::sin(b.heading), std::cos(b.heading));
  const Eigen::Vector2d p = b.p + normal * d;
  // d/du (p + n d) = t (1 - kappa d) + n d'
  return {p.x(), p.y(), wrap_angle(b.heading + std::atan2(dd, 1.0 - b.curvature * d))};
}

std::vector<double> Path::lap_starts_m() const {
  std::vector<double> out{0.0};
  for (int lap = 1; spec_.closed && lap < spec_.laps; ++lap) {
    const double u = lap * lap_u_;
    const std::size_t k = static_cast<std::size_t>(std::lower_bound(u_.begin(), u_.end(), u) - u_.begin());
    if (k == 0 || k >= u_.size()) break;
    const double f = (u - u_[k - 1]) / (u_[k] - u_[k - 1]);
    out.push_back(s_[k - 1] + f * (s_[k] - s_[k - 1]));
  }
  return out;
}

Pose2 Path::pose_at(double s_m) const {
  const double s = std::clamp(s_m, 0.0, length_m());
  std::size_t k = static_cast<std::size_t>(std::upper_bound(s_.begin(), s_.end(), s) - s_.begin());
  k = std::clamp<std::size_t>(k, 1, s_.size() - 1) - 1;
  const double span = s_[k + 1] - s_[k];
  const double f = span > 0.0 ? (s - s_[k]) / span : 0.0;
  return offset_pose_at(u_[k] + f * (u_[k + 1] - u_[k]));
}

SpeedProfile::SpeedProfile(std::vector<SpeedKnot> knots) : knots_(std::move(knots)) {
  if (knots_.empty()) throw std::invalid_argument("a speed profile needs at least one knot");
  for (std::size_t i = 0; i < knots_.size(); ++i) {
    if (!(knots_[i].speed_mps > 0.0)) throw std::invalid_argument("speeds must be positive");
    if (knots_[i].s_m < 0.0) throw std::invalid_argument("speed knots must be at s >= 0");
    if (i > 0 && !(knots_[i].s_m > knots_[i - 1].s_m))
      throw std::invalid_argument("speed knots must be in increasing order of s_m");
  }
  if (knots_.front().s_m > 0.0) knots_.insert(knots_.begin(), {0.0, knots_.front().speed_mps});
  t_.assign(knots_.size(), 0.0);
  for (std::size_t i = 1; i < knots_.size(); ++i) {
    const double ds = knots_[i].s_m - knots_[i - 1].s_m;
    const double v0 = knots_[i - 1].speed_mps, a = (knots_[i].speed_mps - v0) / ds;
    t_[i] = t_[i - 1] + (std::abs(a) < 1e-12 ? ds / v0 : std::log1p(a * ds / v0) / a);
  }
}

double SpeedProfile::speed_at(double s_m) const {
  if (s_m <= knots_.front().s_m) return knots_.front().speed_mps;
  if (s_m >= knots_.back().s_m) return knots_.back().speed_mps;
  const auto it = std::upper_bound(knots_.begin(), knots_.end(), s_m,
                                   [](double v, const SpeedKnot& k) { return v < k.s_m; });
  const SpeedKnot& b = *it;
  const SpeedKnot& a = *std::prev(it);
  return a.speed_mps + (b.speed_mps - a.speed_mps) * (s_m - a.s_m) / (b.s_m - a.s_m);
}

double SpeedProfile::time_at(double s_m) const {
  const double s = std::max(0.0, s_m);
  if (s >= knots_.back().s_m) return t_.back() + (s - knots_.back().s_m) / knots_.back().speed_mps;
  const std::size_t k = static_cast<std::size_t>(
      std::upper_bound(knots_.begin(), knots_.end(), s, [](double v, const SpeedKnot& kn) { return v < kn.s_m; }) -
      knots_.begin() - 1);
  const double v0 = knots_[k].speed_mps;
  const double a = (knots_[k + 1].speed_mps - v0) / (knots_[k + 1].s_m - knots_[k].s_m);
  const double ds = s - knots_[k].s_m;
  return t_[k] + (std::abs(a) < 1e-12 ? ds / v0 : std::log1p(a * ds / v0) / a);
}

double SpeedProfile::distance_at(double t_s) const {
  const double t = std::max(0.0, t_s);
  if (t >= t_.back()) return knots_.back().s_m + (t - t_.back()) * knots_.back().speed_mps;
  const std::size_t k = static_cast<std::size_t>(std::upper_bound(t_.begin(), t_.end(), t) - t_.begin() - 1);
  const double v0 = knots_[k].speed_mps;
  const double a = (knots_[k + 1].speed_mps - v0) / (knots_[k + 1].s_m - knots_[k].s_m);
  const double tau = t - t_[k];
  return knots_[k].s_m + (std::abs(a) < 1e-12 ? v0 * tau : v0 * std::expm1(a * tau) / a);
}

}  // namespace umbra::sim
