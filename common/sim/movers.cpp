#include "sim/movers.hpp"

#include <cmath>
#include <limits>
#include <stdexcept>

#include "sim/raycast.hpp"

namespace umbra::sim {
namespace {

void check_mover(const Mover& m) {
  if (m.shape == Mover::Shape::kCircle && !(m.radius_m > 0.0))
    throw std::invalid_argument("a mover's radius_m must be positive");
  if (m.shape == Mover::Shape::kBox && !(m.length_m > 0.0 && m.width_m > 0.0))
    throw std::invalid_argument("a mover's length_m and width_m must be positive");
  if (m.path.laps != 1.0) throw std::invalid_argument("a mover's path goes round once (its repeat decides the rest)");
  if (m.repeat == MoverRepeat::kLoop && !m.path.closed)
    throw std::invalid_argument("a looping mover needs a closed path");
  if (!std::isfinite(m.start_time_s)) throw std::invalid_argument("a mover's start_time_s must be finite");
}

const Mover& checked(const Mover& m) {
  check_mover(m);
  return m;
}

}  // namespace

MoverTrack::MoverTrack(const Mover& mover)
    : mover_(checked(mover)), path_(mover.path), speed_(mover.speed_profile), one_way_s_(speed_.time_at(path_.length_m())) {}

std::optional<Pose2> MoverTrack::pose_at(double timestamp_s) const {
  const double tau = timestamp_s - mover_.start_time_s;
  if (tau < 0.0) return std::nullopt;
  const double length = path_.length_m();
  auto at = [&](double t) { return path_.pose_at(std::min(speed_.distance_at(t), length)); };
  switch (mover_.repeat) {
    case MoverRepeat::kOnce:
      if (tau > one_way_s_) return std::nullopt;
      return at(tau);
    case MoverRepeat::kLoop:
      return at(std::fmod(tau, one_way_s_));
    case MoverRepeat::kBackAndForth: {
      const double phase = std::fmod(tau, 2.0 * one_way_s_);
      if (phase <= one_way_s_) return at(phase);
      Pose2 back = at(2.0 * one_way_s_ - phase);  // the way out, retraced in reverse
      back.heading = wrap_angle(back.heading + kPi);
      return back;
    }
  }
  return std::nullopt;
}

double MoverTrack::reach_m() const {
  return mover_.shape == Mover::Shape::kCircle ? mover_.radius_m : 0.5 * std::hypot(mover_.length_m, mover_.width_m);
}

std::vector<Segment> box_edges(const Pose2& pose, double length_m, double width_m) {
  const Eigen::Vector2d c = pose.translation();
  const Eigen::Vector2d f = pose.rotate({0.5 * length_m, 0.0});
  const Eigen::Vector2d l = pose.rotate({0.0, 0.5 * width_m});
  const Eigen::Vector2d p[4] = {c + f + l, c - f + l, c - f - l, c + f - l};
  return {{p[0], p[1]}, {p[1], p[2]}, {p[2], p[3]}, {p[3], p[0]}};
}

MoverSnapshot snapshot_at(const std::vector<MoverTrack>& movers, double timestamp_s, const Eigen::Vector2d& near,
                          double within_m) {
  MoverSnapshot out;
  for (const MoverTrack& track : movers) {
    const std::optional<Pose2> pose = track.pose_at(timestamp_s);
    if (!pose || (pose->translation() - near).norm() - track.reach_m() > within_m) continue;
    const Mover& m = track.mover();
    if (m.shape == Mover::Shape::kCircle) {
      out.circles.push_back({pose->translation(), m.radius_m});
    } else {
      const std::vector<Segment> edges = box_edges(*pose, m.length_m, m.width_m);
      out.segments.insert(out.segments.end(), edges.begin(), edges.end());
    }
  }
  return out;
}

double ray_snapshot_distance(const Eigen::Vector2d& origin, const Eigen::Vector2d& dir, const MoverSnapshot& shapes) {
  double best = std::numeric_limits<double>::infinity();
  for (const Circle& c : shapes.circles) best = std::min(best, ray_circle_distance(origin, dir, c));
  for (const Segment& s : shapes.segments) best = std::min(best, ray_segment_distance(origin, dir, s));
  return best;
}

}  // namespace umbra::sim
