#include "mapping/builder.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <utility>

#include "core/angles.hpp"
#include "core/cpu_time.hpp"

namespace umbra::mapping::detail {

// A large correction onto places the map has refined before is the drive's own drift
// since it last hung on the map (frame `anchor`): the frames since then are solved with
// the map held. 0 (the whole network) when a closure reaches a place no pass has
// revisited (news about the map's shape) or the drift spans more than 4 local solves.
int Builder::drift_span(int k, std::size_t first_link, int anchor) const {
  const LoopClosureConfig& lc = config_.loops;
  if (!lc.local_large_corrections || lc.local_solve_frames <= 0) return 0;
  const auto& links = network_.links();
  for (std::size_t i = first_link; i < links.size(); ++i)
    if (links[i].kind == NetworkEdge::Kind::kLoop && places_[static_cast<std::size_t>(links[i].from)].visits == 0)
      return 0;
  const int first = std::min(k + 1 - lc.local_solve_frames, anchor);
  if (first < 1 || k + 1 - first > 4 * lc.local_solve_frames) return 0;
  return first;
}

// The solve after a small correction: of the whole network when the closures reach map
// frames no earlier pass has revisited (news about the map's shape), but no more often
// than once per max(global_solve_spacing_m, global_solve_spacing_per_frame_m x frames) of
// travel, so that the solves' cost per metre stays constant as the network grows;
// otherwise of the last local_solve_frames frames only.
int Builder::first_free(int k, const std::vector<Link>& closures) {
  const LoopClosureConfig& lc = config_.loops;
  if (lc.local_solve_frames <= 0) return 0;
  bool news = !closures.empty();
  for (const auto& l : closures) news = news && places_[static_cast<std::size_t>(l.from)].visits == 0;
  const double travel = network_.travel(k);
  const double spacing_m = std::max(lc.global_solve_spacing_m, lc.global_solve_spacing_per_frame_m * (k + 1));
  if (news && travel - last_global_solve_m_ >= spacing_m) {
    last_global_solve_m_ = travel;
    ++result_.costs.whole_for_news;
    return 0;
  }
  return std::max(0, k + 1 - lc.local_solve_frames);
}

// The solve of the last frames [first_free, node_limit) with the rest held: only those
// frames and the held frames linked to them enter the graph, so that its cost does not
// grow with the network (the same answer as the whole graph with the rest fixed, as long
// as no GPS fix falls on the free frames: solve() checks).
optimization::OptimizationResult Builder::solve_local(int node_limit, int first_free) {
  std::vector<int> slot(static_cast<std::size_t>(node_limit), -1);
  std::vector<int> node_of;  // graph node -> frame
  optimization::PoseGraph graph;
  auto use = [&](int k) {
    int& s = slot[static_cast<std::size_t>(k)];
    if (s < 0) s = graph.add_node(network_.pose(k)), node_of.push_back(k);
    return s;
  };
  for (int k = first_free; k < node_limit; ++k)
    if (role(k) != Role::kGhost) use(k);
  for (const auto& p : priors_)
    if (p.anchor && p.frame >= first_free && p.frame < node_limit) graph.add_prior(use(p.frame), p.pose, p.covariance);
  for (const auto& l : network_.links()) {
    if (l.from >= node_limit || l.to >= node_limit || (l.from < first_free && l.to < first_free)) continue;
    const bool registration = l.kind != NetworkEdge::Kind::kOdometry;
    const double scale = registration ? registration_scale_ : odometry_scale_;
    const int a = use(l.from), b = use(l.to);
    graph.add_relative(a, b, l.measurement, scale * l.covariance,
                       registration ? optimization::RobustKernel::cauchy(config_.robust_scale)
                                    : optimization::RobustKernel::none());
  }
  optimization::OptimizerConfig oc = working_optimizer(false);
  for (std::size_t n = 0; n < node_of.size(); ++n)
    if (node_of[n] < first_free || role(node_of[n]) == Role::kGhost) oc.fixed_nodes.push_back(static_cast<int>(n));
  oc.compute_covariances = false;
  oc.max_rounds = std::min(oc.max_rounds, 3);
  optimization::OptimizationResult r = optimization::optimize(graph, oc);
  if (r.ok())
    for (std::size_t n = 0; n < node_of.size(); ++n) network_.pose(node_of[n]) = r.poses[n];
  return r;
}

optimization::OptimizerConfig Builder::working_optimizer(bool final) const {
  optimization::OptimizerConfig oc = config_.optimizer;
  if (final) return oc;
  oc.convergence_translation_m = std::max(oc.convergence_translation_m, config_.working_convergence_m);
  oc.convergence_heading_rad = std::max(oc.convergence_heading_rad, deg_to_rad(config_.working_convergence_deg));
  return oc;
}

bool Builder::gps_between(int first, int last) const {
  const double margin_s = config_.gps.max_time_to_frame_s;
  const double t0 = network_.frame(first).timestamp_s - margin_s, t1 = network_.frame(last).timestamp_s + margin_s;
  for (const auto& g : gps_)
    if (g.timestamp_s >= t0 && g.timestamp_s <= t1) return true;
  return false;
}

// A solve while closing loops, of the last frames (`local`) or of the whole network:
// counted with its wall time (of the optimisation) and CPU time (with the graph's making).
void Builder::count_incremental_solve(bool local, double wall_s, double cpu_s) {
  ++(local ? result_.local_solves : result_.incremental_solves);
  (local ? result_.local_solve_s : result_.incremental_solve_s) += wall_s;
  (local ? result_.costs.local_solves_s : result_.costs.global_solves_s) += cpu_s;
}

optimization::OptimizationResult Builder::solve(int node_limit, Solve mode, int first_free) {
  const double c0 = process_cpu_s();
  if (mode == Solve::kIncremental && first_free > 0 && !gps_between(first_free, node_limit - 1)) {
    const auto t0 = Clock::now();
    optimization::OptimizationResult r = solve_local(node_limit, first_free);
    const double wall_s = std::chrono::duration<double>(Clock::now() - t0).count();
    if (r.ok()) grid_.rebuild(map_frames_, network_.poses());
    count_incremental_solve(true, wall_s, process_cpu_s() - c0);
    return r;
  }
  const bool final = mode == Solve::kFinal;
  const bool robust = mode != Solve::kFinal;
  optimization::PoseGraph graph;
  for (int k = 0; k < node_limit; ++k) graph.add_node(network_.pose(k));
  for (const auto& p : priors_)  // frames of an earlier map: they may move within their uncertainty
    if (p.anchor && p.frame < node_limit) graph.add_prior(p.frame, p.pose, p.covariance);
  for (const auto& l : network_.links()) {
    if (l.from >= node_limit || l.to >= node_limit) continue;
    // Registration can be wrong (a false minimum passes every local test); odometry
    // cannot be wrong that way and stays the non-robust backbone of the network.
    const bool registration = l.kind != NetworkEdge::Kind::kOdometry;
    const double scale = registration ? registration_scale_ : odometry_scale_;
    graph.add_relative(l.from, l.to, l.measurement, scale * l.covariance,
                       registration && robust ? optimization::RobustKernel::cauchy(config_.robust_scale)
                                              : optimization::RobustKernel::none());
  }
  const double t_limit = network_.frame(node_limit - 1).timestamp_s;
  std::vector<GpsObservation> gps;
  for (const auto& g : gps_)
    if (mode != Solve::kIncremental || g.timestamp_s <= t_limit) gps.push_back(g);
  const GpsConstraintStats stats =
      add_gps_constraints(network_.frames(), gps, config_.gps, static_cast<std::size_t>(node_limit), &graph);
  if (final) result_.gps = stats;
  optimization::OptimizerConfig oc = working_optimizer(final);
  // Ghosts have no links: held where the map placed them, they cost the solver nothing.
  for (int k = 0; k < node_limit; ++k)
    if (k < first_free || role(k) == Role::kGhost) oc.fixed_nodes.push_back(k);
  if (!oc.fixed_nodes.empty() && !graph.has_absolute_constraints()) oc.fixed_nodes.push_back(0);
  oc.compute_covariances = final && config_.optimizer.compute_covariances;
  // While registering, the whole network's marginals tell the budget where the map is thin.
  const bool marginals = mode == Solve::kIncremental && first_free == 0 && thin_rule();
  oc.compute_covariances = oc.compute_covariances || marginals;
  if (mode == Solve::kIncremental) oc.max_rounds = std::min(oc.max_rounds, 3);
  const auto t0 = Clock::now();
  optimization::OptimizationResult r = optimization::optimize(graph, oc);
  if (final) shared_error_covariances(graph, network_.links(), oc, config_.calibration, &r);
  const double seconds = std::chrono::duration<double>(Clock::now() - t0).count();
  if (r.ok()) {
    for (int k = 0; k < node_limit; ++k) network_.pose(k) = r.poses[static_cast<std::size_t>(k)];
    if (!final) grid_.rebuild(map_frames_, network_.poses());  // the map frames moved
    if (marginals) {
      note_marginals(r.covariances);
      ++result_.costs.marginal_solves;
      result_.costs.marginals_s += r.times.covariance_s;
    }
  }
  if (mode == Solve::kIncremental) count_incremental_solve(first_free > 0, seconds, process_cpu_s() - c0);
  if (!final) result_.working_rounds += static_cast<std::size_t>(r.rounds);
  return r;
}

bool Builder::thin_rule() const {
  const FrameBudgetConfig& fb = config_.budget;
  return fb.enabled && fb.thin_max_passes > std::max(0, fb.visits_per_frame);
}

// Each map frame's position sigma (sqrt of the trace of its x-y marginal) and its place's
// passes at this solve: the budget's share of visitor passes follows them (pass_share).
void Builder::note_marginals(const std::vector<Eigen::Matrix3d>& covariances) {
  for (int k : map_frames_) {
    if (static_cast<std::size_t>(k) >= covariances.size()) continue;
    const Eigen::Matrix3d& c = covariances[static_cast<std::size_t>(k)];
    const double variance_m2 = c(0, 0) + c(1, 1);
    if (!(variance_m2 > 0.0)) continue;  // held (fixed) frames have none
    Place& p = places_[static_cast<std::size_t>(k)];
    p.sigma_m = std::sqrt(variance_m2), p.sigma_passes = p.passes;
  }
}

std::size_t Builder::drop_outliers(const std::vector<double>& mahalanobis) {
  std::vector<Link> kept;
  std::size_t dropped = 0;
  const auto& links = network_.links();
  for (std::size_t k = 0; k < links.size(); ++k) {
    const double d = k < mahalanobis.size() ? mahalanobis[k] : 0.0;
    if (links[k].kind != NetworkEdge::Kind::kOdometry && d > config_.max_mahalanobis) {
      ++dropped;
      continue;
    }
    kept.push_back(links[k]);
  }
  network_.set_links(std::move(kept));
  return dropped;
}

optimization::PoseGraph Builder::final_graph(double registration_weight, std::vector<bool>* fixed) const {
  const int n = network_.size();
  optimization::PoseGraph graph;
  for (int k = 0; k < n; ++k) graph.add_node(network_.pose(k));
  for (const auto& p : priors_)
    if (p.anchor && p.frame < n) graph.add_prior(p.frame, p.pose, p.covariance);
  for (const auto& l : network_.links()) {
    const bool registration = l.kind != NetworkEdge::Kind::kOdometry;
    if (registration && !(registration_weight > 0.0)) continue;
    const double odometry_weight = config_.scan_adjustment_odometry_weight;
    if (!registration && !(odometry_weight > 0.0)) continue;
    const double scale = registration ? registration_scale_ / registration_weight : odometry_scale_ / odometry_weight;
    graph.add_relative(l.from, l.to, l.measurement, scale * l.covariance);
  }
  add_gps_constraints(network_.frames(), gps_, config_.gps, static_cast<std::size_t>(n), &graph);
  fixed->assign(static_cast<std::size_t>(n), false);
  for (int k = 0; k < n; ++k) (*fixed)[static_cast<std::size_t>(k)] = role(k) == Role::kGhost;
  return graph;
}

// The scans fitted to each other directly: the map frames' poses move, their covariances
// stay the final solve's.
void Builder::adjust_scans() {
  std::vector<bool> fixed;
  const optimization::PoseGraph graph = final_graph(config_.scan_adjustment_registration_weight, &fixed);
  std::vector<const ScanPoints*> scans(static_cast<std::size_t>(network_.size()), nullptr);
  std::vector<const std::vector<Eigen::Vector2d>*> returns(scans.size(), nullptr);
  for (int k = 0; k < network_.size(); ++k)
    if (role(k) != Role::kGhost && !network_.frame(k).scan.empty()) {  // a streamed build may have freed a visitor's
      scans[static_cast<std::size_t>(k)] = &network_.frame(k).scan;
      returns[static_cast<std::size_t>(k)] = &network_.frame(k).returns;
    }
  optimization::ScanAdjustmentConfig adjustment = config_.scan_adjustment;
  if (!(adjustment.point_range_noise_m > 0.0) && !(adjustment.point_bearing_noise_deg > 0.0)) {
    adjustment.point_range_noise_m = config_.icp.point_range_noise_m;  // the laser's noise as ICP weighs it
    adjustment.point_bearing_noise_deg = config_.icp.point_bearing_noise_deg;
  }
  result_.scan_adjustment = optimization::adjust_scans(graph, scans, fixed, adjustment, working_optimizer(true), returns);
  if (!result_.scan_adjustment.ok) return;
  // The registrations were left out of it: does the adjusted map still agree with them?
  result_.agreement_solved = registration_agreement(network_.links(), network_.poses(), registration_scale_);
  result_.agreement_adjusted =
      registration_agreement(network_.links(), result_.scan_adjustment.poses, registration_scale_);
  const double limit = config_.scan_adjustment_max_registration_d2;
  if (limit > 0.0 && result_.agreement_adjusted.median_d2 > limit) {
    result_.scan_adjustment_undone = true;
    return;
  }
  for (int k = 0; k < network_.size(); ++k) network_.pose(k) = result_.scan_adjustment.poses[static_cast<std::size_t>(k)];
  if (result_.final_solve.poses.size() == result_.scan_adjustment.poses.size())
    result_.final_solve.poses = result_.scan_adjustment.poses;
}

}  // namespace umbra::mapping::detail
