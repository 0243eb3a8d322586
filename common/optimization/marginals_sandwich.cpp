// The diagonal blocks of A^-1 B A^-1 from A's Cholesky factor (marginals.hpp): the
// derivative of the Takahashi recurrence along A + t B, exact, instead of one solve per
// column of B (the sandwich covariance of the map's estimate, Yang et al. 2011, section
// 3.4, with the claims of mapping/covariance_calibration.hpp).
#include <Eigen/Core>
#include <algorithm>

#include "optimization/marginals.hpp"

namespace umbra::optimization {
namespace {

// X L = B for X, with L lower triangular: L^T X^T = B^T.
Eigen::Matrix3d right_solve_lower(const Eigen::Matrix3d& l, const Eigen::Matrix3d& b) {
  return l.transpose().triangularView<Eigen::Upper>().solve(b.transpose()).transpose();
}

// X L^T = B for X, with L lower triangular: L X^T = B^T.
Eigen::Matrix3d right_solve_lower_transposed(const Eigen::Matrix3d& l, const Eigen::Matrix3d& b) {
  return l.triangularView<Eigen::Lower>().solve(b.transpose()).transpose();
}

// The position of block row `k` in `rows` at or after `*from` (advanced to it); -1 when
// it is not there (a pattern that is no Cholesky factor's).
int find_row(const std::vector<int>& rows, int k, std::size_t* from) {
  const auto it = std::lower_bound(rows.begin() + static_cast<long>(*from), rows.end(), k);
  *from = static_cast<std::size_t>(it - rows.begin());
  return it != rows.end() && *it == k ? static_cast<int>(*from) : -1;
}

// dA = dL L^T + L dL^T, block column by block column, `d` holding dA on L's pattern and
// left holding dL. Diagonal: dA_JJ = dL_JJ L_JJ^T + L_JJ dL_JJ^T gives
// dL_JJ = L_JJ Phi(L_JJ^-1 dA_JJ L_JJ^-T), Phi the lower triangle with half its diagonal;
// below it dL_IJ = (dA_IJ - L_IJ dL_JJ^T) L_JJ^-T; then the update A_IK -= L_IJ L_KJ^T of
// the later columns, differentiated. False when a pattern entry is missing.
bool differentiate_factor(const BlockFactor& l, BlockFactor* d) {
  for (std::size_t j = 0; j < l.columns.size(); ++j) {
    const BlockFactor::Column& c = l.columns[j];
    BlockFactor::Column& dc = d->columns[j];
    const auto lower = c.diagonal.triangularView<Eigen::Lower>();
    const Eigen::Matrix3d x = lower.solve(dc.diagonal);                   // L^-1 dA
    const Eigen::Matrix3d m = lower.solve(x.transpose()).transpose();     // L^-1 dA L^-T
    Eigen::Matrix3d phi = m.triangularView<Eigen::StrictlyLower>();
    phi.diagonal() = 0.5 * m.diagonal();
    dc.diagonal = c.diagonal * phi;
    for (std::size_t a = 0; a < c.rows.size(); ++a)
      dc.blocks[a] = right_solve_lower_transposed(c.diagonal, dc.blocks[a] - c.blocks[a] * dc.diagonal.transpose());
    for (std::size_t a = 0; a < c.rows.size(); ++a) {
      const auto k = static_cast<std::size_t>(c.rows[a]);
      BlockFactor::Column& target = d->columns[k];
      target.diagonal -= dc.blocks[a] * c.blocks[a].transpose() + c.blocks[a] * dc.blocks[a].transpose();
      std::size_t from = 0;
      for (std::size_t b = a + 1; b < c.rows.size(); ++b) {  // row I = rows[b] > K of column K
        const int at = find_row(l.columns[k].rows, c.rows[b], &from);
        if (at < 0) return false;
        target.blocks[static_cast<std::size_t>(at)] -=
            dc.blocks[b] * c.blocks[a].transpose() + c.blocks[b] * dc.blocks[a].transpose();
      }
    }
  }
  return true;
}

// The Takahashi recurrence (marginals.cpp) and its derivative along dL, from the last
// block column to the first. With T_I = sum_K Sigma_IK L_KJ:
//   Sigma_IJ L_JJ = -T_I            ->  dSigma_IJ = -(dT_I + Sigma_IJ dL_JJ) L_JJ^-1
//   Sigma_JJ L_JJ = L_JJ^-T - C     ->  dSigma_JJ = (d(L_JJ^-T) - dC - Sigma_JJ dL_JJ) L_JJ^-1
// with C = sum_I Sigma_IJ^T L_IJ and d(L^-T) = -L^-T dL^T L^-T.
class DifferentiatedTakahashi {
 public:
  DifferentiatedTakahashi(const BlockFactor& l, const BlockFactor& dl)
      : l_(l), dl_(dl), sigma_(l.columns.size()), dsigma_(l.columns.size()), diag_(l.columns.size()),
        ddiag_(l.columns.size()) {}

  // -dSigma_JJ, in the factor's order; empty when a pattern entry is missing.
  std::vector<Eigen::Matrix3d> run() {
    for (int j = static_cast<int>(l_.columns.size()) - 1; j >= 0; --j)
      if (!column(static_cast<std::size_t>(j))) return {};
    for (Eigen::Matrix3d& d : ddiag_) d = -d;
    return std::move(ddiag_);
  }

 private:
  bool column(std::size_t j) {
    const BlockFactor::Column& c = l_.columns[j];
    const BlockFactor::Column& dc = dl_.columns[j];
    const std::size_t m = c.rows.size();
    std::vector<Eigen::Matrix3d> t(m, Eigen::Matrix3d::Zero()), dt(m, Eigen::Matrix3d::Zero());
    for (std::size_t a = 0; a < m; ++a) {
      const auto i = static_cast<std::size_t>(c.rows[a]);
      t[a] += diag_[i] * c.blocks[a];
      dt[a] += ddiag_[i] * c.blocks[a] + diag_[i] * dc.blocks[a];
      std::size_t from = 0;
      for (std::size_t b = a + 1; b < m; ++b) {
        const int at = find_row(l_.columns[i].rows, c.rows[b], &from);
        if (at < 0) return false;
        const Eigen::Matrix3d& s_ki = sigma_[i][static_cast<std::size_t>(at)];  // Sigma_{K I}
        const Eigen::Matrix3d& ds_ki = dsigma_[i][static_cast<std::size_t>(at)];
        t[a] += s_ki.transpose() * c.blocks[b];
        t[b] += s_ki * c.blocks[a];
        dt[a] += ds_ki.transpose() * c.blocks[b] + s_ki.transpose() * dc.blocks[b];
        dt[b] += ds_ki * c.blocks[a] + s_ki * dc.blocks[a];
      }
    }
    auto& sigma_j = sigma_[j];
    auto& dsigma_j = dsigma_[j];
    sigma_j.resize(m), dsigma_j.resize(m);
    Eigen::Matrix3d correction = Eigen::Matrix3d::Zero(), dcorrection = Eigen::Matrix3d::Zero();
    for (std::size_t a = 0; a < m; ++a) {
      sigma_j[a] = -right_solve_lower(c.diagonal, t[a]);
      dsigma_j[a] = -right_solve_lower(c.diagonal, dt[a] + sigma_j[a] * dc.diagonal);
      correction += sigma_j[a].transpose() * c.blocks[a];
      dcorrection += dsigma_j[a].transpose() * c.blocks[a] + sigma_j[a].transpose() * dc.blocks[a];
    }
    const Eigen::Matrix3d l_inv_t =
        c.diagonal.transpose().triangularView<Eigen::Upper>().solve(Eigen::Matrix3d::Identity());
    const Eigen::Matrix3d d = right_solve_lower(c.diagonal, l_inv_t - correction);
    diag_[j] = 0.5 * (d + d.transpose());
    const Eigen::Matrix3d dl_inv_t = -l_inv_t * dc.diagonal.transpose() * l_inv_t;
    const Eigen::Matrix3d dd = right_solve_lower(c.diagonal, dl_inv_t - dcorrection - diag_[j] * dc.diagonal);
    ddiag_[j] = 0.5 * (dd + dd.transpose());
    return true;
  }

  const BlockFactor& l_;
  const BlockFactor& dl_;
  std::vector<std::vector<Eigen::Matrix3d>> sigma_, dsigma_;  ///< on the pattern of column J
  std::vector<Eigen::Matrix3d> diag_, ddiag_;
};

}  // namespace

std::vector<Eigen::Matrix3d> takahashi_sandwich_diagonal_blocks(const BlockFactor& factor, BlockFactor* b) {
  if (b->columns.size() != factor.columns.size()) return {};
  for (std::size_t j = 0; j < factor.columns.size(); ++j)
    if (b->columns[j].rows != factor.columns[j].rows || b->columns[j].blocks.size() != factor.columns[j].rows.size())
      return {};
  if (!differentiate_factor(factor, b)) return {};
  return DifferentiatedTakahashi(factor, *b).run();
}

}  // namespace umbra::optimization
