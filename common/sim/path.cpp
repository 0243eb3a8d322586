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

}  // namespace

Path::Path(const PathSpec& spec) : spec_(spec) {
  check_spec();
  const bool has_arcs = build_elements();
  const double reach = std::abs(spec.lateral_offset_m) + std::abs(spec.wave_amplitude_m);
  if (has_arcs && reach >= spec.corner_radius_m)
    throw std::invalid_argument("|lateral_offset_m| + |wave_amplitude_m| must stay below corner_radius_m");
  build_arc_length_table();
}

void Path::check_spec() const {
  const auto& w = spec_.waypoints;
  if (w.size() < 2) throw std::invalid_argument("a path needs at least 2 waypoints");
  for (std::size_t i = 0; i + 1 < w.size(); ++i)
    if ((w[i + 1] - w[i]).norm() < 1e-6)
      throw std::invalid_argument("waypoints " + std::to_string(i) + " and " + std::to_string(i + 1) + " coincide");
  if (spec_.wave_amplitude_m != 0.0 && !(spec_.wave_length_m > 0.0))
    throw std::invalid_argument("wave_length_m must be positive");
  if (!(spec_.corner_radius_m > 0.0)) throw std::invalid_argument("corner_radius_m must be positive");
}

bool Path::build_elements() {
  const auto& w = spec_.waypoints;
  Eigen::Vector2d cur = w[0];  // where the previous element ended
  double u = 0.0;
  bool has_arcs = false;
  auto add_line = [&](const Eigen::Vector2d& to, double heading) {
    const double len = (to - cur).norm();
    if (len > 1e-9) elements_.push_back({u, len, 0.0, heading, cur});
    u += len;
  };
  for (std::size_t i = 1; i + 1 < w.size(); ++i) {
    const Eigen::Vector2d d0 = unit(w[i] - w[i - 1]), d1 = unit(w[i + 1] - w[i]);
    const double h0 = heading_of(d0), alpha = angle_diff(heading_of(d1), h0);
    if (std::abs(alpha) < 1e-9) continue;  // no turn: the line goes on
    if (std::abs(alpha) > kPi - 1e-3)
      throw std::invalid_argument("the path turns back on itself at waypoint " + std::to_string(i));
    // The arc touches both legs `tangent` metres from the waypoint.
    const double tangent = spec_.corner_radius_m * std::tan(0.5 * std::abs(alpha));
    const Eigen::Vector2d arc_start = w[i] - d0 * tangent;
    if ((arc_start - cur).dot(d0) < -1e-9)
      throw std::invalid_argument("the corner arc at waypoint " + std::to_string(i) +
                                  " does not fit between its neighbours (corner_radius_m too large)");
    add_line(arc_start, h0);
    const double arc_length = spec_.corner_radius_m * std::abs(alpha);
    elements_.push_back({u, arc_length, (alpha > 0.0 ? 1.0 : -1.0) / spec_.corner_radius_m, h0, arc_start});
    u += arc_length;
    cur = w[i] + d1 * tangent;
    has_arcs = true;
  }
  const Eigen::Vector2d last_dir = unit(w.back() - w[w.size() - 2]);
  if ((w.back() - cur).dot(last_dir) < -1e-9)
    throw std::invalid_argument("the last corner arc does not fit before the final waypoint");
  add_line(w.back(), heading_of(last_dir));
  if (elements_.empty()) throw std::invalid_argument("the path has no length");
  return has_arcs;
}

void Path::build_arc_length_table() {
  // Nodes at every element boundary and every kTableStep inside; Simpson's rule on
  // each interval (the integrand is smooth inside an element).
  u_.assign(1, 0.0);
  s_.assign(1, 0.0);
  for (const auto& e : elements_) {
    const int n = std::max(1, static_cast<int>(std::ceil(e.length / kTableStep)));
    for (int k = 1; k <= n; ++k) {
      const double a = e.u0 + e.length * (k - 1) / n, b = e.u0 + e.length * k / n;
      const double ds =
          (b - a) / 6.0 * (speed_factor(e, a) + 4.0 * speed_factor(e, 0.5 * (a + b)) + speed_factor(e, b));
      u_.push_back(b);
      s_.push_back(s_.back() + ds);
    }
  }
}

const Path::Element& Path::element_at(double u) const {
  auto it = std::upper_bound(elements_.begin(), elements_.end(), u,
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

double Path::speed_factor(const Element& e, double u) const {
  const BasePoint b = point_on(e, u);
  const double k = 2.0 * kPi / spec_.wave_length_m;
  const double d = spec_.lateral_offset_m + spec_.wave_amplitude_m * std::sin(k * u + spec_.wave_phase_rad);
  const double dd = spec_.wave_amplitude_m * k * std::cos(k * u + spec_.wave_phase_rad);
  return std::hypot(1.0 - b.curvature * d, dd);
}

Pose2 Path::offset_pose_at(double u) const {
  const BasePoint b = point_on(element_at(u), u);
  const double k = 2.0 * kPi / spec_.wave_length_m;
  const double d = spec_.lateral_offset_m + spec_.wave_amplitude_m * std::sin(k * u + spec_.wave_phase_rad);
  const double dd = spec_.wave_amplitude_m * k * std::cos(k * u + spec_.wave_phase_rad);
  const Eigen::Vector2d normal(-std::sin(b.heading), std::cos(b.heading));
  const Eigen::Vector2d p = b.p + normal * d;
  // d/du (p + n d) = t (1 - kappa d) + n d'
  return {p.x(), p.y(), wrap_angle(b.heading + std::atan2(dd, 1.0 - b.curvature * d))};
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
