#include "mapping/map_builder.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <utility>

#include "core/order_statistics.hpp"
#include "mapping/drives.hpp"

namespace umbra::mapping {
namespace {

using Clock = std::chrono::steady_clock;

class Builder {
 public:
  Builder(const std::vector<KeyFrame>& frames, const std::vector<GpsObservation>& gps,
          const std::vector<FramePrior>& priors, int drives, const MappingConfig& config,
          const ProgressCallback& progress)
      : result_(), network_(frames), gps_(reject_gps_outliers(gps, config.gps, &result_.gps_outliers)),
        priors_(priors), drives_(drives), config_(config), progress_(progress),
        front_(config.sequential, config.odometry_noise, config.icp, config.loops.correlative,
               config.icp_covariance_scale),
        loops_(config.loops, config.dense, config.icp, config.icp_covariance_scale) {
    if (!priors.empty()) has_prior_.assign(frames.size(), false);
    for (const auto& p : priors) has_prior_[static_cast<std::size_t>(p.frame)] = true;
  }

  MappingResult run();

 private:
  void initialise();
  /// The drives' connectivity without GPS; false (and the message) when a part of the
  /// network has neither GPS nor pose priors to hold it.
  bool check_drives();
  void build_network();
  void calibrate();
  std::size_t drop_outliers(const std::vector<double>& mahalanobis);
  /// kIncremental: while closing loops (few rounds, GPS seen so far); kRobust: the whole
  /// network with robust kernels; kFinal: inliers by least squares, with covariances.
  enum class Solve { kIncremental, kRobust, kFinal };
  optimization::OptimizationResult solve(int node_limit, Solve mode);
  void report(const std::string& stage, std::size_t done, std::size_t total) const {
    if (progress_) progress_(stage, done, total);
  }
  void time_stage(const std::string& name, Clock::time_point start) {
    result_.times.push_back({name, std::chrono::duration<double>(Clock::now() - start).count()});
  }
  void collect_stats();

  MappingResult result_;  // before gps_, whose initialiser fills its outlier count
  Network network_;
  const std::vector<GpsObservation> gps_;
  const std::vector<FramePrior>& priors_;
  std::vector<bool> has_prior_;  // per frame
  bool prior_at(int k) const { return !has_prior_.empty() && has_prior_[static_cast<std::size_t>(k)]; }
  const int drives_;
  const MappingConfig& config_;
  const ProgressCallback& progress_;
  FrontEnd front_;
  LoopCloser loops_;
  double registration_scale_ = 1.0;  // variance components (calibrate())
  double odometry_scale_ = 1.0;
  std::size_t gps_seen_ = 0;
};

// Section 3.3, per drive: each drive's odometry aligned by its own entry window.
void Builder::initialise() {
  std::vector<Pose2> odometry_to_map(static_cast<std::size_t>(drives_));  // identity without GPS
  for (int d = 0; d < drives_; ++d) {
    const DriveAlignment a = align_drive(gps_, d, config_.gps);
    odometry_to_map[static_cast<std::size_t>(d)] = a.odometry_to_map;
    result_.drive_alignments.push_back(a.fit);
    if (d == 0) result_.initial_alignment = a.fit;
  }
  for (int k = 0; k < network_.size(); ++k)
    network_.pose(k) = odometry_to_map[static_cast<std::size_t>(network_.frame(k).drive)] * network_.frame(k).odometry;
  result_.initial_poses = network_.poses();
}

bool Builder::check_drives() {
  if (drives_ <= 1) return true;
  std::vector<bool> anchored(static_cast<std::size_t>(drives_), false);
  for (const auto& g : gps_) anchored[static_cast<std::size_t>(g.drive)] = true;
  for (const auto& p : priors_) anchored[static_cast<std::size_t>(network_.frame(p.frame).drive)] = true;
  result_.drive_parts = drive_parts(network_.frames(), network_.links(), anchored, drives_);
  const DriveParts& parts = result_.drive_parts;
  if (parts.connected() || parts.all_anchored()) return true;
  std::vector<int> lonely;
  for (std::size_t p = 1; p < parts.parts.size(); ++p)
    lonely.insert(lonely.end(), parts.parts[p].begin(), parts.parts[p].end());
  std::sort(lonely.begin(), lonely.end());
  result_.message = name_drives(lonely) + (lonely.size() == 1 ? " shares" : " share") +
                    " no place with " + name_drives(parts.parts.front()) +
                    " (no registration link between them) and GPS cannot place every part";
  return false;
}

void Builder::build_network() {
  const int n = network_.size();
  const auto windows = split_windows(gps_, config_.gps.window_gap_s);
  for (int k = 1; k < n; ++k) {
    report("registration", static_cast<std::size_t>(k), static_cast<std::size_t>(n));
    // Frames of an earlier map: their stored poses step to step are no odometry (they
    // already hold the registration the front end measures again), unless configured.
    const bool odometry = config_.odometry_constraints && (config_.odometry_between_prior_frames || !prior_at(k));
    loops_.travelled(front_.add_frame(k, odometry, &network_));
    bool resolve = config_.loops.enabled && loops_.close_loops(k, &network_);
    // A new GPS window (the exit of the blocked area) corrects the drift like a loop does.
    std::size_t seen = 0;
    for (const auto& w : windows)
      if (gps_[w.begin].timestamp_s <= network_.frame(k).timestamp_s) ++seen;
    if (seen > gps_seen_) resolve = resolve || seen > 1, gps_seen_ = seen;
    if (resolve) {
      solve(k + 1, Solve::kIncremental);
      loops_.reset();
    }
  }
  report("registration", static_cast<std::size_t>(n), static_cast<std::size_t>(n));
}

optimization::OptimizationResult Builder::solve(int node_limit, Solve mode) {
  const bool final = mode == Solve::kFinal;
  const bool robust = mode != Solve::kFinal;
  optimization::PoseGraph graph;
  for (int k = 0; k < node_limit; ++k) graph.add_node(network_.pose(k));
  for (const auto& p : priors_)  // frames of an earlier map: they may move within their uncertainty
    if (p.frame < node_limit) graph.add_prior(p.frame, p.pose, p.covariance);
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
  optimization::OptimizerConfig oc = config_.optimizer;
  oc.compute_covariances = final && config_.optimizer.compute_covariances;
  if (mode == Solve::kIncremental) oc.max_rounds = std::min(oc.max_rounds, 3);
  optimization::OptimizationResult r = optimization::optimize(graph, oc);
  if (r.ok())
    for (int k = 0; k < node_limit; ++k) network_.pose(k) = r.poses[static_cast<std::size_t>(k)];
  if (mode == Solve::kIncremental) ++result_.incremental_solves;
  return r;
}

// Robust variance component estimation: after a solve, the squared Mahalanobis distance
// of a class of constraints should follow chi-square with 3 dof (median 2.366); the
// class's covariances are scaled until it does.
void Builder::calibrate() {
  constexpr double kMedianChi2Dof3 = 2.3660;
  const auto& links = network_.links();
  for (int round = 0; round < config_.calibration_rounds; ++round) {
    const optimization::OptimizationResult r = solve(network_.size(), Solve::kRobust);
    if (!r.ok()) return;
    std::vector<double> reg;
    for (std::size_t k = 0; k < links.size() && k < r.mahalanobis.relative.size(); ++k)
      if (links[k].kind != NetworkEdge::Kind::kOdometry)
        reg.push_back(r.mahalanobis.relative[k] * r.mahalanobis.relative[k]);
    // Only registration: odometry errors are systematic (scale, turn bias), so its
    // residuals say little about its variance; the front end measured its spread.
    if (reg.empty()) return;
    const double f_reg = median(std::move(reg)) / kMedianChi2Dof3;
    registration_scale_ *= f_reg;
    if (std::abs(f_reg - 1.0) < 0.1) return;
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

void Builder::collect_stats() {
  const FrontEndStats& f = front_.stats();
  const LoopStats& l = loops_.stats();
  result_.sequential = f.sequential;
  result_.fallback_searches = f.fallback_searches;
  result_.fallback_found = f.fallback_found;
  result_.odometry_inflation = f.odometry_inflation;
  result_.loops = l.loops;
  result_.dense = l.dense;
  result_.loops_unconfirmed = l.loops_unconfirmed;
  result_.correlative_searches = l.correlative_searches;
  result_.correlative_found = l.correlative_found;
}

MappingResult Builder::run() {
  const int n = network_.size();
  if (n < 2) {
    result_.message = "a map needs at least 2 frames, got " + std::to_string(n);
    return result_;
  }
  auto t0 = Clock::now();
  initialise();
  result_.georeferenced = !gps_.empty();
  time_stage("initialise", t0);

  t0 = Clock::now();
  build_network();
  time_stage("registration", t0);
  if (!check_drives()) return result_;

  t0 = Clock::now();
  solve(n, Solve::kRobust);
  for (int pass = 0; config_.dense.enabled && pass < config_.dense.passes; ++pass) {
    loops_.dense_pass(&network_, [&](std::size_t done, std::size_t total) { report("dense overlap", done, total); });
    solve(n, Solve::kRobust);
  }
  time_stage("dense overlap", t0);

  t0 = Clock::now();
  if (config_.calibrate_covariances) calibrate();
  result_.registration_scale = registration_scale_ * config_.icp_covariance_scale;
  result_.odometry_scale = odometry_scale_;
  // The robust solve finds the registration constraints the network contradicts; they
  // are dropped, and the inliers are solved once more by plain least squares (the
  // Lu-Milios rounds proper, which converge in a few rounds).
  optimization::OptimizationResult robust = solve(n, Solve::kRobust);
  for (int pass = 0; pass < 2 && robust.ok(); ++pass) {
    const std::size_t dropped = drop_outliers(robust.mahalanobis.relative);
    if (dropped == 0) break;
    result_.outliers_dropped += dropped;
    robust = solve(n, Solve::kRobust);
  }
  if (!check_drives()) return result_;
  result_.final_solve = solve(n, Solve::kFinal);
  time_stage("optimisation", t0);
  collect_stats();

  if (!result_.final_solve.ok()) {
    result_.message = std::string("map optimisation failed: ") + to_string(result_.final_solve.status) + ": " +
                      result_.final_solve.message;
    return result_;
  }
  result_.ok = true;
  result_.poses = network_.poses();
  result_.gps_fit = gps_fit_report(network_.frames(), network_.poses(), gps_, config_.gps);
  result_.covariances = result_.final_solve.covariances;
  for (const auto& l : network_.links()) result_.edges.push_back({l.from, l.to, l.kind});
  return result_;
}

}  // namespace

MappingResult build_map(const std::vector<KeyFrame>& frames, const std::vector<GpsObservation>& gps,
                        const MappingConfig& config, const ProgressCallback& progress) {
  return build_map(frames, gps, {}, config, progress);
}

MappingResult build_map(const std::vector<KeyFrame>& frames, const std::vector<GpsObservation>& gps,
                        const std::vector<FramePrior>& priors, const MappingConfig& config,
                        const ProgressCallback& progress) {
  const DriveLayout layout = drive_layout(frames);
  MappingResult bad;
  if (!layout.ok) return bad.message = layout.message, bad;
  const int drives = static_cast<int>(layout.spans.size());
  for (const auto& g : gps)
    if (g.drive < 0 || g.drive >= std::max(drives, 1))
      return bad.message = "a GPS fix of drive " + std::to_string(g.drive) + ", which has no frames", bad;
  for (const auto& p : priors)
    if (p.frame < 0 || p.frame >= static_cast<int>(frames.size()))
      return bad.message = "a pose prior on frame " + std::to_string(p.frame) + ", which does not exist", bad;
  if (drives <= 1) return Builder(frames, gps, priors, 1, config, progress).run();
  // One timeline: the time-based steps (GPS windows, the frame nearest a fix) never mix drives.
  const double gap_s = 10.0 * std::max(config.gps.window_gap_s, config.gps.max_time_to_frame_s) + 1000.0;
  const DriveTimeline timeline = make_timeline(frames, gps, drives, gap_s);
  const std::vector<KeyFrame> shifted = on_timeline(frames, timeline);
  return Builder(shifted, on_timeline(gps, timeline), priors, drives, config, progress).run();
}

}  // namespace umbra::mapping
