// Lu-Milios map optimisation of Yang et al. 2011, section 3.4: linearise all constraints,
// solve V = (G^T C^-1 G)^-1 G^T C^-1 D, update X_i = X^_i + H_i^-1 V_i, repeat.
#include "optimization/lu_milios.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>

#include "core/cpu_time.hpp"
#include "optimization/gauge.hpp"

namespace umbra::optimization {
namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point start) { return std::chrono::duration<double>(Clock::now() - start).count(); }

OptimizationStatus from_gauge(GaugeStatus s) {
  switch (s) {
    case GaugeStatus::kDisconnected:
      return OptimizationStatus::kDisconnected;
    case GaugeStatus::kUnderconstrained:
      return OptimizationStatus::kUnderconstrained;
    case GaugeStatus::kInvalidFixedNode:
      return OptimizationStatus::kInvalidInput;
    case GaugeStatus::kOk:
      break;
  }
  return OptimizationStatus::kOk;
}

void fail(OptimizationResult* result, OptimizationStatus status, std::string message) {
  result->status = status;
  result->message = std::move(message);
  result->converged = false;
}

int node_of_block(const std::vector<int>& block_of_node, int block) {
  const auto it = std::find(block_of_node.begin(), block_of_node.end(), block);
  return it == block_of_node.end() ? -1 : static_cast<int>(it - block_of_node.begin());
}

void fail_factor(const FactorReport& report, const std::string& context, const std::vector<int>& block_of_node,
                 OptimizationResult* result) {
  std::string message = context + ": " + report.message;
  if (report.status == FactorStatus::kNotPositiveDefinite && report.failed_column >= 0)
    message += "; near node " + std::to_string(node_of_block(block_of_node, report.failed_column / 3));
  fail(result,
       report.status == FactorStatus::kNotPositiveDefinite ? OptimizationStatus::kNotPositiveDefinite
                                                           : OptimizationStatus::kSolverFailed,
       std::move(message));
}

/// Adds the update to every free pose and records the largest translation and heading steps.
void apply(const Eigen::VectorXd& dx, const std::vector<int>& block_of_node, std::vector<Pose2>* poses,
           RoundStats* stats) {
  for (std::size_t i = 0; i < poses->size(); ++i) {
    const int b = block_of_node[i];
    if (b < 0) continue;
    const Eigen::Vector3d step = dx.segment<3>(3 * b);
    (*poses)[i] = apply_update((*poses)[i], step);
    stats->max_update_translation_m = std::max(stats->max_update_translation_m, step.head<2>().norm());
    stats->max_update_heading_rad = std::max(stats->max_update_heading_rad, std::abs(step.z()));
  }
}

class Optimizer {
 public:
  /// `equations` are assembled in elimination order; `reuse_analysis`: `solver` was
  /// analysed for a matrix of this pattern already.
  Optimizer(const OptimizerConfig& config, NormalEquations* equations, SparseCholesky* solver, bool reuse_analysis,
            OptimizationResult* result)
      : config_(config), equations_(*equations), solver_(*solver), reuse_(reuse_analysis), result_(*result) {}

  void run() {
    if (!reuse_) {
      FactorReport analysed;
      {
        const CpuTimer timer(&result_.times.analyze_s);
        analysed = solver_.analyze_in_given_order(equations_.matrix());
      }
      if (!analysed.ok()) {
        result_.solver = solver_.stats();
        return fail_factor(analysed, "analysis", equations_.block_of_node(), &result_);
      }
    }
    result_.solver = solver_.stats();
    result_.analysis_reused = reuse_;
    auto start = Clock::now();
    CostSummary cost = build(result_.poses);
    while (result_.rounds < config_.max_rounds && !result_.converged) {
      if (!round(&cost, start)) return;
      start = Clock::now();
    }
    if (config_.compute_covariances) covariances();
  }

 private:
  CostSummary build(const std::vector<Pose2>& poses) {
    const CpuTimer timer(&result_.times.build_s);
    return equations_.build(poses);
  }

  // One Gauss-Newton round on the system already built at result_.poses.
  bool round(CostSummary* cost, Clock::time_point start) {
    RoundStats stats;
    stats.chi2_before = cost->chi2;
    stats.robust_cost_before = cost->robust_cost;
    const int number = result_.rounds + 1;
    FactorReport report;
    {
      const CpuTimer timer(&result_.times.factorize_s);
      report = solver_.factorize(equations_.matrix());
    }
    Eigen::VectorXd dx;
    if (report.ok()) {
      const CpuTimer timer(&result_.times.solve_s);
      report = solver_.solve(equations_.rhs(), &dx);
    }
    if (!report.ok())
      return fail_factor(report, "round " + std::to_string(number), equations_.block_of_node(), &result_), false;
    if (!dx.allFinite()) {
      fail(&result_, OptimizationStatus::kSolverFailed, "round " + std::to_string(number) + ": update is not finite");
      return false;
    }
    apply(dx, equations_.block_of_node(), &result_.poses, &stats);
    *cost = build(result_.poses);  // the next round's system, at the new poses
    stats.chi2_after = cost->chi2;
    stats.robust_cost_after = cost->robust_cost;
    stats.time_s = seconds_since(start);
    result_.round_stats.push_back(stats);
    result_.rounds = number;
    result_.converged = stats.max_update_translation_m < config_.convergence_translation_m &&
                        stats.max_update_heading_rad < config_.convergence_heading_rad;
    return true;
  }

  // Marginals from the information matrix at the final poses (built by the last round).
  void covariances() {
    const auto start = Clock::now();
    const CpuTimer timer(&result_.times.covariance_s);
    FactorReport report = solver_.factorize(equations_.matrix());
    std::vector<Eigen::Matrix3d> blocks;
    if (report.ok()) report = solver_.inverse_diagonal_blocks(&blocks, config_.covariance_method);
    if (!report.ok()) return fail_factor(report, "covariances", equations_.block_of_node(), &result_);
    const auto& block_of_node = equations_.block_of_node();
    result_.covariances.assign(block_of_node.size(), Eigen::Matrix3d::Zero());
    for (std::size_t i = 0; i < block_of_node.size(); ++i)
      if (block_of_node[i] >= 0) result_.covariances[i] = blocks[static_cast<std::size_t>(block_of_node[i])];
    result_.covariance_time_s = seconds_since(start);
  }

  const OptimizerConfig& config_;
  NormalEquations& equations_;
  SparseCholesky& solver_;
  const bool reuse_;
  OptimizationResult& result_;
};

bool same_options(const SolverOptions& a, const SolverOptions& b) {
  return a.method == b.method && a.ordering == b.ordering;
}

/// What a PoseOptimizer keeps between calls: the solver with its analysis, its options
/// and the elimination order of the pose blocks.
struct SolverState {
  std::unique_ptr<SparseCholesky> solver;
  SolverOptions options;
  std::vector<int> position_of_block;  ///< natural block -> place in the elimination order
};

/// Block numbers in elimination order: node i gets position_of_block[block_of_node[i]].
std::vector<int> renumber(const std::vector<int>& block_of_node, const std::vector<int>& position_of_block) {
  std::vector<int> out(block_of_node.size(), -1);
  for (std::size_t i = 0; i < out.size(); ++i)
    if (block_of_node[i] >= 0) out[i] = position_of_block[static_cast<std::size_t>(block_of_node[i])];
  return out;
}

/// A new solver and the fill-reducing order of the blocks of `natural` (the pattern in
/// node order) in `*state`.
FactorReport new_ordering(const SymmetricBlockMatrix& natural, const SolverOptions& options, SolverState* state) {
  state->solver = std::make_unique<SparseCholesky>(options);
  state->options = options;
  std::vector<int> order;
  const FactorReport r = state->solver->block_ordering(natural, &order);
  if (!r.ok()) return state->solver.reset(), r;
  state->position_of_block.assign(order.size(), -1);
  for (std::size_t k = 0; k < order.size(); ++k)
    state->position_of_block[static_cast<std::size_t>(order[k])] = static_cast<int>(k);
  return r;
}

/// optimize() with the state of earlier calls (empty: none); replaces the state when its
/// analysis cannot be reused.
OptimizationResult optimize_with(const PoseGraph& graph, const OptimizerConfig& config, SolverState* state) {
  const double cpu_start = process_cpu_s();
  OptimizationResult result;
  result.poses = graph.initial_poses;
  if (std::string why = validate(graph); !why.empty()) {
    fail(&result, OptimizationStatus::kInvalidInput, std::move(why));
    return result;
  }
  const GaugeAnalysis gauge = analyze_gauge(graph, config);
  result.num_components = gauge.num_components;
  result.fixed_nodes = gauge.fixed_nodes;
  if (gauge.status != GaugeStatus::kOk) {
    fail(&result, from_gauge(gauge.status), gauge.message);
    return result;
  }
  int num_blocks = 0;
  const std::vector<int> block_of_node = number_free_nodes(gauge.fixed, &num_blocks);
  std::unique_ptr<NormalEquations> equations;
  if (num_blocks == 0) {
    equations = std::make_unique<NormalEquations>(graph, block_of_node);
    result.converged = true;
    if (config.compute_covariances) result.covariances.assign(graph.initial_poses.size(), Eigen::Matrix3d::Zero());
    result.times.setup_s = process_cpu_s() - cpu_start;
  } else {
    const SolverOptions options{config.cholesky, config.ordering};
    bool reuse = false;
    if (state->solver && same_options(options, state->options) &&
        state->position_of_block.size() == static_cast<std::size_t>(num_blocks)) {
      equations = std::make_unique<NormalEquations>(graph, renumber(block_of_node, state->position_of_block));
      reuse = state->solver->analysed_pattern_equals(equations->matrix());
    }
    if (!reuse) {
      FactorReport ordered;
      {
        const SymmetricBlockMatrix natural = normal_matrix_pattern(graph, block_of_node);
        const CpuTimer timer(&result.times.analyze_s);
        ordered = new_ordering(natural, options, state);
      }
      if (!ordered.ok()) {
        fail_factor(ordered, "analysis", block_of_node, &result);
        return result;
      }
      equations = std::make_unique<NormalEquations>(graph, renumber(block_of_node, state->position_of_block));
    }
    result.times.setup_s = process_cpu_s() - cpu_start - result.times.analyze_s;
    Optimizer(config, equations.get(), state->solver.get(), reuse, &result).run();
  }
  {
    const CpuTimer timer(&result.times.evaluate_s);
    equations->evaluate(result.poses, &result.mahalanobis);
  }
  result.times.total_s = process_cpu_s() - cpu_start;
  return result;
}

}  // namespace

const char* to_string(OptimizationStatus status) {
  switch (status) {
    case OptimizationStatus::kOk:
      return "ok";
    case OptimizationStatus::kInvalidInput:
      return "invalid input";
    case OptimizationStatus::kDisconnected:
      return "disconnected";
    case OptimizationStatus::kUnderconstrained:
      return "underconstrained";
    case OptimizationStatus::kNotPositiveDefinite:
      return "not positive definite";
    case OptimizationStatus::kSolverFailed:
      return "solver failed";
  }
  return "unknown";
}

OptimizationResult optimize(const PoseGraph& graph, const OptimizerConfig& config) {
  SolverState state;
  return optimize_with(graph, config, &state);
}

struct PoseOptimizer::State : SolverState {};

PoseOptimizer::PoseOptimizer() : state_(std::make_unique<State>()) {}
PoseOptimizer::~PoseOptimizer() = default;

OptimizationResult PoseOptimizer::optimize(const PoseGraph& graph, const OptimizerConfig& config) {
  OptimizationResult r = optimize_with(graph, config, state_.get());
  ++calls_;
  if (r.analysis_reused) ++reused_;
  // A failed factorisation leaves the analysis valid, but start afresh after any failure.
  if (!r.ok()) *state_ = State{};
  return r;
}

}  // namespace umbra::optimization
