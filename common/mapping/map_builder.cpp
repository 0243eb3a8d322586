#include "mapping/map_builder.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <deque>
#include <limits>
#include <utility>

#include "core/angles.hpp"
#include "core/cpu_time.hpp"
#include "core/order_statistics.hpp"
#include "mapping/builder.hpp"
#include "mapping/drives.hpp"

namespace umbra::mapping {
namespace detail {
namespace {

// The loop closures of frame k among the links added since `first`.
std::vector<Link> closures_of(const Network& network, int k, std::size_t first) {
  std::vector<Link> out;
  const auto& links = network.links();
  for (std::size_t i = first; i < links.size(); ++i)
    if (links[i].to == k && links[i].kind == NetworkEdge::Kind::kLoop) out.push_back(links[i]);
  return out;
}

// Frames this far behind the newest one are never registered against again by the
// front end (its predecessors and long links).
int release_lag(const SequentialConfig& c) {
  int lag = c.neighbours;
  for (int g : c.long_gaps) lag = std::max(lag, g);
  return lag + 1;
}

}  // namespace

// `gps` on the timeline; the frames come from `feed` in their drives' own time.
Builder::Builder(FrameFeed& feed, const std::vector<GpsObservation>& gps, const std::vector<FramePrior>& priors,
                 const StreamLayout& layout, const MappingConfig& config, const ProgressCallback& progress)
    : result_(), gps_(reject_gps_outliers(gps, config.gps, &result_.gps_outliers)),
      priors_(priors), drives_(std::max(layout.drives, 1)), config_(config), progress_(progress),
      front_(config.sequential, config.odometry_noise, config.icp, config.loops.correlative,
             config.icp_covariance_scale),
      loops_(config.loops, config.dense, config.icp, config.icp_covariance_scale), grid_(config.budget.radius_m),
      feed_(feed), timeline_(layout.timeline), max_revisit_scans_(layout.max_revisit_scans) {
  timeline_.offset_s.resize(static_cast<std::size_t>(drives_), 0.0);
  int last = -1;
  for (const auto& p : priors) last = std::max(last, p.frame);
  has_prior_.assign(static_cast<std::size_t>(last + 1), false);
  for (const auto& p : priors) has_prior_[static_cast<std::size_t>(p.frame)] = true;
  stored_.assign(has_prior_.size(), -1);
  for (std::size_t i = 0; i < priors.size(); ++i)
    if (priors[i].stored)
      stored_[static_cast<std::size_t>(priors[i].frame)] = static_cast<int>(i), stored_end_ = std::max(stored_end_, priors[i].frame + 1);
  frameless_.assign(static_cast<std::size_t>(drives_), false);
  for (int d : layout.frameless_drives)
    if (d >= 0 && d < drives_) frameless_[static_cast<std::size_t>(d)] = true;
}

bool Builder::skips_frameless(int a, int b) const {
  for (int d = a + 1; d < b; ++d)
    if (d < 0 || d >= drives_ || !frameless_[static_cast<std::size_t>(d)]) return false;
  return true;
}

// Section 3.3, per drive: each drive's odometry aligned by its own entry window.
// The frames' poses follow as they arrive (pull).
void Builder::initialise() {
  odometry_to_map_.assign(static_cast<std::size_t>(drives_), Pose2());  // identity without GPS
  for (int d = 0; d < drives_; ++d) {
    const DriveAlignment a = align_drive(gps_, d, config_.gps);
    odometry_to_map_[static_cast<std::size_t>(d)] = a.odometry_to_map;
    result_.drive_alignments.push_back(a.fit);
    if (d == 0) result_.initial_alignment = a.fit;
  }
}

bool Builder::pull() {
  KeyFrame f;
  if (feed_broken_ || !fetch(&f)) return false;
  const int k = network_.size();
  const int previous = k == 0 ? -1 : network_.frame(k - 1).drive;
  const std::string where = "frame " + std::to_string(k) + " (drive " + std::to_string(f.drive) + ")";
  if (f.drive != previous && !(f.drive > previous && skips_frameless(previous, f.drive)))
    result_.message = where + " follows drive " + std::to_string(previous) +
                      ": drives must be numbered 0, 1, ... in order, each drive's frames together";
  else if (f.drive >= drives_)
    result_.message = where + ": the layout has " + std::to_string(drives_) + " drives";
  else if (f.drive == previous && !(f.timestamp_s > own_time_s_.back()))
    result_.message = where + ": the time does not increase within the drive";
  if (!result_.message.empty()) return feed_broken_ = true, false;
  own_time_s_.push_back(f.timestamp_s);
  f.timestamp_s += timeline_.shift(f.drive);
  const Pose2 pose = odometry_to_map_[static_cast<std::size_t>(f.drive)] * f.odometry;
  network_.append(std::move(f));
  network_.pose(k) = pose;
  result_.initial_poses.push_back(pose);
  places_.emplace_back();
  return true;
}

// Frames that are no map frame are never registered against again once this far behind
// the newest one (the front end's predecessors, long links and local map): their scans go.
// The first max_revisit_scans of them keep theirs for the self-check.
void Builder::release_if_passed(int freed) {
  if (freed < 0 || role(freed) == Role::kMapFrame) return;
  if (revisit_scans_kept_ < max_revisit_scans_) {
    ++revisit_scans_kept_;
    network_.release_reference(freed);
    return;
  }
  network_.release_scan(freed);
}

bool Builder::check_drives() {
  if (drives_ <= 1) return true;
  std::vector<bool> anchored(static_cast<std::size_t>(drives_), false);
  for (const auto& g : gps_) anchored[static_cast<std::size_t>(g.drive)] = true;
  for (const auto& p : priors_)
    if (p.anchor) anchored[static_cast<std::size_t>(network_.frame(p.frame).drive)] = true;
  result_.drive_parts = drive_parts(network_.frames(), network_.links(), anchored, drives_);
  DriveParts& parts = result_.drive_parts;
  for (std::size_t p = parts.parts.size(); p-- > 0;) {  // a drive without frames has no place to share
    auto& drives = parts.parts[p];
    drives.erase(std::remove_if(drives.begin(), drives.end(),
                                [&](int d) { return frameless_[static_cast<std::size_t>(d)]; }),
                 drives.end());
    if (drives.empty()) {
      parts.parts.erase(parts.parts.begin() + static_cast<std::ptrdiff_t>(p));
      parts.anchored.erase(parts.anchored.begin() + static_cast<std::ptrdiff_t>(p));
    }
  }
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
  const auto windows = split_windows(gps_, config_.gps.window_gap_s);
  const int lag = release_lag(config_.sequential);
  const int scan_lag = std::max(lag, config_.sequential.local_map_max_frames + 1);
  places_.front().role = Role::kMapFrame;
  map_frames_.assign(1, 0);
  grid_.rebuild(map_frames_, network_.poses());
  const std::size_t expected = feed_.expected();
  for (int k = 1; k < network_.size() || pull(); ++k) {
    if (expected > 0) report("registration", static_cast<std::size_t>(k), expected);
    const bool near_gps = in_gps_window(network_.frame(k).timestamp_s, windows) || leads_into_gps(k, windows);
    bool resolve = false;
    const bool same_drive = network_.frame(k).drive == network_.frame(k - 1).drive;
    bool followed = false;
    if (role(k - 1) == Role::kGhost && same_drive && !prior_at(k)) {
      CpuTimer timer(&result_.costs.following_s);
      ++result_.costs.follow_attempts;
      followed = follow_on_map(k, near_gps, &resolve);
    }
    if (!followed) resolve = register_frame(k, near_gps) || resolve;
    if (k - lag >= 0 && role(k - lag) != Role::kMapFrame) network_.release_reference(k - lag);
    release_if_passed(k - scan_lag);
    // A new GPS window (the exit of the blocked area) corrects the drift like a loop does.
    std::size_t seen = 0;
    for (const auto& w : windows)
      if (gps_[w.begin].timestamp_s <= network_.frame(k).timestamp_s) ++seen;
    bool window = false;
    if (seen > gps_seen_) window = seen > 1, gps_seen_ = seen;
    if (resolve || window) {
      ++(window ? result_.costs.whole_for_gps : result_.costs.whole_for_large);
      solve(k + 1, Solve::kIncremental);
      loops_.reset();
    }
  }
  const int n = network_.size();
  for (int k = std::max(0, n - scan_lag); k < n; ++k) release_if_passed(k);
  const double lead_sigma_m = config_.budget.gps_lead_sigma_m;
  double lo = 0.0, hi = std::max(0.0, config_.budget.gps_lead_m);  // chain_variance_m2 grows with the path
  if (chain_variance_m2(hi) <= lead_sigma_m * lead_sigma_m) lo = hi;
  for (int i = 0; i < 50 && hi - lo > 0.1; ++i) {
    const double mid = 0.5 * (lo + hi);
    (chain_variance_m2(mid) <= lead_sigma_m * lead_sigma_m ? lo : hi) = mid;
  }
  result_.costs.gps_lead_m = lo;
  if (expected > 0) report("registration", static_cast<std::size_t>(n), static_cast<std::size_t>(n));
}

// Closes loops from frame k; with `snap`, a small closure ties the newest frame to the
// map: the estimate follows it (and the next frames from it) without any solve.
LoopCloser::Correction Builder::close_loops(int k, bool snap, std::vector<Link>* closures) {
  using Correction = LoopCloser::Correction;
  const std::size_t first = network_.links().size();
  const Correction c = config_.loops.enabled ? loops_.close_loops(k, map_frames_, &network_) : Correction::kNone;
  *closures = closures_of(network_, k, first);
  Pose2 snapped;
  if (snap && c != Correction::kLarge && pose_from_closures(network_, *closures, &snapped))
    network_.pose(k) = snapped, loops_.reset();
  return c;
}

// The full step: the front end, loop closing, and the frame's place in the budget.
// True when the whole network should be solved again.
bool Builder::register_frame(int k, bool near_gps) {
  if (stored(k)) {
    place_stored(k);
    return false;
  }
  const std::size_t step_first = network_.links().size();
  // Frames of an earlier map: their stored poses step to step are no odometry (they
  // already hold the registration the front end measures again), unless configured.
  const bool odometry = config_.odometry_constraints && (config_.odometry_between_prior_frames || !prior_at(k));
  ++result_.costs.full_steps;
  {
    CpuTimer timer(&result_.costs.front_end_s);
    loops_.travelled(front_.add_frame(k, odometry, &network_, role(k - 1) == Role::kGhost));
  }
  measure_chain(k, step_first);
  std::vector<Link> closures;
  LoopCloser::Correction c = LoopCloser::Correction::kNone;
  {
    CpuTimer timer(&result_.costs.loop_closing_s);
    c = close_loops(k, config_.loops.snap_to_closures, &closures);
  }
  const int anchor = last_anchor_;
  if (!closures.empty()) last_anchor_ = k;
  // A small correction: the recent frames follow the map, which stays where it is (a
  // solve of the last frames only, its cost independent of the network's size).
  if (c == LoopCloser::Correction::kSmall) {
    solve(k + 1, Solve::kIncremental, first_free(k, closures));
    loops_.reset();
  }
  bool whole = c == LoopCloser::Correction::kLarge;
  const int span_first = whole ? drift_span(k, step_first, anchor) : 0;
  if (span_first > 0) {
    solve(k + 1, Solve::kIncremental, span_first);
    loops_.reset();
    whole = false, ++result_.costs.large_made_local;
  }
  place_frame(k, closures, near_gps, step_first);
  return whole;
}

bool Builder::fetch(KeyFrame* f) {
  if (lookahead_.empty()) return !feed_broken_ && feed_.next(f);
  *f = std::move(lookahead_.front());
  lookahead_.pop_front();
  return true;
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

// The result holds the map frames only; edges between them keep their kind.
void Builder::select_map_frames() {
  std::vector<int> slot(static_cast<std::size_t>(network_.size()), -1);
  const auto& covariances = result_.final_solve.covariances;
  const std::vector<Pose2> initial = std::move(result_.initial_poses);
  result_.initial_poses.clear();
  result_.every_frame.reserve(static_cast<std::size_t>(network_.size()));
  for (int k = 0; k < network_.size(); ++k)
    result_.every_frame.push_back({network_.frame(k).drive, own_time_s_[static_cast<std::size_t>(k)], network_.pose(k),
                                   role(k) == Role::kMapFrame, network_.frame(k).odometry});
  for (std::size_t s = 0; s < map_frames_.size(); ++s) {
    const auto k = static_cast<std::size_t>(map_frames_[s]);
    slot[k] = static_cast<int>(s);
    result_.map_frames.push_back(k);
    result_.poses.push_back(network_.pose(static_cast<int>(k)));
    result_.frames.push_back(network_.take_frame(static_cast<int>(k)));
    result_.frames.back().timestamp_s = own_time_s_[k];
    if (k < initial.size()) result_.initial_poses.push_back(initial[k]);
    if (k < covariances.size()) result_.covariances.push_back(covariances[k]);
  }
  for (int k = 0; k < network_.size(); ++k) {
    if (role(k) == Role::kMapFrame || network_.frame(k).scan.empty()) continue;  // no map frame, scan kept
    result_.revisit_frames.push_back(static_cast<std::size_t>(k));
    result_.revisit_poses.push_back(network_.pose(k));
    result_.revisit_keyframes.push_back(network_.take_frame(k));
    result_.revisit_keyframes.back().timestamp_s = own_time_s_[static_cast<std::size_t>(k)];
  }
  std::vector<bool> linked(static_cast<std::size_t>(network_.size()), false);
  for (const auto& l : network_.links()) {
    const int a = slot[static_cast<std::size_t>(l.from)], b = slot[static_cast<std::size_t>(l.to)];
    if (a >= 0 && b >= 0) result_.edges.push_back({a, b, l.kind});
    linked[static_cast<std::size_t>(l.from)] = linked[static_cast<std::size_t>(l.to)] = true;
  }
  result_.network_links = network_.links();
  for (int k = 0; k < network_.size(); ++k)
    if (role(k) != Role::kMapFrame && linked[static_cast<std::size_t>(k)]) result_.network_visitors.push_back(static_cast<std::size_t>(k));
}

MappingResult Builder::run() {
  auto t0 = Clock::now();
  initialise();
  result_.georeferenced = !gps_.empty();
  time_stage("initialise", t0);

  t0 = Clock::now();
  if (pull()) pull();
  if (network_.size() < 2) {
    if (result_.message.empty()) result_.message = "a map needs at least 2 frames, got " + std::to_string(network_.size());
    return result_;
  }
  build_network();
  time_stage("registration", t0);
  if (!result_.message.empty()) return result_;  // the feed broke the layout
  const int n = network_.size();
  for (const auto& p : priors_)
    if (p.frame >= n) return result_.message = "a pose prior on frame " + std::to_string(p.frame) + ", which does not exist", result_;
  if (drives_ > 1 && !skips_frameless(network_.frame(n - 1).drive, drives_))
    return result_.message = "drive " + std::to_string(drives_ - 1) + " has no frames", result_;
  result_.scans_released = network_.scans_released();
  result_.scan_bytes_released = network_.scan_bytes_released();
  if (!check_drives()) return result_;

  t0 = Clock::now();
  solve(n, Solve::kRobust);
  for (int pass = 0; config_.dense.enabled && pass < config_.dense.passes; ++pass) {
    loops_.dense_pass(map_frames_, &network_, [&](std::size_t done, std::size_t total) { report("dense overlap", done, total); },
                      stored_end_);
    solve(n, Solve::kRobust);
  }
  time_stage("dense overlap", t0);

  t0 = Clock::now();
  calibrate_registration(network_.links(), config_.calibration, &registration_scale_, [&] { return solve(n, Solve::kRobust); });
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
  if (config_.scan_adjustment.enabled) {
    t0 = Clock::now();
    adjust_scans();
    time_stage("scan adjustment", t0);
  }
  place_ghosts_on_map();
  result_.gps_fit = gps_fit_report(network_.frames(), network_.poses(), gps_, config_.gps);
  select_map_frames();
  return result_;
}

}  // namespace detail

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
  VectorFeed feed(frames);
  StreamLayout stream;
  stream.drives = std::max(drives, 1);
  if (drives <= 1) return detail::Builder(feed, gps, priors, stream, config, progress).run();
  // One timeline: the time-based steps (GPS windows, the frame nearest a fix) never mix drives.
  stream.timeline = make_timeline(frames, gps, drives, timeline_gap_s(config.gps));
  return detail::Builder(feed, on_timeline(gps, stream.timeline), priors, stream, config, progress).run();
}

MappingResult build_map(FrameFeed& frames, const std::vector<GpsObservation>& gps,
                        const std::vector<FramePrior>& priors, const StreamLayout& layout,
                        const MappingConfig& config, const ProgressCallback& progress) {
  MappingResult bad;
  for (const auto& g : gps)
    if (g.drive < 0 || g.drive >= std::max(layout.drives, 1))
      return bad.message = "a GPS fix of drive " + std::to_string(g.drive) + ", which has no frames", bad;
  for (const auto& p : priors)
    if (p.frame < 0) return bad.message = "a pose prior on frame " + std::to_string(p.frame) + ", which does not exist", bad;
  return detail::Builder(frames, layout.drives > 1 ? on_timeline(gps, layout.timeline) : gps, priors, layout, config, progress)
      .run();
}

}  // namespace umbra::mapping
