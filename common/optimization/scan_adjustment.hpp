#pragma once
// Scan adjustment: the frames' scans fitted to each other directly, all poses at once.
//
// The map optimisation of Yang et al. 2011 (section 3.4, after Lu & Milios 1997) sees
// the scans only through the pairwise registrations it was given: each summarises two
// scans in one relative pose and a covariance, and a chain of them random-walks. Here the
// scans themselves are the measurements, as in bundle adjustment: the map is cut into
// cells (and by normal direction), each cell holding the points of a straight piece of
// wall that many frames saw; each cell's line is an unknown, every point's distance to
// its cell's line a residual, and the lines are eliminated (Schur complement) so that the
// poses are solved together with the pose graph's other constraints (GPS, odometry,
// priors) by one sparse Cholesky per round. It is the 2D form of BALM's plane adjustment
// (Liu & Zhang 2021) with explicit line parameters.
//
// Algorithm code: no I/O, no printing; problems come back in the result.
#include <string>
#include <vector>

#include "core/pose2.hpp"
#include "core/scan_points.hpp"
#include "optimization/optimizer_config.hpp"
#include "optimization/pose_graph.hpp"

namespace umbra::optimization {

struct ScanAdjustmentConfig {
  bool enabled = true;
  double cell_size_m = 1.0;            ///< square cells of the map frame
  int normal_bins = 8;                 ///< cells are split by normal direction over 180 deg
  int min_frames_per_cell = 3;         ///< a cell fewer frames saw holds no line
  int min_points_per_cell = 6;
  int max_frames_per_cell = 0;         ///< frames beyond this (spread over the observers) are left out of a cell
  double max_line_rms_m = 0.06;        ///< a cell whose points lie farther from their line (RMS) is no straight wall
  double max_normal_rms_deg = 90.0;    ///< ... nor one whose points' normals turn from its line's by more (RMS; a trunk's arc)
  double max_range_m = 1000.0;         ///< points farther from their frame are left out
  double point_sigma_m = 0.03;         ///< one point's distance to its line, 1 sigma (with no noise model)
  /// The laser's noise per point (0, 0: every point point_sigma_m): a point at range r sits
  /// range_noise along its ray and r bearing_noise across it, so its distance to a line of
  /// normal n has variance range^2 cos^2 + (r bearing)^2 sin^2 of the ray's incidence
  /// (core/laser_noise.hpp), plus point_sigma_m^2 for the wall's own roughness.
  double point_range_noise_m = 0.0;
  double point_bearing_noise_deg = 0.0;
  double robust_scale = 3.0;           ///< Cauchy kernel on the point residuals [sigma]
  int max_rounds = 15;                 ///< rounds of linearisation and damped solve per association
  /// The points go to cells this many times: at the solved map's poses, then afresh at the
  /// adjusted ones (lines the map's own errors had cut can form). Each association's cells
  /// stay fixed while its rounds converge. More associations are not better: lines made at
  /// the current poses are the ones those poses fit, so every re-association lets whatever
  /// else pulls the poses (the odometry) move them a little further (acapulco 0.23 m after
  /// 2 associations, 0.37 m after 20).
  int associations = 2;
  double convergence_translation_m = 1e-4;
  double convergence_heading_rad = 1e-5;
  /// Long lines (BALM's adaptive voxelisation): with max_cell_size_m > cell_size_m the
  /// cells start this large (per normal bin) and a cell whose points, placed by the current
  /// poses, do not fit one line within their noise (RMS of the residuals in their own sigmas
  /// above split_rms_sigmas) is split into four, down to cell_size_m. Within a cell the
  /// points are first parted at gaps wider than offset_gap_m along the line's normal (the
  /// two walls of a street share a normal bin). 0: fixed cells of cell_size_m.
  double max_cell_size_m = 64.0;
  double split_rms_sigmas = 1.2;
  double offset_gap_m = 0.5;
  /// ... and, along the line, at gaps wider than along_gap_m that no frame's point fills
  /// (the gap between two buildings: their frontages, parallel and a few centimetres apart,
  /// are two walls, not one). 0: never.
  double along_gap_m = 0.0;
  /// ... and split when one of split_pieces equal pieces along its line lies off the line:
  /// its points' weighted mean distance above split_mean_sigmas of its standard error plus
  /// split_floor_m (a bend or a step the RMS test misses when far, noisy points dilute it).
  int split_pieces = 4;
  double split_mean_sigmas = 3.0;
  double split_floor_m = 0.005;
  /// ... or when the points of one piece trend across the line along it (their own slope,
  /// at the piece's ends, beyond split_mean_sigmas of its standard error plus split_floor_m):
  /// one line through the frontages of two buildings, parallel and a few centimetres apart,
  /// passes through both pieces' means but tilts through each.
  bool split_trend = true;
  /// Each point's variance along its line's normal (refitted once) instead of along its own
  /// normal, whose noise would weigh it by its own error.
  bool variance_from_line = true;
  /// The normal bins' first edge (0: the x axis, so that walls along the axes sit on edges).
  double normal_bin_offset_deg = 0.0;
  /// Long lines: the lines of a first pass lend their normal to their points, and each point
  /// is binned by it in whichever of two binnings, half a bin apart, has its edges farther
  /// away. A wall whose normal lies on a bin's edge would have its points split between two
  /// bins by their noisy normals, each half chosen by its own noise (the street's walls,
  /// with far returns, scans only: 0.478 m from the truth with the edge on them, 0.113 m
  /// with them at a bin's centre).
  bool staggered_bins = false;
  /// Far returns: every return of each frame (adjust_scans' `returns`) is measured against
  /// the lines the preprocessed points make, when within return_gate_sigmas of one (its
  /// variance along that line's normal by the noise model) and within line_margin_m of the
  /// line's ends. The preprocessed points then only make the lines.
  bool use_returns = false;
  double return_gate_sigmas = 3.0;
  double line_margin_m = 1.0;
};

struct ScanAdjustmentResult {
  bool ok = false;
  std::string message;  ///< why not, when !ok
  bool converged = false;
  int rounds = 0;
  std::vector<Pose2> poses;  ///< the adjusted poses (the graph's initial ones when nothing ran)
  int cells = 0;             ///< lines in the last round
  long points = 0;           ///< point residuals in the last round
  double rms_first_m = 0.0;  ///< RMS point-to-line residual (inliers of the kernel) in the first round
  double rms_last_m = 0.0;   ///< ... and in the last
  double max_step_m = 0.0;   ///< largest translation of a pose in the last round
  double mean_line_length_m = 0.0;  ///< mean extent of the lines along themselves, last association
  long returns_used = 0;            ///< returns joined to a line at the last association (use_returns)
  int associations = 0;             ///< times the points went to cells
};

/// The scans' joint cost at `poses` (each cell's line fitted to its points by principal
/// axes, as the adjustment's first round does): how well the scans agree with each other
/// there, whatever made the poses.
struct ScanCost {
  int cells = 0;
  long points = 0;
  double sq_sum_m2 = 0.0;      ///< sum of squared point-to-line distances
  double robust_cost = 0.0;    ///< sum of rho(u^2) over the points, u in sigmas, Cauchy at robust_scale
  double inlier_rms_m = 0.0;
};
/// `cells_at`: the points go to cells by these poses instead (the same cells for two pose
/// sets compared; nullptr: by `poses`).
ScanCost scan_cost(const std::vector<const ScanPoints*>& scans, const std::vector<Pose2>& poses,
                   const ScanAdjustmentConfig& config, const std::vector<Pose2>* cells_at = nullptr);

/// Adjusts the poses of `graph` (its initial poses: the solved map) so that the scans
/// (`scans[k]`: frame k's points and unit normals in its robot frame; nullptr or empty
/// for none) agree with each other and with the graph's constraints. Nodes in `fixed` (or
/// node 0 when the graph has no absolute constraint) are held.
/// `returns[k]` (use_returns): all of frame k's returns in its robot frame (nullptr or
/// empty: its preprocessed points stand in).
ScanAdjustmentResult adjust_scans(const PoseGraph& graph, const std::vector<const ScanPoints*>& scans,
                                  const std::vector<bool>& fixed, const ScanAdjustmentConfig& config,
                                  const OptimizerConfig& solver = {},
                                  const std::vector<const std::vector<Eigen::Vector2d>*>& returns = {});

}  // namespace umbra::optimization
