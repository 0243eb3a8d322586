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
#include "mapping/drives.hpp"

namespace umbra::mapping {
namespace {

using Clock = std::chrono::steady_clock;

class Builder {
 public:
  // `gps` on the timeline; the frames come from `feed` in their drives' own time.
  Builder(FrameFeed& feed, const std::vector<GpsObservation>& gps, const std::vector<FramePrior>& priors,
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
  }

  MappingResult run();

 private:
  void initialise();
  /// The drives' connectivity without GPS; false (and the message) when a part of the
  /// network has neither GPS nor pose priors to hold it.
  bool check_drives();
  void build_network();
  std::size_t drop_outliers(const std::vector<double>& mahalanobis);
  /// kIncremental: while closing loops (few rounds, GPS seen so far); kRobust: the whole
  /// network with robust kernels; kFinal: inliers by least squares, with covariances.
  enum class Solve { kIncremental, kRobust, kFinal };
  /// Nodes below `first_free` are held where they are.
  optimization::OptimizationResult solve(int node_limit, Solve mode, int first_free = 0);
  optimization::OptimizationResult solve_local(int node_limit, int first_free);
  void count_incremental_solve(bool local, double wall_s, double cpu_s);
  bool gps_between(int first, int last) const;  // a fix near frames [first, last] in time
  void report(const std::string& stage, std::size_t done, std::size_t total) const {
    if (progress_) progress_(stage, done, total);
  }
  void time_stage(const std::string& name, Clock::time_point start) {
    result_.times.push_back({name, std::chrono::duration<double>(Clock::now() - start).count()});
  }
  void collect_stats();
  void select_map_frames();
  /// Takes the next frame from the feed into the network; false at its end (or when it
  /// breaks the layout: the message says why).
  bool pull();
  /// The scan of frame `freed` when no registration will use it again (no map frame).
  void release_if_passed(int freed);

  MappingResult result_;  // before gps_, whose initialiser fills its outlier count
  Network network_;
  const std::vector<GpsObservation> gps_;
  const std::vector<FramePrior>& priors_;
  std::vector<bool> has_prior_;  // per frame
  bool prior_at(int k) const {
    return static_cast<std::size_t>(k) < has_prior_.size() && has_prior_[static_cast<std::size_t>(k)];
  }
  const int drives_;
  const MappingConfig& config_;
  const ProgressCallback& progress_;
  FrontEnd front_;
  LoopCloser loops_;
  double registration_scale_ = 1.0;  // variance components (covariance_calibration.hpp)
  double odometry_scale_ = 1.0;
  std::size_t gps_seen_ = 0;
  std::vector<int> map_frames_;  // ascending: the frames that hold their place (frame_budget.hpp)
  enum class Role { kMapFrame, kVisitor, kGhost };
  struct Place {
    Role role = Role::kMapFrame;
    int visits = 0;              // passes of visitor frames that closed onto this map frame
    double last_visit_m = -1e18;  // travel at its last visitor
    int passes = 0;              // passes of visitor frames about this map frame (the budget)
    double last_pass_m = -1e18;
    std::vector<Link> closures;  // a ghost's closures, for when it rejoins the network
  };
  std::vector<Place> places_;
  // A pass over a place: the frames that visit it with less than pass_gap_m of travel
  // between them (consecutive laps are distinct passes, whether or not map frames came between).
  bool same_pass(double last_m, int k) const { return network_.travel(k) - last_m < config_.budget.pass_gap_m; }
  Role role(int k) const { return places_[static_cast<std::size_t>(k)].role; }
  bool in_gps_window(double t_s, const std::vector<GpsWindow>& windows) const;
  bool leads_into_gps(int k, const std::vector<GpsWindow>& windows);
  bool fetch(KeyFrame* f);
  std::deque<KeyFrame> lookahead_;  // frames read from the feed but not yet in the network
  void place_frame(int k, const std::vector<Link>& closures, bool near_gps, std::size_t step_first);
  void promote(int g);
  LoopCloser::Correction close_loops(int k, bool snap, std::vector<Link>* closures);
  bool register_frame(int k, bool near_gps);
  bool follow_on_map(int k, bool near_gps, bool* resolve);
  bool saturated(int place, bool near_gps, int k) const;
  void count_visit(int k, int place, const std::vector<Link>& closures);
  PlaceGrid grid_;  // the map frames by place
  int first_free(int k, const std::vector<Link>& closures);
  int drift_span(int k, std::size_t first_link, int anchor) const;
  int last_anchor_ = 0;  // the last frame a closure placed on the map
  double last_global_solve_m_ = -1e18;
  bool is_ghost_link(const Link& l) const { return role(l.from) == Role::kGhost || role(l.to) == Role::kGhost; }
  FrameFeed& feed_;
  DriveTimeline timeline_;
  std::vector<Pose2> odometry_to_map_;  // per drive
  std::vector<double> own_time_s_;      // per frame: its timestamp before the timeline's shift
  bool feed_broken_ = false;
  const std::size_t max_revisit_scans_;
  std::size_t revisit_scans_kept_ = 0;
};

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
  if (f.drive != previous && f.drive != previous + 1)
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
  const std::size_t step_first = network_.links().size();
  // Frames of an earlier map: their stored poses step to step are no odometry (they
  // already hold the registration the front end measures again), unless configured.
  const bool odometry = config_.odometry_constraints && (config_.odometry_between_prior_frames || !prior_at(k));
  ++result_.costs.full_steps;
  {
    CpuTimer timer(&result_.costs.front_end_s);
    loops_.travelled(front_.add_frame(k, odometry, &network_, role(k - 1) == Role::kGhost));
  }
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

// A place is saturated when its map frame has had its share of passes of visitors: the
// last pass of its share finishes its visit, a pass beyond it (a visitor near a GPS
// window, one that failed to follow) starts no visit of its own.
bool Builder::saturated(int place, bool near_gps, int k) const {
  if (near_gps || place < 0) return false;
  const Place& p = places_[static_cast<std::size_t>(place)];
  const int share = config_.budget.visits_per_frame;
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

// Frame k lies within budget.gps_lead_m of odometry path before the first frame of a GPS
// window of its drive: no ghosts there, so that the chain of frames carries the window's
// correction back onto the map (a window reached through ghosts holds only the place it
// is in). The frames ahead are read from the feed into a lookahead (at most gps_lead_m of
// them), not yet into the network.
bool Builder::leads_into_gps(int k, const std::vector<GpsWindow>& windows) {
  const double lead_m = config_.budget.gps_lead_m;
  if (lead_m <= 0.0) return false;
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
    if (path_m > lead_m) return false;
    if (f.timestamp_s + timeline_.shift(f.drive) >= t0) return true;
  }
}

bool Builder::fetch(KeyFrame* f) {
  if (lookahead_.empty()) return !feed_broken_ && feed_.next(f);
  *f = std::move(lookahead_.front());
  lookahead_.pop_front();
  return true;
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
    if (!ghost && !closures.empty()) count_visit(k, place, closures);  // no closure: it refines nothing
  }
  if (me.role != Role::kGhost && role(k - 1) == Role::kGhost) promote(k - 1);
  const std::vector<Link> removed = network_.remove_links_from(step_first, [&](const Link& l) { return is_ghost_link(l); });
  if (me.role == Role::kGhost)
    for (const auto& l : removed)
      if (l.to == k && l.kind == NetworkEdge::Kind::kLoop) me.closures.push_back(l);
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
    if (p.frame >= first_free && p.frame < node_limit) graph.add_prior(use(p.frame), p.pose, p.covariance);
  for (const auto& l : network_.links()) {
    if (l.from >= node_limit || l.to >= node_limit || (l.from < first_free && l.to < first_free)) continue;
    const bool registration = l.kind != NetworkEdge::Kind::kOdometry;
    const double scale = registration ? registration_scale_ : odometry_scale_;
    const int a = use(l.from), b = use(l.to);
    graph.add_relative(a, b, l.measurement, scale * l.covariance,
                       registration ? optimization::RobustKernel::cauchy(config_.robust_scale)
                                    : optimization::RobustKernel::none());
  }
  optimization::OptimizerConfig oc = config_.optimizer;
  for (std::size_t n = 0; n < node_of.size(); ++n)
    if (node_of[n] < first_free || role(node_of[n]) == Role::kGhost) oc.fixed_nodes.push_back(static_cast<int>(n));
  oc.compute_covariances = false;
  oc.max_rounds = std::min(oc.max_rounds, 3);
  optimization::OptimizationResult r = optimization::optimize(graph, oc);
  if (r.ok())
    for (std::size_t n = 0; n < node_of.size(); ++n) network_.pose(node_of[n]) = r.poses[n];
  return r;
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
  // Ghosts have no links: held where the map placed them, they cost the solver nothing.
  for (int k = 0; k < node_limit; ++k)
    if (k < first_free || role(k) == Role::kGhost) oc.fixed_nodes.push_back(k);
  if (!oc.fixed_nodes.empty() && !graph.has_absolute_constraints()) oc.fixed_nodes.push_back(0);
  oc.compute_covariances = final && config_.optimizer.compute_covariances;
  if (mode == Solve::kIncremental) oc.max_rounds = std::min(oc.max_rounds, 3);
  const auto t0 = Clock::now();
  optimization::OptimizationResult r = optimization::optimize(graph, oc);
  if (final) shared_error_covariances(graph, network_.links(), oc, config_.calibration, &r);
  const double seconds = std::chrono::duration<double>(Clock::now() - t0).count();
  if (r.ok()) {
    for (int k = 0; k < node_limit; ++k) network_.pose(k) = r.poses[static_cast<std::size_t>(k)];
    if (!final) grid_.rebuild(map_frames_, network_.poses());  // the map frames moved
  }
  if (mode == Solve::kIncremental) count_incremental_solve(first_free > 0, seconds, process_cpu_s() - c0);
  return r;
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

// The result holds the map frames only; edges between them keep their kind.
void Builder::select_map_frames() {
  std::vector<int> slot(static_cast<std::size_t>(network_.size()), -1);
  const auto& covariances = result_.final_solve.covariances;
  const std::vector<Pose2> initial = std::move(result_.initial_poses);
  result_.initial_poses.clear();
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
  for (const auto& l : network_.links()) {
    const int a = slot[static_cast<std::size_t>(l.from)], b = slot[static_cast<std::size_t>(l.to)];
    if (a >= 0 && b >= 0) result_.edges.push_back({a, b, l.kind});
  }
}

// The frames of a vector, copied one at a time (the network frees those it no longer needs).
class VectorFeed : public FrameFeed {
 public:
  explicit VectorFeed(const std::vector<KeyFrame>& frames) : frames_(frames) {}
  bool next(KeyFrame* out) override {
    if (next_ >= frames_.size()) return false;
    *out = frames_[next_++];
    return true;
  }
  std::size_t expected() const override { return frames_.size(); }

 private:
  const std::vector<KeyFrame>& frames_;
  std::size_t next_ = 0;
};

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
  if (drives_ > 1 && network_.frame(n - 1).drive + 1 < drives_)
    return result_.message = "drive " + std::to_string(drives_ - 1) + " has no frames", result_;
  result_.scans_released = network_.scans_released();
  result_.scan_bytes_released = network_.scan_bytes_released();
  if (!check_drives()) return result_;

  t0 = Clock::now();
  solve(n, Solve::kRobust);
  for (int pass = 0; config_.dense.enabled && pass < config_.dense.passes; ++pass) {
    loops_.dense_pass(map_frames_, &network_, [&](std::size_t done, std::size_t total) { report("dense overlap", done, total); });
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
  result_.gps_fit = gps_fit_report(network_.frames(), network_.poses(), gps_, config_.gps);
  select_map_frames();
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
  VectorFeed feed(frames);
  StreamLayout stream;
  stream.drives = std::max(drives, 1);
  if (drives <= 1) return Builder(feed, gps, priors, stream, config, progress).run();
  // One timeline: the time-based steps (GPS windows, the frame nearest a fix) never mix drives.
  stream.timeline = make_timeline(frames, gps, drives, timeline_gap_s(config.gps));
  return Builder(feed, on_timeline(gps, stream.timeline), priors, stream, config, progress).run();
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
  return Builder(frames, layout.drives > 1 ? on_timeline(gps, layout.timeline) : gps, priors, layout, config, progress)
      .run();
}

}  // namespace umbra::mapping
