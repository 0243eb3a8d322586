#include "mapping/map_builder.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <set>
#include <utility>

#include "mapping/loop_candidates.hpp"
#include "mapping/motion_prior.hpp"

namespace umbra::mapping {
namespace {

using Clock = std::chrono::steady_clock;

struct Link {
  int from = 0, to = 0;
  Pose2 measurement;
  Eigen::Matrix3d covariance = Eigen::Matrix3d::Identity();
  NetworkEdge::Kind kind = NetworkEdge::Kind::kSequential;
};

// A verified loop match waiting for others to confirm its correction: applying
// `correction` on the left to the estimate of frame `to` gives the pose the match implies.
struct PendingClosure {
  Link link;
  Pose2 correction;
};

Eigen::Vector2d scan_centre(const ScanPoints& s) {
  Eigen::Vector2d c = Eigen::Vector2d::Zero();
  for (const auto& p : s.points) c += p;
  return s.empty() ? c : Eigen::Vector2d(c / static_cast<double>(s.size()));
}

class Builder {
 public:
  Builder(const std::vector<KeyFrame>& frames, const std::vector<GpsObservation>& gps, const MappingConfig& config,
          const ProgressCallback& progress)
      : result_(), frames_(frames), gps_(reject_gps_outliers(gps, config.gps, &result_.gps_outliers)),
        config_(config), progress_(progress) {}

  MappingResult run();

 private:
  void initialise();
  void add_sequential(int k);
  void add_long_links(int k);
  registration::ReferenceScan local_submap(int last, int frames) const;
  bool close_loops(int k);
  void dense_pass();
  void calibrate();
  std::size_t drop_outliers(const std::vector<double>& mahalanobis);
  /// kIncremental: while closing loops (few rounds, GPS seen so far); kRobust: the whole
  /// network with robust kernels; kFinal: inliers by least squares, with covariances.
  enum class Solve { kIncremental, kRobust, kFinal };
  optimization::OptimizationResult solve(int node_limit, Solve mode);
  bool try_link(int i, int k, const registration::IcpPrior& prior, NetworkEdge::Kind kind, double min_inlier);
  bool confirm_pending(int k);
  bool try_link(const registration::ReferenceScan& reference, int i, int k, const registration::IcpPrior& prior,
                NetworkEdge::Kind kind, double min_inlier);
  void report(const std::string& stage, std::size_t done, std::size_t total) const {
    if (progress_) progress_(stage, done, total);
  }
  void time_stage(const std::string& name, Clock::time_point start) {
    result_.times.push_back({name, std::chrono::duration<double>(Clock::now() - start).count()});
  }

  MappingResult result_;  // before gps_, whose initialiser fills its outlier count
  const std::vector<KeyFrame>& frames_;
  const std::vector<GpsObservation> gps_;
  const MappingConfig& config_;
  const ProgressCallback& progress_;
  std::vector<registration::ReferenceScan> refs_;
  std::vector<Eigen::Vector2d> centres_;
  std::vector<Pose2> poses_;
  std::vector<Link> links_;
  std::vector<PendingClosure> pending_;
  std::set<std::pair<int, int>> linked_;
  double travel_since_closure_m_ = 0.0;
  std::vector<double> travel_at_;  // path length from the first frame to each frame
  double registration_scale_ = 1.0;  // variance components (calibrate())
  double odometry_scale_ = 1.0;
  std::size_t gps_seen_ = 0;
};

void Builder::initialise() {
  refs_.reserve(frames_.size());
  for (const auto& f : frames_) refs_.emplace_back(f.scan), centres_.push_back(scan_centre(f.scan));
  Pose2 odometry_to_map;  // identity: the odometry frame when there is no GPS
  const auto windows = split_windows(gps_, config_.gps.window_gap_s);
  if (!windows.empty()) {
    result_.initial_alignment = align_odometry(gps_, windows.front(), config_.gps);
    if (result_.initial_alignment.ok) {
      odometry_to_map = result_.initial_alignment.odometry_to_map;
    } else {
      // Too short a window for a heading: place the first fix, keep the odometry heading.
      const auto& g = gps_[windows.front().begin];
      const Eigen::Vector2d a = g.odometry.transform(config_.gps.antenna_in_robot_m);
      odometry_to_map = Pose2(g.position_m.x() - a.x(), g.position_m.y() - a.y(), 0.0);
    }
  }
  for (const auto& f : frames_) poses_.push_back(odometry_to_map * f.odometry);
  travel_at_.assign(frames_.size(), 0.0);
  result_.initial_poses = poses_;
}

bool Builder::try_link(int i, int k, const registration::IcpPrior& prior, NetworkEdge::Kind kind,
                       double min_inlier) {
  return try_link(refs_[static_cast<std::size_t>(i)], i, k, prior, kind, min_inlier);
}

bool Builder::try_link(const registration::ReferenceScan& reference, int i, int k,
                       const registration::IcpPrior& prior, NetworkEdge::Kind kind, double min_inlier) {
  const registration::IcpResult r =
      registration::align(reference, frames_[static_cast<std::size_t>(k)].scan, prior, config_.icp);
  if (!r.trusted || r.inlier_ratio < min_inlier) return false;
  links_.push_back({i, k, r.pose, config_.icp_covariance_scale * r.covariance, kind});
  linked_.insert({i, k});
  return true;
}

// The scans of frames [last - frames + 1, last] in the coordinates of `last`, placed by
// the current estimate.
registration::ReferenceScan Builder::local_submap(int last, int frames) const {
  ScanPoints merged;
  const Pose2 inv = poses_[static_cast<std::size_t>(last)].inverse();
  for (int j = std::max(0, last - frames + 1); j <= last; ++j) {
    const Pose2 rel = inv * poses_[static_cast<std::size_t>(j)];
    const ScanPoints& s = frames_[static_cast<std::size_t>(j)].scan;
    for (std::size_t p = 0; p < s.size(); ++p) {
      merged.points.push_back(rel.transform(s.points[p]));
      merged.normals.push_back(rel.rotate(s.normals[p]));
    }
  }
  return registration::ReferenceScan(std::move(merged));
}

void Builder::add_sequential(int k) {
  const auto& fk = frames_[static_cast<std::size_t>(k)];
  bool have_previous = false;
  Pose2 previous_step;
  for (int j = k - 1; j >= std::max(0, k - config_.sequential.neighbours); --j) {
    const auto& fj = frames_[static_cast<std::size_t>(j)];
    const registration::IcpPrior prior = odometry_prior(fj.odometry, fk.odometry, config_.odometry_noise);
    ++result_.sequential.tried;
    const bool submap = j == k - 1 && config_.sequential.submap_frames > 1;
    const bool linked = submap ? try_link(local_submap(j, config_.sequential.submap_frames), j, k, prior,
                                          NetworkEdge::Kind::kSequential, config_.sequential.min_inlier_ratio)
                               : try_link(j, k, prior, NetworkEdge::Kind::kSequential, config_.sequential.min_inlier_ratio);
    if (linked) {
      ++result_.sequential.kept;
      if (j == k - 1) have_previous = true, previous_step = links_.back().measurement;
    }
  }
  const auto& prev = frames_[static_cast<std::size_t>(k - 1)];
  const OdometryConstraint odo = odometry_constraint(prev.odometry, fk.odometry, config_.odometry_noise);
  if (config_.odometry_constraints) links_.push_back({k - 1, k, odo.measurement, odo.covariance, NetworkEdge::Kind::kOdometry});
  // Dead-reckon the new frame from the best relative motion we have.
  const Pose2 step = have_previous ? previous_step : odo.measurement;
  poses_[static_cast<std::size_t>(k)] = poses_[static_cast<std::size_t>(k - 1)] * step;
  travel_since_closure_m_ += std::hypot(step.x, step.y);
  travel_at_[static_cast<std::size_t>(k)] = travel_at_[static_cast<std::size_t>(k - 1)] + std::hypot(step.x, step.y);
}

void Builder::add_long_links(int k) {
  const auto& sc = config_.sequential;
  for (int gap : sc.long_gaps) {
    const int j = k - gap;
    if (gap <= sc.neighbours || j < 0) continue;
    const double path = travel_at_[static_cast<std::size_t>(k)] - travel_at_[static_cast<std::size_t>(j)];
    if (path > sc.max_long_link_m) break;
    registration::IcpPrior prior;
    prior.guess = poses_[static_cast<std::size_t>(j)].between(poses_[static_cast<std::size_t>(k)]);
    prior.sigma_translation_m = sc.long_sigma_translation_m + sc.long_sigma_translation_per_m * path;
    prior.sigma_rotation_rad = deg_to_rad(sc.long_sigma_rotation_deg + sc.long_sigma_rotation_deg_per_m * path);
    ++result_.sequential.tried;
    if (try_link(j, k, prior, NetworkEdge::Kind::kSequential, sc.min_inlier_ratio)) ++result_.sequential.kept;
  }
}

bool Builder::close_loops(int k) {
  const auto& lc = config_.loops;
  CandidateQuery q;
  q.frame = k;
  q.last_candidate = k - lc.min_index_gap;
  if (q.last_candidate < 0) return false;
  // The drift between frames i and k grows with the path between them, but no more
  // than the travel since the last loop closure pulled the estimate together.
  auto drift_m = [&](int i) {
    return std::min(travel_since_closure_m_,
                    travel_at_[static_cast<std::size_t>(k)] - travel_at_[static_cast<std::size_t>(i)]);
  };
  q.radius_of = [&](int i) { return std::min(lc.max_radius_m, lc.base_radius_m + lc.radius_per_m * drift_m(i)); };
  q.centre_radius_m = lc.max_centre_distance_m + lc.radius_per_m * travel_since_closure_m_;
  q.visit_gap = lc.visit_gap;
  q.max_candidates = lc.max_candidates;
  const std::vector<int> candidates = find_candidates(poses_, centres_, q);
  bool moved = false;
  for (int i : candidates) {
    const double drift = drift_m(i);
    registration::IcpPrior prior;
    prior.guess = poses_[static_cast<std::size_t>(i)].between(poses_[static_cast<std::size_t>(k)]);
    prior.sigma_translation_m =
        std::min(lc.max_sigma_translation_m, lc.base_sigma_translation_m + lc.sigma_translation_per_m * drift);
    prior.sigma_rotation_rad = deg_to_rad(
        std::min(lc.max_sigma_rotation_deg, lc.base_sigma_rotation_deg + lc.sigma_rotation_deg_per_m * drift));
    ++result_.loops.tried;
    if (prior.sigma_translation_m > lc.correlative_above_sigma_m) {
      registration::SearchWindow window;
      window.translation_m = 3.0 * prior.sigma_translation_m;
      window.rotation_rad = 3.0 * prior.sigma_rotation_rad;
      ++result_.correlative_searches;
      const registration::CorrelativeResult c = registration::correlative_match(
          frames_[static_cast<std::size_t>(i)].scan, frames_[static_cast<std::size_t>(k)].scan, prior.guess, window,
          lc.correlative);
      if (!c.found) continue;
      ++result_.correlative_found;
      prior.guess = c.pose;
      prior.sigma_translation_m = lc.refine_sigma_translation_m;
      prior.sigma_rotation_rad = deg_to_rad(lc.refine_sigma_rotation_deg);
    }
    if (!try_link(i, k, prior, NetworkEdge::Kind::kLoop, lc.min_inlier_ratio)) continue;
    const Link link = links_.back();
    const Pose2 implied = poses_[static_cast<std::size_t>(i)] * link.measurement;
    const Pose2 correction = implied * poses_[static_cast<std::size_t>(k)].inverse();
    const double shift = translation_distance(implied, poses_[static_cast<std::size_t>(k)]);
    if (shift <= lc.group_above_correction_m) {
      ++result_.loops.kept;
      if (shift > lc.reoptimise_correction_m) moved = true;
      continue;
    }
    links_.pop_back();  // large: wait for confirmation
    linked_.erase({i, k});
    pending_.push_back({link, correction});
  }
  if (confirm_pending(k)) moved = true;
  return moved;
}

// Accepts every pending closure that belongs to a group of at least group_size closures
// (from distinct frames) whose corrections agree; drops pending closures that are too old.
bool Builder::confirm_pending(int k) {
  const auto& lc = config_.loops;
  const double tol_rad = deg_to_rad(lc.group_tolerance_deg);
  auto agree = [&](const PendingClosure& a, const PendingClosure& b) {
    const Pose2& at = poses_[static_cast<std::size_t>(a.link.to)];
    const Pose2 pa = a.correction * at, pb = b.correction * at;
    return translation_distance(pa, pb) <= lc.group_tolerance_m && heading_distance(pa, pb) <= tol_rad;
  };
  std::vector<bool> accept(pending_.size(), false);
  for (std::size_t a = 0; a < pending_.size(); ++a) {
    std::set<int> frames{pending_[a].link.to};
    for (std::size_t b = 0; b < pending_.size(); ++b)
      if (b != a && agree(pending_[a], pending_[b])) frames.insert(pending_[b].link.to);
    if (static_cast<int>(frames.size()) >= lc.group_size) accept[a] = true;
  }
  bool any = false;
  std::vector<PendingClosure> still;
  for (std::size_t a = 0; a < pending_.size(); ++a) {
    if (accept[a]) {
      links_.push_back(pending_[a].link);
      linked_.insert({pending_[a].link.from, pending_[a].link.to});
      ++result_.loops.kept;
      any = true;
    } else if (k - pending_[a].link.to < lc.group_window_frames) {
      still.push_back(pending_[a]);
    } else {
      ++result_.loops_unconfirmed;
    }
  }
  pending_.swap(still);
  return any;
}

optimization::OptimizationResult Builder::solve(int node_limit, Solve mode) {
  const bool final = mode == Solve::kFinal;
  const bool robust = mode != Solve::kFinal;
  optimization::PoseGraph graph;
  for (int k = 0; k < node_limit; ++k) graph.add_node(poses_[static_cast<std::size_t>(k)]);
  for (const auto& l : links_) {
    if (l.from >= node_limit || l.to >= node_limit) continue;
    // Registration can be wrong (a false minimum passes every local test); odometry
    // cannot be wrong that way and stays the non-robust backbone of the network.
    const bool registration = l.kind != NetworkEdge::Kind::kOdometry;
    const double scale = registration ? registration_scale_ : odometry_scale_;
    graph.add_relative(l.from, l.to, l.measurement, scale * l.covariance,
                       registration && robust ? optimization::RobustKernel::cauchy(config_.robust_scale)
                                              : optimization::RobustKernel::none());
  }
  const double t_limit = frames_[static_cast<std::size_t>(node_limit - 1)].timestamp_s;
  std::vector<GpsObservation> gps;
  for (const auto& g : gps_)
    if (mode != Solve::kIncremental || g.timestamp_s <= t_limit) gps.push_back(g);
  const GpsConstraintStats stats =
      add_gps_constraints(frames_, gps, config_.gps, static_cast<std::size_t>(node_limit), &graph);
  if (final) result_.gps = stats;
  optimization::OptimizerConfig oc = config_.optimizer;
  oc.compute_covariances = final && config_.optimizer.compute_covariances;
  if (mode == Solve::kIncremental) oc.max_rounds = std::min(oc.max_rounds, 3);
  optimization::OptimizationResult r = optimization::optimize(graph, oc);
  if (r.ok())
    for (int k = 0; k < node_limit; ++k) poses_[static_cast<std::size_t>(k)] = r.poses[static_cast<std::size_t>(k)];
  if (mode == Solve::kIncremental) ++result_.incremental_solves;
  return r;
}

// Robust variance component estimation: after a solve, the squared Mahalanobis distance
// of a class of constraints should follow chi-square with 3 dof (median 2.366); the
// class's covariances are scaled until it does.
void Builder::calibrate() {
  constexpr double kMedianChi2Dof3 = 2.3660;
  for (int round = 0; round < config_.calibration_rounds; ++round) {
    const optimization::OptimizationResult r = solve(static_cast<int>(frames_.size()), Solve::kRobust);
    if (!r.ok()) return;
    std::vector<double> reg, odo;
    for (std::size_t k = 0; k < links_.size() && k < r.mahalanobis.relative.size(); ++k) {
      const double d2 = r.mahalanobis.relative[k] * r.mahalanobis.relative[k];
      (links_[k].kind == NetworkEdge::Kind::kOdometry ? odo : reg).push_back(d2);
    }
    auto median = [](std::vector<double> v) {
      if (v.empty()) return kMedianChi2Dof3;
      std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(v.size() / 2), v.end());
      return v[v.size() / 2];
    };
    // Only registration: odometry errors are systematic (scale, turn bias), so its
    // residuals say little about its variance; its model stays as configured.
    (void)odo;
    const double f_reg = median(reg) / kMedianChi2Dof3;
    registration_scale_ *= f_reg;
    if (std::abs(f_reg - 1.0) < 0.1) return;
  }
}

std::size_t Builder::drop_outliers(const std::vector<double>& mahalanobis) {
  std::vector<Link> kept;
  std::size_t dropped = 0;
  for (std::size_t k = 0; k < links_.size(); ++k) {
    const double d = k < mahalanobis.size() ? mahalanobis[k] : 0.0;
    if (links_[k].kind != NetworkEdge::Kind::kOdometry && d > config_.max_mahalanobis) {
      ++dropped;
      continue;
    }
    kept.push_back(links_[k]);
  }
  links_.swap(kept);
  return dropped;
}

void Builder::dense_pass() {
  const auto& dc = config_.dense;
  const int n = static_cast<int>(frames_.size());
  for (int k = 0; k < n; ++k) {
    report("dense overlap", static_cast<std::size_t>(k), static_cast<std::size_t>(n));
    CandidateQuery q;
    q.frame = k;
    q.last_candidate = k - config_.loops.min_index_gap;
    if (q.last_candidate < 0) continue;
    q.radius_m = dc.radius_m;
    q.centre_radius_m = dc.max_centre_distance_m;
    q.visit_gap = config_.loops.visit_gap;
    q.max_candidates = dc.max_per_frame;
    for (int i : find_candidates(poses_, centres_, q)) {
      if (linked_.count({i, k})) continue;
      registration::IcpPrior prior;
      prior.guess = poses_[static_cast<std::size_t>(i)].between(poses_[static_cast<std::size_t>(k)]);
      prior.sigma_translation_m = dc.sigma_translation_m;
      prior.sigma_rotation_rad = deg_to_rad(dc.sigma_rotation_deg);
      ++result_.dense.tried;
      if (try_link(i, k, prior, NetworkEdge::Kind::kDense, config_.loops.min_inlier_ratio)) ++result_.dense.kept;
    }
  }
  report("dense overlap", static_cast<std::size_t>(n), static_cast<std::size_t>(n));
}

MappingResult Builder::run() {
  const int n = static_cast<int>(frames_.size());
  if (n < 2) {
    result_.message = "a map needs at least 2 frames, got " + std::to_string(n);
    return result_;
  }
  auto t0 = Clock::now();
  initialise();
  result_.georeferenced = !gps_.empty();
  time_stage("initialise", t0);

  t0 = Clock::now();
  const auto windows = split_windows(gps_, config_.gps.window_gap_s);
  for (int k = 1; k < n; ++k) {
    report("registration", static_cast<std::size_t>(k), static_cast<std::size_t>(n));
    add_sequential(k);
    add_long_links(k);
    bool resolve = config_.loops.enabled && close_loops(k);
    // A new GPS window (the exit of the blocked area) corrects the drift like a loop does.
    std::size_t seen = 0;
    for (const auto& w : windows)
      if (gps_[w.begin].timestamp_s <= frames_[static_cast<std::size_t>(k)].timestamp_s) ++seen;
    if (seen > gps_seen_) resolve = resolve || seen > 1, gps_seen_ = seen;
    if (resolve) {
      solve(k + 1, Solve::kIncremental);
      travel_since_closure_m_ = 0.0;
    }
  }
  report("registration", static_cast<std::size_t>(n), static_cast<std::size_t>(n));
  time_stage("registration", t0);

  t0 = Clock::now();
  solve(n, Solve::kRobust);
  for (int pass = 0; config_.dense.enabled && pass < config_.dense.passes; ++pass) {
    dense_pass();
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
  result_.final_solve = solve(n, Solve::kFinal);
  time_stage("optimisation", t0);

  if (!result_.final_solve.ok()) {
    result_.message = std::string("map optimisation failed: ") + to_string(result_.final_solve.status) + ": " +
                      result_.final_solve.message;
    return result_;
  }
  result_.ok = true;
  result_.poses = poses_;
  result_.covariances = result_.final_solve.covariances;
  for (const auto& l : links_) result_.edges.push_back({l.from, l.to, l.kind});
  return result_;
}

}  // namespace

MappingResult build_map(const std::vector<KeyFrame>& frames, const std::vector<GpsObservation>& gps,
                        const MappingConfig& config, const ProgressCallback& progress) {
  return Builder(frames, gps, config, progress).run();
}

}  // namespace umbra::mapping
