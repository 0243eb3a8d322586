#pragma once
// The map builder behind build_map (map_builder.hpp), internal to the mapping stage. Its
// parts live in files of their own:
//  - map_builder.cpp: the orchestration: the feed, the registration loop (front end, loop
//    closer, budget), the drives' connectivity, the final passes and the result;
//  - placement.cpp: the per-place placement policy (frame_budget.hpp): roles, visits,
//    ghosts following the drive on the map, their promotion, the GPS lead;
//  - solve_policy.cpp: which solve runs when (the whole network, the last frames only),
//    the solves themselves and the dropping of outliers after the robust solve.
#include <chrono>
#include <deque>
#include <string>
#include <vector>

#include "mapping/map_builder.hpp"
#include "mapping/placement.hpp"

namespace umbra::mapping::detail {

class Builder {
 public:
  // `gps` on the timeline; the frames come from `feed` in their drives' own time.
  Builder(FrameFeed& feed, const std::vector<GpsObservation>& gps, const std::vector<FramePrior>& priors,
          const StreamLayout& layout, const MappingConfig& config, const ProgressCallback& progress);

  MappingResult run();

 private:
  using Clock = std::chrono::steady_clock;
  using Role = PlaceRole;

  // --- orchestration (map_builder.cpp)
  void initialise();
  /// The drives' connectivity without GPS; false (and the message) when a part of the
  /// network has neither GPS nor pose priors to hold it.
  bool check_drives();
  void build_network();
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
  bool fetch(KeyFrame* f);
  /// Every drive strictly between drives a and b is a frameless one (true when b == a + 1).
  bool skips_frameless(int a, int b) const;
  /// The scan of frame `freed` when no registration will use it again (no map frame).
  void release_if_passed(int freed);
  LoopCloser::Correction close_loops(int k, bool snap, std::vector<Link>* closures);
  bool register_frame(int k, bool near_gps);

  // --- placement policy (placement.cpp)
  // A pass over a place: the frames that visit it with less than pass_gap_m of travel
  // between them (consecutive laps are distinct passes, whether or not map frames came between).
  bool same_pass(double last_m, int k) const { return network_.travel(k) - last_m < config_.budget.pass_gap_m; }
  Role role(int k) const { return places_[static_cast<std::size_t>(k)].role; }
  bool in_gps_window(double t_s, const std::vector<GpsWindow>& windows) const;
  bool leads_into_gps(int k, const std::vector<GpsWindow>& windows);
  /// The chain's growth: frame k's consecutive registration (from k - 1, among the links
  /// from first_link on) added to the drive's measured rates.
  void measure_chain(int k, std::size_t first_link);
  /// Position variance the chain of consecutive registrations accumulates over path_m.
  double chain_variance_m2(double path_m) const;
  void place_frame(int k, const std::vector<Link>& closures, bool near_gps, std::size_t step_first);
  void promote(int g);
  bool follow_on_map(int k, bool near_gps, bool* resolve);
  /// With fixed_share: by visits_per_frame alone, as if the map's uncertainty did not count.
  bool saturated(int place, bool near_gps, int k, bool fixed_share = false) const;
  void count_visit(int k, int place, const std::vector<Link>& closures);
  /// After the final solve: every ghost placed again by its closures on its map frames' final poses.
  void place_ghosts_on_map();
  bool is_ghost_link(const Link& l) const { return role(l.from) == Role::kGhost || role(l.to) == Role::kGhost; }

  // --- solve policy (solve_policy.cpp)
  /// kIncremental: while closing loops (few rounds, GPS seen so far); kRobust: the whole
  /// network with robust kernels; kFinal: inliers by least squares, with covariances.
  enum class Solve { kIncremental, kRobust, kFinal };
  /// Nodes below `first_free` are held where they are.
  optimization::OptimizationResult solve(int node_limit, Solve mode, int first_free = 0);
  /// The whole network's graph as the final solve sees it (registrations at `registration_weight`
  /// of their information, 0: none) and the nodes it holds (ghosts).
  optimization::PoseGraph final_graph(double registration_weight, std::vector<bool>* fixed) const;
  /// After the final solve (MappingConfig::scan_adjustment).
  void adjust_scans();
  optimization::OptimizationResult solve_local(int node_limit, int first_free);
  /// The optimiser's configuration of a solve: the working tolerances unless `final`.
  optimization::OptimizerConfig working_optimizer(bool final) const;
  void count_incremental_solve(bool local, double wall_s, double cpu_s);
  bool gps_between(int first, int last) const;  // a fix near frames [first, last] in time
  int first_free(int k, const std::vector<Link>& closures);
  int drift_span(int k, std::size_t first_link, int anchor) const;
  std::size_t drop_outliers(const std::vector<double>& mahalanobis);
  /// The budget's share follows the map's uncertainty (FrameBudgetConfig::thin_sigma_m).
  bool thin_rule() const;
  /// After a whole-network solve while registering: each map frame's marginal position sigma.
  void note_marginals(const std::vector<Eigen::Matrix3d>& covariances);

  // --- state
  MappingResult result_;  // before gps_, whose initialiser fills its outlier count
  Network network_;
  const std::vector<GpsObservation> gps_;
  const std::vector<FramePrior>& priors_;
  std::vector<bool> has_prior_;  // per frame
  bool prior_at(int k) const {
    return static_cast<std::size_t>(k) < has_prior_.size() && has_prior_[static_cast<std::size_t>(k)];
  }
  std::vector<int> stored_;  // per frame: its FramePrior with `stored`, -1 for none
  int stored_end_ = 0;       // the stored frames (an earlier map's network) lie below it
  bool stored(int k) const { return static_cast<std::size_t>(k) < stored_.size() && stored_[static_cast<std::size_t>(k)] >= 0; }
  /// A stored frame enters with its stored links and keeps its role (placement.cpp).
  void place_stored(int k);
  const int drives_;
  const MappingConfig& config_;
  const ProgressCallback& progress_;
  FrontEnd front_;
  LoopCloser loops_;
  double registration_scale_ = 1.0;  // variance components (covariance_calibration.hpp)
  double odometry_scale_ = 1.0;
  std::size_t gps_seen_ = 0;
  std::vector<int> map_frames_;  // ascending: the frames that hold their place (frame_budget.hpp)
  std::vector<Place> places_;    // per frame
  std::deque<KeyFrame> lookahead_;  // frames read from the feed but not yet in the network
  PlaceGrid grid_;  // the map frames by place
  int last_anchor_ = 0;  // the last frame a closure placed on the map
  double last_global_solve_m_ = -1e18;
  FrameFeed& feed_;
  DriveTimeline timeline_;
  std::vector<Pose2> odometry_to_map_;  // per drive
  std::vector<double> own_time_s_;      // per frame: its timestamp before the timeline's shift
  bool feed_broken_ = false;
  const std::size_t max_revisit_scans_;
  std::vector<bool> frameless_;  // per drive (StreamLayout::frameless_drives)
  // The consecutive registrations so far: path, summed position variance (trace) and
  // heading variance (budget.gps_lead_sigma_m).
  double chain_path_m_ = 0.0, chain_position_m2_ = 0.0, chain_heading_rad2_ = 0.0;
  std::size_t revisit_scans_kept_ = 0;
};

}  // namespace umbra::mapping::detail
