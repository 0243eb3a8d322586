// Takahashi recurrence for the marginal covariances of the map optimisation (Yang et al.
// 2011, section 3.4: the diagonal blocks of (G^T C^-1 G)^-1, never formed densely).
#include "optimization/marginals.hpp"

#include <Eigen/Core>
#include <algorithm>

namespace umbra::optimization {
namespace {

// X L_JJ = B for X, with L_JJ lower triangular: L_JJ^T X^T = B^T.
Eigen::Matrix3d right_solve_lower(const Eigen::Matrix3d& l, const Eigen::Matrix3d& b) {
  return l.transpose().triangularView<Eigen::Upper>().solve(b.transpose()).transpose();
}

class Takahashi {
 public:
  explicit Takahashi(const BlockFactor& f) : f_(f), sigma_(f.columns.size()), diag_(f.columns.size()) {}

  std::vector<Eigen::Matrix3d> run() {
    for (int j = static_cast<int>(f_.columns.size()) - 1; j >= 0; --j) column(j);
    return diag_;
  }

 private:
  // Sigma_KI for I < K from block column I (K is on its pattern by chordality); the walk
  // pointer `*from` only advances, as the K asked for increase.
  const Eigen::Matrix3d& below(int i, int k, std::size_t* from) const {
    const auto& rows = f_.columns[static_cast<std::size_t>(i)].rows;
    const auto it = std::lower_bound(rows.begin() + static_cast<long>(*from), rows.end(), k);
    *from = static_cast<std::size_t>(it - rows.begin());
    return sigma_[static_cast<std::size_t>(i)][*from];
  }

  void column(int j) {
    const BlockFactor::Column& c = f_.columns[static_cast<std::size_t>(j)];
    const std::size_t m = c.rows.size();
    // t[a] = sum over K in S_J of Sigma_{S[a] K} L_KJ, each pair (a <= b) visited once.
    std::vector<Eigen::Matrix3d> t(m, Eigen::Matrix3d::Zero());
    for (std::size_t a = 0; a < m; ++a) {
      const int i = c.rows[a];
      t[a] += diag_[static_cast<std::size_t>(i)] * c.blocks[a];
      std::size_t from = 0;
      for (std::size_t b = a + 1; b < m; ++b) {
        const Eigen::Matrix3d& s_ki = below(i, c.rows[b], &from);  // Sigma_{K I}
        t[a] += s_ki.transpose() * c.blocks[b];
        t[b] += s_ki * c.blocks[a];
      }
    }
    auto& sigma_j = sigma_[static_cast<std::size_t>(j)];
    sigma_j.resize(m);
    Eigen::Matrix3d correction = Eigen::Matrix3d::Zero();
    for (std::size_t a = 0; a < m; ++a) {
      sigma_j[a] = -right_solve_lower(c.diagonal, t[a]);
      correction += sigma_j[a].transpose() * c.blocks[a];
    }
    const Eigen::Matrix3d l_inv_t =
        c.diagonal.transpose().triangularView<Eigen::Upper>().solve(Eigen::Matrix3d::Identity());
    const Eigen::Matrix3d d = right_solve_lower(c.diagonal, l_inv_t - correction);
    diag_[static_cast<std::size_t>(j)] = 0.5 * (d + d.transpose());
  }

  const BlockFactor& f_;
  std::vector<std::vector<Eigen::Matrix3d>> sigma_;  ///< Sigma_IJ on the pattern of column J
  std::vector<Eigen::Matrix3d> diag_;
};

}  // namespace

std::vector<Eigen::Matrix3d> takahashi_diagonal_blocks(const BlockFactor& factor) { return Takahashi(factor).run(); }

}  // namespace umbra::optimization
