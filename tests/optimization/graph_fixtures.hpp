#pragma once
// Shared helpers of the optimisation tests (Yang et al. 2011, section 3.4): random poses,
// chains of exact relative measurements, and an independent dense Gauss-Newton reference
// (dense stacked Jacobian, dense normal equations, Eigen LDLT).
#include <gtest/gtest.h>

#include <Eigen/Cholesky>
#include <Eigen/Core>
#include <initializer_list>
#include <random>
#include <utility>
#include <vector>

#include "optimization/lu_milios.hpp"

namespace umbra::optimization::testing {

inline void expect_pose_near(const Pose2& a, const Pose2& b, double tol_m, double tol_rad) {
  EXPECT_LT(translation_distance(a, b), tol_m)
      << "(" << a.x << ", " << a.y << ", " << a.heading << ") vs (" << b.x << ", " << b.y << ", " << b.heading << ")";
  EXPECT_LT(heading_distance(a, b), tol_rad) << a.heading << " vs " << b.heading;
}

inline double max_translation_error(const std::vector<Pose2>& a, const std::vector<Pose2>& b) {
  double worst = 0.0;
  for (std::size_t i = 0; i < a.size(); ++i) worst = std::max(worst, translation_distance(a[i], b[i]));
  return worst;
}

inline Eigen::Matrix3d diagonal_covariance(double sigma_m, double sigma_rad) {
  return Eigen::Vector3d(sigma_m * sigma_m, sigma_m * sigma_m, sigma_rad * sigma_rad).asDiagonal();
}

inline Pose2 perturb(const Pose2& p, std::mt19937* rng, double sigma_m, double sigma_rad) {
  std::normal_distribution<double> n(0.0, 1.0);
  return {p.x + sigma_m * n(*rng), p.y + sigma_m * n(*rng), wrap_angle(p.heading + sigma_rad * n(*rng))};
}

/// Exact odometry i -> i+1 along `truth`; initial poses = truth (callers overwrite).
inline PoseGraph chain_graph(const std::vector<Pose2>& truth, const Eigen::Matrix3d& covariance) {
  PoseGraph g;
  for (const Pose2& p : truth) g.add_node(p);
  for (int i = 0; i + 1 < g.num_nodes(); ++i) g.add_relative(i, i + 1, truth[i].between(truth[i + 1]), covariance);
  return g;
}

/// Dead reckoning of the graph's first num_nodes-1 relative constraints (a chain) from `start`.
inline std::vector<Pose2> dead_reckoning(const PoseGraph& g, const Pose2& start) {
  std::vector<Pose2> poses{start};
  for (int i = 0; i + 1 < g.num_nodes(); ++i) poses.push_back(poses.back() * g.relative[i].measurement);
  return poses;
}

struct DenseSystem {
  Eigen::MatrixXd h;  ///< J^T W J over the free nodes
  Eigen::VectorXd b;  ///< -J^T W r
};

/// Dense stacked Jacobian and residual, whitened by the covariances' Cholesky factors and
/// scaled by sqrt of the robust weights.
class DenseStack {
 public:
  DenseStack(int rows, const std::vector<bool>& fixed) : col_(fixed.size(), -1) {
    int n = 0;
    for (std::size_t i = 0; i < fixed.size(); ++i)
      if (!fixed[i]) col_[i] = 3 * n++;
    j_ = Eigen::MatrixXd::Zero(rows, 3 * n);
    r_ = Eigen::VectorXd::Zero(rows);
  }

  template <int R>
  void add(const Eigen::Matrix<double, R, 1>& residual, const Eigen::Matrix<double, R, R>& covariance,
           const RobustKernel& kernel, std::initializer_list<std::pair<int, Eigen::Matrix<double, R, 3>>> blocks) {
    const Eigen::LLT<Eigen::Matrix<double, R, R>> chol(covariance);
    const Eigen::Matrix<double, R, 1> e = chol.matrixL().solve(residual);
    const double sqrt_w = std::sqrt(robust_weight(kernel, e.norm()));
    r_.segment<R>(row_) = sqrt_w * e;
    for (const auto& [node, jac] : blocks)
      if (col_[node] >= 0) j_.block<R, 3>(row_, col_[node]) += sqrt_w * chol.matrixL().solve(jac);
    row_ += R;
  }

  DenseSystem normal_equations() const { return {j_.transpose() * j_, -j_.transpose() * r_}; }

 private:
  std::vector<int> col_;
  Eigen::MatrixXd j_;
  Eigen::VectorXd r_;
  int row_ = 0;
};

/// The normal equations of one round built densely and independently of NormalEquations.
inline DenseSystem dense_system(const PoseGraph& g, const std::vector<Pose2>& poses, const std::vector<bool>& fixed) {
  const int rows = static_cast<int>(3 * g.relative.size() + 3 * g.priors.size() + 2 * g.positions.size());
  DenseStack stack(rows, fixed);
  for (const auto& c : g.relative) {
    const auto lin = linearize(c, poses[c.from], poses[c.to]);
    stack.add<3>(lin.residual, c.covariance, c.kernel, {{c.from, lin.jacobian_from}, {c.to, lin.jacobian_to}});
  }
  for (const auto& c : g.priors) {
    const auto lin = linearize(c, poses[c.node]);
    stack.add<3>(lin.residual, c.covariance, c.kernel, {{c.node, lin.jacobian}});
  }
  for (const auto& c : g.positions) {
    const auto lin = linearize(c, poses[c.node]);
    stack.add<2>(lin.residual, c.covariance, c.kernel, {{c.node, lin.jacobian}});
  }
  return stack.normal_equations();
}

/// Dense Gauss-Newton update of one round (LDLT of the dense normal matrix).
inline Eigen::VectorXd dense_update(const PoseGraph& g, const std::vector<Pose2>& poses,
                                    const std::vector<bool>& fixed) {
  const DenseSystem s = dense_system(g, poses, fixed);
  return s.h.ldlt().solve(s.b);
}

inline std::vector<Pose2> apply_dense_update(const std::vector<Pose2>& poses, const std::vector<bool>& fixed,
                                             const Eigen::VectorXd& dx) {
  std::vector<Pose2> out = poses;
  int k = 0;
  for (std::size_t i = 0; i < poses.size(); ++i)
    if (!fixed[i]) out[i] = apply_update(poses[i], dx.segment<3>(3 * k++));
  return out;
}

/// Dense inverse of the normal matrix, column by column through LDLT (test reference only).
inline Eigen::MatrixXd dense_inverse(const Eigen::MatrixXd& h) {
  return h.ldlt().solve(Eigen::MatrixXd::Identity(h.rows(), h.cols()));
}

}  // namespace umbra::optimization::testing
