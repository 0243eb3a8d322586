// Linearised normal equations of the map optimisation (Yang et al. 2011, section 3.4:
// minimise E = (D - G V)^T C^-1 (D - G V), V = (G^T C^-1 G)^-1 G^T C^-1 D; Lu & Milios 1997).
#include "optimization/normal_equations.hpp"

namespace umbra::optimization {
namespace {

std::vector<std::pair<int, int>> off_diagonal_pairs(const PoseGraph& g, const std::vector<int>& block_of_node) {
  std::vector<std::pair<int, int>> pairs;
  pairs.reserve(g.relative.size());
  for (const auto& c : g.relative) {
    const int a = block_of_node[static_cast<std::size_t>(c.from)];
    const int b = block_of_node[static_cast<std::size_t>(c.to)];
    if (a >= 0 && b >= 0) pairs.emplace_back(a, b);
  }
  return pairs;
}

int count_blocks(const std::vector<int>& block_of_node) {
  int n = 0;
  for (int b : block_of_node) n = b >= 0 ? n + 1 : n;
  return n;
}

void add_cost(const RobustKernel& kernel, double d, CostSummary* cost) {
  cost->chi2 += d * d;
  cost->robust_cost += robust_cost(kernel, d);
}

}  // namespace

std::vector<int> number_free_nodes(const std::vector<bool>& fixed, int* num_blocks) {
  std::vector<int> block(fixed.size(), -1);
  int n = 0;
  for (std::size_t i = 0; i < fixed.size(); ++i)
    if (!fixed[i]) block[i] = n++;
  *num_blocks = n;
  return block;
}

SymmetricBlockMatrix normal_matrix_pattern(const PoseGraph& graph, const std::vector<int>& block_of_node) {
  return SymmetricBlockMatrix(count_blocks(block_of_node), off_diagonal_pairs(graph, block_of_node));
}

NormalEquations::NormalEquations(const PoseGraph& graph, std::vector<int> block_of_node)
    : graph_(graph),
      block_of_node_(std::move(block_of_node)),
      matrix_(count_blocks(block_of_node_), off_diagonal_pairs(graph, block_of_node_)),
      rhs_(Eigen::VectorXd::Zero(matrix_.dimension())) {
  relative_slot_.reserve(graph.relative.size());
  for (const auto& c : graph.relative) {
    relative_slot_.push_back(matrix_.find_slot(block(c.from), block(c.to)));
    relative_chol_.emplace_back(c.covariance);
  }
  for (const auto& c : graph.priors) prior_chol_.emplace_back(c.covariance);
  for (const auto& c : graph.positions) position_chol_.emplace_back(c.covariance);
}

CostSummary NormalEquations::build(const std::vector<Pose2>& poses) {
  matrix_.set_zero();
  rhs_.setZero();
  CostSummary cost;
  for (std::size_t k = 0; k < graph_.relative.size(); ++k) add_relative(k, poses, &cost);
  for (std::size_t k = 0; k < graph_.priors.size(); ++k) add_prior(k, poses, &cost);
  for (std::size_t k = 0; k < graph_.positions.size(); ++k) add_position(k, poses, &cost);
  return cost;
}

void NormalEquations::add_relative(std::size_t k, const std::vector<Pose2>& poses, CostSummary* cost) {
  const RelativePoseConstraint& c = graph_.relative[k];
  const RelativeLinearization lin =
      linearize(c, poses[static_cast<std::size_t>(c.from)], poses[static_cast<std::size_t>(c.to)]);
  const auto lower = relative_chol_[k].matrixL();
  const Eigen::Vector3d e = lower.solve(lin.residual);
  const Eigen::Matrix3d ai = lower.solve(lin.jacobian_from);
  const Eigen::Matrix3d aj = lower.solve(lin.jacobian_to);
  const double d = e.norm();
  const double w = robust_weight(c.kernel, d);
  add_cost(c.kernel, d, cost);
  const int bi = block(c.from), bj = block(c.to);
  if (bi >= 0) {
    matrix_.add_diagonal(bi, w * ai.transpose() * ai);
    rhs_.segment<3>(3 * bi) -= w * ai.transpose() * e;
  }
  if (bj >= 0) {
    matrix_.add_diagonal(bj, w * aj.transpose() * aj);
    rhs_.segment<3>(3 * bj) -= w * aj.transpose() * e;
  }
  if (bi >= 0 && bj >= 0) matrix_.add_off_diagonal(relative_slot_[k], bi, w * ai.transpose() * aj);
}

void NormalEquations::add_prior(std::size_t k, const std::vector<Pose2>& poses, CostSummary* cost) {
  const PosePrior& c = graph_.priors[k];
  const PriorLinearization lin = linearize(c, poses[static_cast<std::size_t>(c.node)]);
  const auto lower = prior_chol_[k].matrixL();
  add_unary<3>(c.node, c.kernel, lower.solve(lin.residual), lower.solve(lin.jacobian), cost);
}

void NormalEquations::add_position(std::size_t k, const std::vector<Pose2>& poses, CostSummary* cost) {
  const PositionConstraint& c = graph_.positions[k];
  const PositionLinearization lin = linearize(c, poses[static_cast<std::size_t>(c.node)]);
  const auto lower = position_chol_[k].matrixL();
  add_unary<2>(c.node, c.kernel, lower.solve(lin.residual), lower.solve(lin.jacobian), cost);
}

template <int N>
void NormalEquations::add_unary(int node, const RobustKernel& kernel, const Eigen::Matrix<double, N, 1>& e,
                                const Eigen::Matrix<double, N, 3>& a, CostSummary* cost) {
  const double d = e.norm();
  const double w = robust_weight(kernel, d);
  add_cost(kernel, d, cost);
  const int b = block(node);
  if (b < 0) return;
  matrix_.add_diagonal(b, w * a.transpose() * a);
  rhs_.segment<3>(3 * b) -= w * a.transpose() * e;
}

CostSummary NormalEquations::evaluate(const std::vector<Pose2>& poses, ConstraintDistances* distances) const {
  CostSummary cost;
  if (distances) *distances = ConstraintDistances{};
  auto pose = [&poses](int node) { return poses[static_cast<std::size_t>(node)]; };
  for (std::size_t k = 0; k < graph_.relative.size(); ++k) {
    const auto& c = graph_.relative[k];
    const double d = relative_chol_[k].matrixL().solve(residual(c, pose(c.from), pose(c.to))).norm();
    add_cost(c.kernel, d, &cost);
    if (distances) distances->relative.push_back(d);
  }
  for (std::size_t k = 0; k < graph_.priors.size(); ++k) {
    const double d = prior_chol_[k].matrixL().solve(residual(graph_.priors[k], pose(graph_.priors[k].node))).norm();
    add_cost(graph_.priors[k].kernel, d, &cost);
    if (distances) distances->priors.push_back(d);
  }
  for (std::size_t k = 0; k < graph_.positions.size(); ++k) {
    const auto& c = graph_.positions[k];
    const double d = position_chol_[k].matrixL().solve(residual(c, pose(c.node))).norm();
    add_cost(c.kernel, d, &cost);
    if (distances) distances->positions.push_back(d);
  }
  return cost;
}

}  // namespace umbra::optimization
