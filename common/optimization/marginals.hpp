#pragma once
// Marginal covariances of the map optimisation (Yang et al. 2011, section 3.4): the 3x3
// diagonal blocks of (G^T C^-1 G)^-1, from its Cholesky factor without any dense inverse,
// by the Takahashi recurrence (Takahashi, Fagan & Chen 1973) over the block pattern of L:
// with Sigma = (L L^T)^-1 and S_J the row blocks below the diagonal of block column J,
//   Sigma_IJ = -(sum_{K in S_J} Sigma_IK L_KJ) L_JJ^-1              (I in S_J)
//   Sigma_JJ = (L_JJ^-T - sum_{K in S_J} Sigma_KJ^T L_KJ) L_JJ^-1,
// from the last block column to the first; every Sigma_IK needed lies on the pattern of L.
#include <Eigen/Core>
#include <vector>

namespace umbra::optimization {

/// A lower-triangular factor with 3x3 blocks, columns in elimination order.
struct BlockFactor {
  struct Column {
    Eigen::Matrix3d diagonal = Eigen::Matrix3d::Identity();  ///< L_JJ, lower triangular
    std::vector<int> rows;                                   ///< sorted block rows > J
    std::vector<Eigen::Matrix3d> blocks;                     ///< L_IJ for each row
  };
  std::vector<Column> columns;
};

/// Diagonal blocks of (L L^T)^-1, in the factor's (elimination) order. L must be
/// chordal (a Cholesky factor's pattern) with nonsingular diagonal blocks.
std::vector<Eigen::Matrix3d> takahashi_diagonal_blocks(const BlockFactor& factor);

/// Diagonal blocks of A^-1 B A^-1 (A = L L^T, `factor`; B symmetric on L's pattern) without
/// a solve per column of B: d(A^-1) = -A^-1 dA A^-1, so they are minus the derivative of
/// the diagonal blocks of (A + t B)^-1 at t = 0, exact (forward-mode differentiation, no
/// step): the factorisation differentiated block column by block column (right-looking,
/// A_JJ = L_JJ L_JJ^T, L_IJ = A_IJ L_JJ^-T, then A_IK -= L_IJ L_KJ^T) gives dL on L's
/// pattern, then the Takahashi recurrence above and its derivative run together. `b`
/// holds B in the factor's order and pattern: `diagonal` the full symmetric B_JJ, `rows`
/// those of L's column J, `blocks` B_IJ (zero where B has none); it is overwritten.
/// Costs about three Takahashi recurrences, whatever the rank of B.
std::vector<Eigen::Matrix3d> takahashi_sandwich_diagonal_blocks(const BlockFactor& factor, BlockFactor* b);

}  // namespace umbra::optimization
