// Scan adjustment (scan_adjustment.hpp): lines per cell, eliminated, poses solved with the
// pose graph by sparse Cholesky, round after round. The cells are made in scan_cells, the
// far returns joined in scan_returns, the lines linearised and eliminated in
// scan_line_terms, the costs in scan_cost.
#include "optimization/scan_adjustment.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

#include "optimization/constraints.hpp"
#include "optimization/normal_equations.hpp"
#include "optimization/scan_cells.hpp"
#include "optimization/scan_cost.hpp"
#include "optimization/scan_line_terms.hpp"
#include "optimization/scan_returns.hpp"
#include "optimization/sparse_solver.hpp"

namespace umbra::optimization {
namespace {

using namespace scan_detail;

// The nodes held: `fixed`, and node 0 when no absolute constraint holds the graph (the map
// stays in the frame of its first pose, as the pose graph's solve leaves it).
std::vector<bool> held_nodes(const PoseGraph& graph, const std::vector<bool>& fixed) {
  const int n = graph.num_nodes();
  std::vector<bool> held(static_cast<std::size_t>(n), false);
  for (std::size_t k = 0; k < fixed.size() && k < held.size(); ++k) held[k] = fixed[k];
  if (!graph.has_absolute_constraints() && n > 0) held[0] = true;
  return held;
}

// The rounds of adjust_scans: linearise, eliminate, a damped step. The points go to cells
// `associations` times: at the poses given, then afresh at the adjusted poses; between, the
// same cells (a fixed cost the damped steps descend to convergence or max_rounds).
class Rounds {
 public:
  Rounds(const PoseGraph& graph, const std::vector<const ScanPoints*>& scans,
         const std::vector<const std::vector<Eigen::Vector2d>*>& returns, const ScanAdjustmentConfig& config,
         const OptimizerConfig& solver, std::vector<int> block_of_node, int blocks, ScanAdjustmentResult* result)
      : graph_(graph), scans_(scans), returns_(returns), config_(config), block_of_node_(std::move(block_of_node)),
        blocks_(blocks), result_(*result), measured_(scans) {
    options_.method = solver.cholesky;
    options_.ordering = solver.ordering;
  }

  void run() {
    int round = 0;
    for (int a = 0; a < std::max(1, config_.associations); ++a) {
      reassociate();
      bool small = false;
      for (int r = 0; r < config_.max_rounds && !small; ++r)
        if (!one_round(++round, &small)) return;
      result_.converged = small;  // on the last association's cells
      result_.associations = a + 1;
    }
    result_.ok = true;
  }

 private:
  // The cells at the current poses; with use_returns the points the residuals measure are
  // the returns joined to the lines the preprocessed points make.
  void reassociate() {
    const std::vector<WorldScan> at = place_scans(scans_, result_.poses, config_);
    association_ = inliers_only(at, make_cells(at, config_), config_);
    const std::vector<Line> lines = cell_lines(at, association_, config_);
    result_.mean_line_length_m = mean_line_length(lines);
    if (!config_.use_returns) return;
    ReturnAssociation ra = associate_returns(lines, scans_, returns_, result_.poses, config_);
    joined_ = std::move(ra.scans);
    measured_.assign(joined_.size(), nullptr);
    for (std::size_t k = 0; k < joined_.size(); ++k) measured_[k] = &joined_[k];
    association_ = inliers_only(place_scans(measured_, result_.poses, config_), ra.cells, config_);
    result_.returns_used = ra.used;
  }

  // One round; false (result_.message set) on an internal error. `small`: no step, or one
  // below the convergence thresholds.
  bool one_round(int round, bool* small) {
    const std::vector<WorldScan> world = place_scans(measured_, result_.poses, config_);
    const RoundCells cells = linearise_cells(world, result_.poses, config_, association_, true);
    const double rms = cells.inliers > 0 ? std::sqrt(cells.inlier_sq_sum / static_cast<double>(cells.inliers)) : 0.0;
    if (round == 1) result_.rms_first_m = rms;
    result_.rms_last_m = rms, result_.cells = static_cast<int>(cells.terms.size()), result_.points = cells.points;
    ReducedSystem system(graph_, cells, block_of_node_, blocks_);
    system.add_graph(result_.poses);
    if (!system.add_cells(cells)) return result_.message = "internal: a line's frame pair is not in the pattern", false;
    double step_t = 0.0, step_h = 0.0;
    const bool stepped = damped_step(system, &step_t, &step_h);
    lambda_ = std::max(1e-8, lambda_ / 30.0);  // the last attempt multiplied it once more
    result_.rounds = round, result_.max_step_m = stepped ? step_t : 0.0;
    *small = !stepped || (step_t < config_.convergence_translation_m && step_h < config_.convergence_heading_rad);
    return true;
  }

  // Levenberg-Marquardt: a step is taken only when it lowers the cost (same cells), the
  // damping ten times larger after each attempt. The step's largest translation and turn.
  bool damped_step(const ReducedSystem& system, double* step_t, double* step_h) {
    const double cost = total_cost(graph_, measured_, result_.poses, config_, association_);
    bool stepped = false;
    for (int attempt = 0; attempt < 8 && !stepped; ++attempt, lambda_ *= 10.0) {
      Eigen::VectorXd dx;
      if (!solve(system.damped(lambda_), system.rhs(), &dx)) continue;  // more damping
      std::vector<Pose2> next = updated(dx, step_t, step_h);
      if (total_cost(graph_, measured_, next, config_, association_) < cost) result_.poses = std::move(next), stepped = true;
    }
    return stepped;
  }

  bool solve(const SymmetricBlockMatrix& m, const Eigen::VectorXd& rhs, Eigen::VectorXd* dx) const {
    SparseCholesky cholesky(options_);
    FactorReport f = cholesky.analyze(m);
    if (f.ok()) f = cholesky.factorize(m);
    if (f.ok()) f = cholesky.solve(rhs, dx);
    return f.ok();
  }

  // The poses moved by dx (free nodes' blocks).
  std::vector<Pose2> updated(const Eigen::VectorXd& dx, double* step_t, double* step_h) const {
    std::vector<Pose2> next = result_.poses;
    *step_t = 0.0, *step_h = 0.0;
    for (int k = 0; k < graph_.num_nodes(); ++k) {
      const int b = block_of_node_[static_cast<std::size_t>(k)];
      if (b < 0) continue;
      const Eigen::Vector3d d = dx.segment<3>(3 * b);
      *step_t = std::max(*step_t, std::hypot(d.x(), d.y())), *step_h = std::max(*step_h, std::abs(d.z()));
      next[static_cast<std::size_t>(k)] = apply_update(next[static_cast<std::size_t>(k)], d);
    }
    return next;
  }

  const PoseGraph& graph_;
  const std::vector<const ScanPoints*>& scans_;
  const std::vector<const std::vector<Eigen::Vector2d>*>& returns_;
  const ScanAdjustmentConfig& config_;
  const std::vector<int> block_of_node_;
  const int blocks_;
  ScanAdjustmentResult& result_;
  SolverOptions options_;
  double lambda_ = 1e-4;
  Cells association_;
  std::vector<const ScanPoints*> measured_;  // the points the residuals measure
  std::vector<ScanPoints> joined_;           // use_returns: the returns joined to lines
};

}  // namespace

ScanAdjustmentResult adjust_scans(const PoseGraph& graph, const std::vector<const ScanPoints*>& scans,
                                  const std::vector<bool>& fixed, const ScanAdjustmentConfig& config,
                                  const OptimizerConfig& solver,
                                  const std::vector<const std::vector<Eigen::Vector2d>*>& returns) {
  ScanAdjustmentResult result;
  result.poses = graph.initial_poses;
  const std::string bad = validate(graph);
  if (!bad.empty()) return result.message = "bad graph: " + bad, result;
  int blocks = 0;
  std::vector<int> block_of_node = number_free_nodes(held_nodes(graph, fixed), &blocks);
  if (blocks == 0) return result.ok = true, result.converged = true, result;
  Rounds(graph, scans, returns, config, solver, std::move(block_of_node), blocks, &result).run();
  return result;
}

}  // namespace umbra::optimization
