#include "sim/grid.hpp"

namespace umbra::sim {

UniformGrid::UniformGrid(const std::vector<Aabb>& boxes, GridConfig config) {
  if (boxes.empty()) return;
  Eigen::Vector2d lo = boxes.front().min, hi = boxes.front().max;
  for (const auto& b : boxes) lo = lo.cwiseMin(b.min), hi = hi.cwiseMax(b.max);
  const double pad = 1e-6 + 1e-9 * (hi - lo).cwiseAbs().maxCoeff();
  lo -= Eigen::Vector2d::Constant(pad);
  hi += Eigen::Vector2d::Constant(pad);
  cell_ = std::max(config.cell_size_m, 1e-3);
  const Eigen::Vector2d extent = hi - lo;
  auto cells_for = [&](double c) {
    return std::ceil(extent.x() / c) * std::ceil(extent.y() / c);
  };
  while (cells_for(cell_) > static_cast<double>(std::max<std::size_t>(config.max_cells, 1))) cell_ *= 2.0;
  min_ = lo;
  nx_ = std::max(1, static_cast<int>(std::ceil(extent.x() / cell_)));
  ny_ = std::max(1, static_cast<int>(std::ceil(extent.y() / cell_)));

  auto cell_range = [&](const Aabb& b, int* x0, int* x1, int* y0, int* y1) {
    *x0 = std::clamp(static_cast<int>(std::floor((b.min.x() - min_.x()) / cell_)), 0, nx_ - 1);
    *x1 = std::clamp(static_cast<int>(std::floor((b.max.x() - min_.x()) / cell_)), 0, nx_ - 1);
    *y0 = std::clamp(static_cast<int>(std::floor((b.min.y() - min_.y()) / cell_)), 0, ny_ - 1);
    *y1 = std::clamp(static_cast<int>(std::floor((b.max.y() - min_.y()) / cell_)), 0, ny_ - 1);
  };
  const std::size_t n_cells = cell_count();
  std::vector<std::uint32_t> counts(n_cells + 1, 0);
  for (const auto& b : boxes) {
    int x0, x1, y0, y1;
    cell_range(b, &x0, &x1, &y0, &y1);
    for (int y = y0; y <= y1; ++y)
      for (int x = x0; x <= x1; ++x) ++counts[static_cast<std::size_t>(y) * static_cast<std::size_t>(nx_) + static_cast<std::size_t>(x) + 1];
  }
  for (std::size_t c = 0; c < n_cells; ++c) counts[c + 1] += counts[c];
  cell_start_ = counts;
  items_.resize(cell_start_.back());
  std::vector<std::uint32_t> fill(cell_start_.begin(), cell_start_.end() - 1);
  for (std::size_t i = 0; i < boxes.size(); ++i) {
    int x0, x1, y0, y1;
    cell_range(boxes[i], &x0, &x1, &y0, &y1);
    for (int y = y0; y <= y1; ++y)
      for (int x = x0; x <= x1; ++x)
        items_[fill[static_cast<std::size_t>(y) * static_cast<std::size_t>(nx_) + static_cast<std::size_t>(x)]++] =
            static_cast<std::uint32_t>(i);
  }
}

bool UniformGrid::clip(const Eigen::Vector2d& origin, const Eigen::Vector2d& dir, double* t0, double* t1) const {
  const Eigen::Vector2d hi = min_ + Eigen::Vector2d(nx_ * cell_, ny_ * cell_);
  for (int axis = 0; axis < 2; ++axis) {
    const double o = origin[axis], d = dir[axis];
    if (d == 0.0) {
      if (o < min_[axis] || o > hi[axis]) return false;
      continue;
    }
    double ta = (min_[axis] - o) / d, tb = (hi[axis] - o) / d;
    if (ta > tb) std::swap(ta, tb);
    *t0 = std::max(*t0, ta);
    *t1 = std::min(*t1, tb);
  }
  return *t0 <= *t1;
}

}  // namespace umbra::sim
