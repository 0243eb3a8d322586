#pragma once
// Sparse Cholesky solves of the map optimisation's normal equations (Yang et al. 2011,
// section 3.4: V = (G^T C^-1 G)^-1 G^T C^-1 D, solved, never inverted) with CHOLMOD.
// The pattern is analysed once (fill-reducing ordering, symbolic factor) and the values
// re-factorised every round. CHOLMOD stays inside sparse_solver.cpp.
#include <Eigen/Core>
#include <memory>
#include <string>
#include <vector>

#include "optimization/block_matrix.hpp"

namespace umbra::optimization {

enum class CholeskyMethod { kAuto, kSimplicial, kSupernodal };

/// Fill-reducing ordering of the pose blocks (computed on the block pattern, so that the
/// three variables of a pose stay together). kAuto: AMD, and METIS when AMD fills badly.
enum class CholeskyOrdering { kAuto, kAmd, kMetis, kNesdis };

/// Names for configuration files: "auto", "simplicial", "supernodal"; "auto", "amd",
/// "metis", "nesdis". parse_* return false (and leave `*out` alone) for any other text.
const char* to_string(CholeskyMethod method);
const char* to_string(CholeskyOrdering ordering);
bool parse_cholesky_method(const std::string& text, CholeskyMethod* out);
bool parse_cholesky_ordering(const std::string& text, CholeskyOrdering* out);

/// How the diagonal blocks of the inverse are computed from the factor.
enum class MarginalMethod {
  kTakahashi,     ///< recurrence over the block pattern of L (marginals.hpp); the fast default
  kSparseSolves,  ///< one sparse forward solve L y = P e per variable (cholmod_solve2 with Bset)
};

struct SolverOptions {
  CholeskyMethod method = CholeskyMethod::kSimplicial;
  CholeskyOrdering ordering = CholeskyOrdering::kAuto;
};

enum class FactorStatus {
  kOk,
  kNotPositiveDefinite,  ///< a pivot <= 0: the system is singular or indefinite
  kFailed,               ///< CHOLMOD error (out of memory, invalid input, ...)
};

struct FactorReport {
  FactorStatus status = FactorStatus::kOk;
  std::string message;     ///< empty when kOk
  int failed_column = -1;  ///< for kNotPositiveDefinite: a column of the original matrix
  bool ok() const { return status == FactorStatus::kOk; }
};

struct SolverStats {
  int dimension = 0;
  long matrix_nonzeros = 0;    ///< stored upper triangle
  double factor_nonzeros = 0;  ///< nnz(L) from the analysis
  double factor_flops = 0;     ///< flop count of one factorisation from the analysis
  bool supernodal = false;
  bool block_aligned = false;  ///< each pose's 3 variables are consecutive in the ordering
  double analyze_time_s = 0.0;
};

class SparseCholesky {
 public:
  explicit SparseCholesky(const SolverOptions& options = {});
  ~SparseCholesky();
  SparseCholesky(const SparseCholesky&) = delete;
  SparseCholesky& operator=(const SparseCholesky&) = delete;

  /// Fill-reducing ordering of the block pattern of `m`, expanded to its variables, and the
  /// symbolic analysis; once, before any factorize(). CHOLMOD then permutes (two
  /// transposes of A) at every factorisation.
  FactorReport analyze(const SymmetricBlockMatrix& m);
  /// The fill-reducing ordering analyze() would use, as blocks: `(*order)[k]` is the block
  /// of `m` eliminated k-th.
  FactorReport block_ordering(const SymmetricBlockMatrix& m, std::vector<int>* order);
  /// Symbolic analysis of a matrix already assembled in elimination order (blocks
  /// renumbered by block_ordering()): the natural ordering, so that factorize() hands
  /// the matrix to CHOLMOD as it is, without permuting it.
  FactorReport analyze_in_given_order(const SymmetricBlockMatrix& m);
  /// True when analyze() has run on a matrix with exactly the pattern of `m` (then
  /// factorize(m) may follow without a new analysis).
  bool analysed_pattern_equals(const SymmetricBlockMatrix& m) const;
  /// Numeric factorisation A = L L^T (fill-reducing permutation) of the values of `m`,
  /// which must have the analysed pattern.
  FactorReport factorize(const SymmetricBlockMatrix& m);
  /// x = A^-1 b with the current factor.
  FactorReport solve(const Eigen::VectorXd& b, Eigen::VectorXd* x) const;
  /// The 3x3 diagonal blocks of A^-1 with the current factor (a copy of it; the factor
  /// stays usable). kTakahashi needs a block-aligned ordering (stats().block_aligned) and
  /// falls back to kSparseSolves otherwise. kSparseSolves: with P A P^T = L L^T,
  /// (A^-1)_bb = Y^T Y where Y = L^-1 P E_b and E_b the three unit columns of block b
  /// (only the elimination-tree path of b is touched).
  FactorReport inverse_diagonal_blocks(std::vector<Eigen::Matrix3d>* blocks,
                                       MarginalMethod method = MarginalMethod::kTakahashi) const;

  /// The 3x3 diagonal blocks of A^-1 B A^-1 with the current factor, for a symmetric `b`
  /// whose pattern lies in A's (the same block numbering): the derivative of the Takahashi
  /// recurrence (takahashi_sandwich_diagonal_blocks), as fast whatever B's rank. Needs a
  /// block-aligned ordering (stats().block_aligned): kFailed otherwise, and when B has an
  /// entry outside the factor's pattern. `b` is taken (move it in: freed once permuted).
  /// With `keep_factor` false the factor and the matrix are used up (their memory freed
  /// before the recurrence's): analyze() and factorize() again before the next solve.
  FactorReport sandwich_diagonal_blocks(SymmetricBlockMatrix b, std::vector<Eigen::Matrix3d>* blocks,
                                        bool keep_factor = true);

  SolverStats stats() const;

 private:
  FactorReport analyze_with(const SymmetricBlockMatrix& m, bool natural);
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace umbra::optimization
