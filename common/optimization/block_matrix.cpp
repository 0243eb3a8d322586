// Block pattern of the normal matrix of the map optimisation (Yang et al. 2011,
// section 3.4, V = (G^T C^-1 G)^-1 G^T C^-1 D, which is solved, not inverted).
#include "optimization/block_matrix.hpp"

#include <algorithm>

namespace umbra::optimization {

SymmetricBlockMatrix::SymmetricBlockMatrix(int num_blocks, const std::vector<std::pair<int, int>>& off_diagonal)
    : num_blocks_(num_blocks), rows_of_column_(static_cast<std::size_t>(num_blocks)) {
  for (const auto& [a, b] : off_diagonal)
    if (a != b) rows_of_column_[std::max(a, b)].push_back(std::min(a, b));
  const int n = dimension();
  column_starts_.assign(static_cast<std::size_t>(n) + 1, 0);
  diagonal_offsets_.assign(static_cast<std::size_t>(num_blocks), 0);
  slot_base_.assign(static_cast<std::size_t>(num_blocks), 0);
  for (int b = 0; b < num_blocks; ++b) {
    auto& rows = rows_of_column_[b];
    std::sort(rows.begin(), rows.end());
    rows.erase(std::unique(rows.begin(), rows.end()), rows.end());
    slot_base_[b] = static_cast<int>(slots_.size());
    const int above = kBlock * static_cast<int>(rows.size());
    for (std::size_t k = 0; k < rows.size(); ++k) slots_.push_back({rows[k], b, kBlock * static_cast<int>(k)});
    diagonal_offsets_[b] = above;
    for (int c = 0; c < kBlock; ++c) {
      const int col = kBlock * b + c;
      column_starts_[col + 1] = column_starts_[col] + above + c + 1;
    }
  }
  row_indices_.resize(static_cast<std::size_t>(column_starts_.back()));
  for (int b = 0; b < num_blocks; ++b) {
    for (int c = 0; c < kBlock; ++c) {
      int p = column_starts_[kBlock * b + c];
      for (int a : rows_of_column_[b])
        for (int r = 0; r < kBlock; ++r) row_indices_[p++] = kBlock * a + r;
      for (int r = 0; r <= c; ++r) row_indices_[p++] = kBlock * b + r;
    }
  }
  values_.assign(row_indices_.size(), 0.0);
}

int SymmetricBlockMatrix::find_slot(int a, int b) const {
  if (a == b || a < 0 || b < 0 || a >= num_blocks_ || b >= num_blocks_) return -1;
  const int lo = std::min(a, b), hi = std::max(a, b);
  const auto& rows = rows_of_column_[hi];
  const auto it = std::lower_bound(rows.begin(), rows.end(), lo);
  if (it == rows.end() || *it != lo) return -1;
  return slot_base_[hi] + static_cast<int>(it - rows.begin());
}

void SymmetricBlockMatrix::set_zero() { std::fill(values_.begin(), values_.end(), 0.0); }

void SymmetricBlockMatrix::add_diagonal(int a, const Eigen::Matrix3d& m) {
  for (int c = 0; c < kBlock; ++c) {
    const int base = column_starts_[kBlock * a + c] + diagonal_offset(a);
    for (int r = 0; r <= c; ++r) values_[base + r] += m(r, c);
  }
}

void SymmetricBlockMatrix::add_off_diagonal(int slot, int row_block, const Eigen::Matrix3d& m) {
  const Slot& s = slots_[static_cast<std::size_t>(slot)];
  const bool transpose = row_block != s.row_block;
  for (int c = 0; c < kBlock; ++c) {
    const int base = column_starts_[kBlock * s.col_block + c] + s.offset;
    for (int r = 0; r < kBlock; ++r) values_[base + r] += transpose ? m(c, r) : m(r, c);
  }
}

Eigen::MatrixXd SymmetricBlockMatrix::to_dense() const {
  const int n = dimension();
  Eigen::MatrixXd dense = Eigen::MatrixXd::Zero(n, n);
  for (int col = 0; col < n; ++col) {
    for (int p = column_starts_[col]; p < column_starts_[col + 1]; ++p) {
      dense(row_indices_[p], col) = values_[p];
      dense(col, row_indices_[p]) = values_[p];
    }
  }
  return dense;
}

}  // namespace umbra::optimization
