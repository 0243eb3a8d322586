#pragma once
// The normal matrix G^T C^-1 G of the map optimisation (Yang et al. 2011, section 3.4;
// Lu & Milios 1997) as a symmetric matrix of 3x3 blocks, one block row per optimised
// pose, stored as its upper triangle in compressed columns (CHOLMOD stype = 1). The
// pattern is fixed at construction; values are re-accumulated every round.
#include <Eigen/Core>
#include <utility>
#include <vector>

namespace umbra::optimization {

class SymmetricBlockMatrix {
 public:
  static constexpr int kBlock = 3;

  /// `off_diagonal` lists block pairs (a, b), a != b, in any order, duplicates allowed;
  /// every diagonal block is always present.
  SymmetricBlockMatrix(int num_blocks, const std::vector<std::pair<int, int>>& off_diagonal);

  int num_blocks() const { return num_blocks_; }
  int dimension() const { return kBlock * num_blocks_; }
  /// Slot of the off-diagonal block {a, b}, -1 when not in the pattern.
  int find_slot(int a, int b) const;

  void set_zero();
  /// Adds the upper triangle of the symmetric `m` to diagonal block (a, a).
  void add_diagonal(int a, const Eigen::Matrix3d& m);
  /// Adds `m` to block (row_block, other) of the full matrix (and so m^T to its mirror),
  /// where {row_block, other} is the pair of `slot`.
  void add_off_diagonal(int slot, int row_block, const Eigen::Matrix3d& m);

  // Upper triangle, compressed columns, rows sorted within each column.
  const std::vector<int>& column_starts() const { return column_starts_; }
  const std::vector<int>& row_indices() const { return row_indices_; }
  const std::vector<double>& values() const { return values_; }
  /// The full symmetric matrix, for tests and small problems.
  Eigen::MatrixXd to_dense() const;

 private:
  struct Slot {
    int row_block = 0;  ///< the smaller block index
    int col_block = 0;  ///< the larger one
    int offset = 0;     ///< entry (r, c) is values_[column_starts_[3 col_block + c] + offset + r]
  };
  int diagonal_offset(int a) const { return diagonal_offsets_[static_cast<std::size_t>(a)]; }

  int num_blocks_ = 0;
  std::vector<std::vector<int>> rows_of_column_;  ///< sorted row blocks above the diagonal
  std::vector<int> slot_base_;                    ///< first slot id of each block column
  std::vector<Slot> slots_;
  std::vector<int> diagonal_offsets_;
  std::vector<int> column_starts_;
  std::vector<int> row_indices_;
  std::vector<double> values_;
};

}  // namespace umbra::optimization
