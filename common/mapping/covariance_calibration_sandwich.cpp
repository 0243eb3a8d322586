// The sandwich covariance of the map's estimate (covariance_calibration.hpp, part 3): the
// estimate weighs its constraints by W, their errors have the claim's covariance.
#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>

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

}  // namespace

int claim_sandwich_terms(const optimization::PoseGraph& graph, const std::vector<Eigen::Matrix3d>& extra,
                         const optimization::OptimizerConfig& optimizer, const optimization::OptimizationResult& r,
                         std::vector<Eigen::Matrix3d>* covariances) {
  const int n = graph.num_nodes();
  if (static_cast<int>(r.poses.size()) != n || static_cast<int>(covariances->size()) != n) return -1;
  std::vector<bool> fixed(static_cast<std::size_t>(n), false);
  for (int f : r.fixed_nodes)
    if (f >= 0 && f < n) fixed[static_cast<std::size_t>(f)] = true;
  int blocks = 0;
  std::vector<int> block_of_node = optimization::number_free_nodes(fixed, &blocks);
  if (blocks == 0) return 0;
  optimization::NormalEquations equations(graph, block_of_node);
  equations.build(r.poses);  // A = J^T W J at the estimate (the final solve has no robust kernels)
  optimization::SolverOptions options;
  options.method = optimizer.cholesky;
  options.ordering = optimizer.ordering;
  optimization::SparseCholesky cholesky(options);
  if (!cholesky.analyze(equations.matrix()).ok() || !cholesky.factorize(equations.matrix()).ok()) return -1;
  std::vector<Eigen::Matrix3d> added(static_cast<std::size_t>(n), Eigen::Matrix3d::Zero());
  Eigen::VectorXd b(3 * blocks), x;
  int solves = 0;
  for (std::size_t i = 0; i < extra.size() && i < graph.relative.size(); ++i) {
    if (extra[i].isZero(0.0)) continue;
    const optimization::RelativePoseConstraint& c = graph.relative[i];
    const int bi = block_of_node[static_cast<std::size_t>(c.from)], bj = block_of_node[static_cast<std::size_t>(c.to)];
    if (bi < 0 && bj < 0) continue;
    const optimization::RelativeLinearization lin =
        optimization::linearize(c, r.poses[static_cast<std::size_t>(c.from)], r.poses[static_cast<std::size_t>(c.to)]);
    const Eigen::LDLT<Eigen::Matrix3d> w(c.covariance);  // W_i = C_i^-1: solved, not inverted
    if (w.info() != Eigen::Success) return -1;
    for (const Eigen::Vector3d& d : square_root_terms(extra[i])) {
      const Eigen::Vector3d wd = w.solve(d);  // the residual moves by -d: the gradient by J^T W d
      b.setZero();
      if (bi >= 0) b.segment<3>(3 * bi) = lin.jacobian_from.transpose() * wd;
      if (bj >= 0) b.segment<3>(3 * bj) = lin.jacobian_to.transpose() * wd;
      if (!cholesky.solve(b, &x).ok()) return -1;
      ++solves;
      for (int k = 0; k < n; ++k) {
        const int bk = block_of_node[static_cast<std::size_t>(k)];
        if (bk < 0) continue;
        const Eigen::Vector3d v = x.segment<3>(3 * bk);
        added[static_cast<std::size_t>(k)] += v * v.transpose();
      }
    }
  }
  for (int k = 0; k < n; ++k) (*covariances)[static_cast<std::size_t>(k)] += added[static_cast<std::size_t>(k)];
  return solves;
}

}  // namespace umbra::mapping
