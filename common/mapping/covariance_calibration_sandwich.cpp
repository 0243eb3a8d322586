// The sandwich covariance of the map's estimate (covariance_calibration.hpp, part 3): the
// estimate weighs its constraints by W, their errors have the claim's covariance.
#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <memory>
#include <utility>

#include "mapping/covariance_calibration.hpp"
#include "optimization/constraints.hpp"
#include "optimization/normal_equations.hpp"
#include "optimization/sparse_solver.hpp"

namespace umbra::mapping {
namespace {

// D's eigen-directions times the square roots of their (positive) eigenvalues; those
// below `relative` of the largest are left out (rounding of claim - covariance).
std::vector<Eigen::Vector3d> square_root_terms(const Eigen::Matrix3d& d, double relative = 1e-9) {
  std::vector<Eigen::Vector3d> out;
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(d);
  if (eig.info() != Eigen::Success) return out;
  const double largest = eig.eigenvalues()(2);
  if (!(largest > 0.0)) return out;
  for (int k = 0; k < 3; ++k)
    if (eig.eigenvalues()(k) > relative * largest) out.push_back(std::sqrt(eig.eigenvalues()(k)) * eig.eigenvectors().col(k));
  return out;
}

// One direction d of a widened constraint between blocks `from` and `to` (-1: fixed): the
// gradient's parts J^T W d there.
struct Direction {
  int from = -1, to = -1;
  Eigen::Vector3d g_from = Eigen::Vector3d::Zero(), g_to = Eigen::Vector3d::Zero();
};

// Every widened direction of `extra`; false when a constraint's covariance does not factorise.
bool directions_of(const optimization::PoseGraph& graph, const std::vector<Eigen::Matrix3d>& extra,
                   const std::vector<int>& block_of_node, const std::vector<Pose2>& poses, std::vector<Direction>* out) {
  for (std::size_t i = 0; i < extra.size() && i < graph.relative.size(); ++i) {
    if (extra[i].isZero(0.0)) continue;
    const optimization::RelativePoseConstraint& c = graph.relative[i];
    const int bi = block_of_node[static_cast<std::size_t>(c.from)], bj = block_of_node[static_cast<std::size_t>(c.to)];
    if (bi < 0 && bj < 0) continue;
    const optimization::RelativeLinearization lin =
        optimization::linearize(c, poses[static_cast<std::size_t>(c.from)], poses[static_cast<std::size_t>(c.to)]);
    const Eigen::LDLT<Eigen::Matrix3d> w(c.covariance);  // W_i = C_i^-1: solved, not inverted
    if (w.info() != Eigen::Success) return false;
    for (const Eigen::Vector3d& d : square_root_terms(extra[i])) {
      const Eigen::Vector3d wd = w.solve(d);  // the residual moves by -d: the gradient by J^T W d
      Direction g;
      if (bi >= 0) g.from = bi, g.g_from = lin.jacobian_from.transpose() * wd;
      if (bj >= 0) g.to = bj, g.g_to = lin.jacobian_to.transpose() * wd;
      out->push_back(g);
    }
  }
  return true;
}

// The reference: x = A^-1 g per direction, x_k x_k^T into every block.
bool by_solves(const optimization::SparseCholesky& cholesky, int blocks, const std::vector<Direction>& directions,
               std::vector<Eigen::Matrix3d>* added) {
  Eigen::VectorXd b(3 * blocks), x;
  for (const Direction& g : directions) {
    b.setZero();
    if (g.from >= 0) b.segment<3>(3 * g.from) = g.g_from;
    if (g.to >= 0) b.segment<3>(3 * g.to) = g.g_to;
    if (!cholesky.solve(b, &x).ok()) return false;
    for (int k = 0; k < blocks; ++k) {
      const Eigen::Vector3d v = x.segment<3>(3 * k);
      (*added)[static_cast<std::size_t>(k)] += v * v.transpose();
    }
  }
  return true;
}

// B = sum g g^T on the pattern of `a` (freed first: the factor holds what is needed of A),
// then the diagonal blocks of A^-1 B A^-1 from A's factor, which is used up.
optimization::FactorReport by_takahashi(optimization::SparseCholesky* cholesky,
                                        std::unique_ptr<optimization::NormalEquations> a,
                                        const std::vector<Direction>& directions, std::vector<Eigen::Matrix3d>* added) {
  optimization::SymmetricBlockMatrix b = a->matrix();
  a.reset();
  b.set_zero();
  for (const Direction& g : directions) {
    if (g.from >= 0) b.add_diagonal(g.from, g.g_from * g.g_from.transpose());
    if (g.to >= 0) b.add_diagonal(g.to, g.g_to * g.g_to.transpose());
    if (g.from >= 0 && g.to >= 0 && g.from != g.to) {
      const int slot = b.find_slot(g.from, g.to);
      if (slot < 0) return {optimization::FactorStatus::kFailed, "a widened link outside A's pattern", -1};
      b.add_off_diagonal(slot, g.from, g.g_from * g.g_to.transpose());
    }
  }
  return cholesky->sandwich_diagonal_blocks(std::move(b), added, /*keep_factor=*/false);
}

}  // namespace

int claim_sandwich_terms(const optimization::PoseGraph& graph, const std::vector<Eigen::Matrix3d>& extra,
                         const optimization::OptimizerConfig& optimizer, const optimization::OptimizationResult& r,
                         std::vector<Eigen::Matrix3d>* covariances, SandwichMethod method) {
  const int n = graph.num_nodes();
  if (static_cast<int>(r.poses.size()) != n || static_cast<int>(covariances->size()) != n) return -1;
  std::vector<bool> fixed(static_cast<std::size_t>(n), false);
  for (int f : r.fixed_nodes)
    if (f >= 0 && f < n) fixed[static_cast<std::size_t>(f)] = true;
  int blocks = 0;
  std::vector<int> block_of_node = optimization::number_free_nodes(fixed, &blocks);
  if (blocks == 0) return 0;
  std::vector<Direction> directions;
  if (!directions_of(graph, extra, block_of_node, r.poses, &directions)) return -1;
  if (directions.empty()) return 0;
  auto equations = std::make_unique<optimization::NormalEquations>(graph, block_of_node);
  equations->build(r.poses);  // A = J^T W J at the estimate (the final solve has no robust kernels)
  optimization::SolverOptions options;
  options.method = optimizer.cholesky;
  options.ordering = optimizer.ordering;
  optimization::SparseCholesky cholesky(options);
  if (!cholesky.analyze(equations->matrix()).ok() || !cholesky.factorize(equations->matrix()).ok()) return -1;
  std::vector<Eigen::Matrix3d> added;
  const bool takahashi = method == SandwichMethod::kTakahashi && cholesky.stats().block_aligned;
  if (takahashi && !by_takahashi(&cholesky, std::move(equations), directions, &added).ok()) return -1;
  if (!takahashi) {
    added.assign(static_cast<std::size_t>(blocks), Eigen::Matrix3d::Zero());
    if (!by_solves(cholesky, blocks, directions, &added)) return -1;
  }
  if (static_cast<int>(added.size()) != blocks) return -1;
  for (int k = 0; k < n; ++k) {
    const int bk = block_of_node[static_cast<std::size_t>(k)];
    if (bk >= 0) (*covariances)[static_cast<std::size_t>(k)] += added[static_cast<std::size_t>(bk)];
  }
  return static_cast<int>(directions.size());
}

}  // namespace umbra::mapping
