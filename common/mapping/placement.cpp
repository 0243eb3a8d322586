#include "mapping/builder.hpp"

#include <Eigen/Cholesky>
#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

#include "core/angles.hpp"

namespace umbra::mapping::detail {

// After a ghost the drive is on a saturated part of the map: frame k is placed by the
// odometry from the ghost and matched to the map frames alone, like the localizer does.
// When that makes it a ghost too, nothing else is needed (false otherwise: the links it
// got are taken back and the full step runs).
bool Builder::follow_on_map(int k, bool near_gps, bool* resolve) {
  const FrameBudgetConfig& fb = config_.budget;
  const std::size_t first = network_.links().size();
  const Pose2 step = network_.frame(k - 1).odometry.between(network_.frame(k).odometry);
  const Pose2 predicted = network_.pose(k - 1) * step;
  network_.pose(k) = predicted;
  const double length = std::hypot(step.x, step.y);
  network_.set_travel(k, network_.travel(k - 1) + length);
  loops_.travelled(length);
  registration::IcpPrior prior;
  prior.sigma_translation_m = fb.follow_sigma_translation_m;
  prior.sigma_rotation_rad = deg_to_rad(fb.follow_sigma_rotation_deg);
  const auto near = grid_.near(predicted, fb.follow_radius_m, deg_to_rad(fb.follow_heading_deg), network_.poses(),
                               static_cast<std::size_t>(std::max(0, fb.follow_frames)), k - config_.loops.min_index_gap);
  for (int i : near) {
    prior.guess = network_.pose(i).between(predicted);
    network_.try_link(network_.reference(i), i, k, prior, NetworkEdge::Kind::kLoop, config_.loops.min_inlier_ratio,
                      config_.icp, config_.icp_covariance_scale);
  }
  // A ghost leaves no link: its closures are kept for when it rejoins the network.
  std::vector<Link> closures = network_.remove_links_from(first, [](const Link&) { return true; });
  const int place = revisited_place(network_, grid_, k, closures, false, k - config_.loops.min_index_gap, fb);
  Pose2 snapped;
  if (place < 0 || !saturated(place, near_gps, k) || !pose_from_closures(network_, closures, &snapped)) {
    *resolve = false;
    return false;  // the full step runs from the same prediction
  }
  network_.pose(k) = snapped, loops_.reset(), last_anchor_ = k;
  Place& me = places_[static_cast<std::size_t>(k)];
  me.role = Role::kGhost, ++result_.ghosts, ++result_.revisits;
  me.closures = std::move(closures);
  ++result_.followed;
  return true;
}

// A place is saturated when its map frame has had its share of passes of visitors (more
// where the map is thin: pass_share): the last pass of its share finishes its visit, a
// pass beyond it (a visitor near a GPS window, one that failed to follow) starts no visit
// of its own.
bool Builder::saturated(int place, bool near_gps, int k, bool fixed_share) const {
  if (near_gps || place < 0) return false;
  const Place& p = places_[static_cast<std::size_t>(place)];
  const int share = fixed_share ? config_.budget.visits_per_frame : pass_share(p.sigma_m, p.sigma_passes, config_.budget);
  return p.passes > share || (p.passes == share && !same_pass(p.last_pass_m, k));
}

// A visitor at frame k refines every map frame about its place: the map frames within
// the budget's radius of it and those its closures reached count a visit of this pass.
void Builder::count_visit(int k, int place, const std::vector<Link>& closures) {
  const FrameBudgetConfig& fb = config_.budget;
  Pose2 pose = network_.pose(k);
  pose_from_closures(network_, closures, &pose);
  std::vector<int> visited{place};
  for (const auto& l : closures) visited.push_back(l.from);
  for (int m : visited) {
    Place& p = places_[static_cast<std::size_t>(m)];
    if (!same_pass(p.last_visit_m, k)) ++p.visits;
    p.last_visit_m = network_.travel(k);
  }
  // The pass covers the map frames about it too (they need not be any frame's nearest).
  visited = grid_.near(pose, fb.radius_m, deg_to_rad(fb.heading_deg), network_.poses(), 16,
                       k - config_.loops.min_index_gap);
  visited.push_back(place);
  for (int m : visited) {
    Place& p = places_[static_cast<std::size_t>(m)];
    if (!same_pass(p.last_pass_m, k)) ++p.passes;
    p.last_pass_m = network_.travel(k);
  }
}

// The step from frame k - 1 to k is held by its registration and its odometry together:
// the step's covariance is the inverse of their summed information.
void Builder::measure_chain(int k, std::size_t first_link) {
  const auto& links = network_.links();
  Eigen::Matrix3d information = Eigen::Matrix3d::Zero();
  double length_m = -1.0;
  for (std::size_t i = first_link; i < links.size(); ++i) {
    const Link& l = links[i];
    const bool step = l.kind == NetworkEdge::Kind::kSequential || l.kind == NetworkEdge::Kind::kOdometry;
    if (!step || l.from != k - 1 || l.to != k) continue;
    const Eigen::LDLT<Eigen::Matrix3d> c(0.5 * (l.covariance + l.covariance.transpose()));
    if (c.info() != Eigen::Success || !c.isPositive()) continue;
    information += c.solve(Eigen::Matrix3d::Identity());
    if (l.kind == NetworkEdge::Kind::kSequential || length_m < 0.0) length_m = std::hypot(l.measurement.x, l.measurement.y);
  }
  const Eigen::LDLT<Eigen::Matrix3d> step(information);
  if (length_m <= 0.0 || step.info() != Eigen::Success || !step.isPositive()) return;
  const Eigen::Matrix3d covariance = step.solve(Eigen::Matrix3d::Identity());
  chain_path_m_ += length_m;
  chain_position_m2_ += covariance(0, 0) + covariance(1, 1);
  chain_heading_rad2_ += covariance(2, 2);
}

// A random walk in position (q_xy per metre) and in heading (q_heading per metre), the
// heading error swinging the position sideways: q_xy s + q_heading s^3 / 3.
double Builder::chain_variance_m2(double path_m) const {
  if (chain_path_m_ <= 0.0) return 0.0;
  const double q_xy = chain_position_m2_ / chain_path_m_, q_heading = chain_heading_rad2_ / chain_path_m_;
  return q_xy * path_m + q_heading * path_m * path_m * path_m / 3.0;
}

// Frame k lies before the first frame of a GPS window of its drive, close enough that the
// chain of consecutive registrations into the window places it within gps_lead_sigma_m
// (and within at most gps_lead_m of odometry path): no ghosts there, so that the chain of
// frames carries the window's correction back onto the map (a window reached through
// ghosts holds only the place it is in). Farther back the window knows less about the
// frame than the map it follows. The frames ahead are read from the feed into a lookahead,
// not yet into the network.
bool Builder::leads_into_gps(int k, const std::vector<GpsWindow>& windows) {
  const double lead_m = config_.budget.gps_lead_m;
  if (lead_m <= 0.0) return false;
  const double max_variance_m2 = config_.budget.gps_lead_sigma_m * config_.budget.gps_lead_sigma_m;
  const KeyFrame& me = network_.frame(k);
  double t0 = std::numeric_limits<double>::infinity();  // the next window's start
  for (const auto& w : windows)
    if (gps_[w.begin].timestamp_s > me.timestamp_s) t0 = std::min(t0, gps_[w.begin].timestamp_s);
  if (!std::isfinite(t0)) return false;
  Eigen::Vector2d last = me.odometry.translation();
  double path_m = 0.0;
  for (std::size_t j = 0;; ++j) {
    if (j == lookahead_.size()) {
      KeyFrame f;
      if (feed_broken_ || !feed_.next(&f)) return false;
      lookahead_.push_back(std::move(f));
    }
    const KeyFrame& f = lookahead_[j];
    if (f.drive != me.drive) return false;
    path_m += (f.odometry.translation() - last).norm();
    last = f.odometry.translation();
    if (path_m > lead_m || chain_variance_m2(path_m) > max_variance_m2) return false;
    if (f.timestamp_s + timeline_.shift(f.drive) >= t0) return true;
  }
}

bool Builder::in_gps_window(double t_s, const std::vector<GpsWindow>& windows) const {
  const double margin_s = config_.gps.window_gap_s;
  for (const auto& w : windows)
    if (t_s >= gps_[w.begin].timestamp_s - margin_s && t_s <= gps_[w.end - 1].timestamp_s + margin_s) return true;
  return false;
}

// Frame k is a map frame, a visitor (its links refine the map frames it revisits) or,
// when those map frames have had their share of visitors, a ghost: it was registered to
// follow the drive, but its links leave the network (frame_budget.hpp).
void Builder::place_frame(int k, const std::vector<Link>& closures, bool near_gps, std::size_t step_first) {
  Place& me = places_[static_cast<std::size_t>(k)];
  // A frame of an earlier map (--update) stays a map frame: the map keeps what it had.
  const bool on_map = role(k - 1) != Role::kMapFrame && network_.frame(k - 1).drive == network_.frame(k).drive;
  const int place =
      prior_at(k) ? -1
                  : revisited_place(network_, grid_, k, closures, on_map, k - config_.loops.min_index_gap, config_.budget);
  if (place < 0) {
    me.role = Role::kMapFrame, map_frames_.push_back(k);
    grid_.add(k, network_.pose(k));
  } else {
    // A ghost needs closures: they are what ties it, and the frames after it, to the map.
    const bool ghost = !closures.empty() && saturated(place, near_gps, k);
    me.role = ghost ? Role::kGhost : Role::kVisitor;
    ++result_.revisits;
    if (ghost) ++result_.ghosts;
    if (!ghost && !closures.empty() && saturated(place, near_gps, k, true)) ++result_.costs.thin_visitors;
    if (!ghost && !closures.empty()) count_visit(k, place, closures);  // no closure: it refines nothing
  }
  if (me.role != Role::kGhost && role(k - 1) == Role::kGhost) promote(k - 1);
  const std::vector<Link> removed = network_.remove_links_from(step_first, [&](const Link& l) { return is_ghost_link(l); });
  if (me.role == Role::kGhost)
    for (const auto& l : removed)
      if (l.to == k && l.kind == NetworkEdge::Kind::kLoop) me.closures.push_back(l);
}

void Builder::place_stored(int k) {
  const FramePrior& p = priors_[static_cast<std::size_t>(stored_[static_cast<std::size_t>(k)])];
  for (const Link& l : p.links) network_.add(l);
  Place& me = places_[static_cast<std::size_t>(k)];
  if (p.visitor) {
    me.role = Role::kVisitor;
    ++result_.revisits;
  } else {
    me.role = Role::kMapFrame, map_frames_.push_back(k);
    grid_.add(k, network_.pose(k));
  }
}

// The drive leaves the saturated map at ghost g: g rejoins the network by its closures
// to the map so that the frames after it hang on the map.
void Builder::promote(int g) {
  Place& p = places_[static_cast<std::size_t>(g)];
  p.role = Role::kVisitor;
  for (const auto& l : p.closures)
    if (l.kind == NetworkEdge::Kind::kLoop && !is_ghost_link(l)) network_.add(l);
  p.closures.clear();
  --result_.ghosts;
}

// A ghost was held where the map placed it as the drive followed the map; the map frames
// its closures reach have moved since (the dense pass, the final solve): it follows them,
// so that a drive of ghosts can be scored against the map it revisits.
void Builder::place_ghosts_on_map() {
  for (int k = 0; k < network_.size(); ++k) {
    const Place& p = places_[static_cast<std::size_t>(k)];
    Pose2 pose;
    if (p.role == Role::kGhost && pose_from_closures(network_, p.closures, &pose)) network_.pose(k) = pose;
  }
}

}  // namespace umbra::mapping::detail
