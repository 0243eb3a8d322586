#pragma once
// A uniform grid over axis-aligned boxes, walked cell by cell along a ray
// (Amanatides & Woo 1987), so casting a beam costs the cells it crosses, not the size
// of the world.
#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

namespace umbra::sim {

struct Aabb {
  Eigen::Vector2d min = Eigen::Vector2d::Zero();
  Eigen::Vector2d max = Eigen::Vector2d::Zero();
};

struct GridConfig {
  double cell_size_m = 4.0;             ///< grown when the world would need more cells than max_cells
  std::size_t max_cells = 4'000'000;    ///< memory cap
};

class UniformGrid {
 public:
  /// Item i covers boxes[i]; the grid spans their union. No boxes: an empty grid.
  explicit UniformGrid(const std::vector<Aabb>& boxes, GridConfig config = {});

  bool empty() const { return nx_ == 0; }
  double cell_size_m() const { return cell_; }
  std::size_t cell_count() const { return static_cast<std::size_t>(nx_) * static_cast<std::size_t>(ny_); }

  /// Visits the cells the ray origin + t * dir (dir unit) crosses for t in [0, max_t],
  /// nearest first: visit(const std::uint32_t* items, std::size_t count, double t_enter,
  /// double t_exit) returns true to stop.
  template <class Visit>
  void traverse(const Eigen::Vector2d& origin, const Eigen::Vector2d& dir, double max_t, Visit&& visit) const;

 private:
  bool clip(const Eigen::Vector2d& origin, const Eigen::Vector2d& dir, double* t0, double* t1) const;

  Eigen::Vector2d min_ = Eigen::Vector2d::Zero();
  double cell_ = 1.0;
  int nx_ = 0, ny_ = 0;
  std::vector<std::uint32_t> cell_start_;  ///< CSR: items of cell c are items_[cell_start_[c] .. cell_start_[c+1])
  std::vector<std::uint32_t> items_;
};

template <class Visit>
void UniformGrid::traverse(const Eigen::Vector2d& origin, const Eigen::Vector2d& dir, double max_t,
                           Visit&& visit) const {
  double t0 = 0.0, t1 = max_t;
  if (empty() || !clip(origin, dir, &t0, &t1)) return;
  const Eigen::Vector2d p = origin + dir * t0;
  int ix = std::clamp(static_cast<int>(std::floor((p.x() - min_.x()) / cell_)), 0, nx_ - 1);
  int iy = std::clamp(static_cast<int>(std::floor((p.y() - min_.y()) / cell_)), 0, ny_ - 1);
  const double inf = std::numeric_limits<double>::infinity();
  const int step_x = dir.x() > 0.0 ? 1 : -1;
  const int step_y = dir.y() > 0.0 ? 1 : -1;
  const double delta_x = dir.x() != 0.0 ? cell_ / std::abs(dir.x()) : inf;
  const double delta_y = dir.y() != 0.0 ? cell_ / std::abs(dir.y()) : inf;
  auto boundary = [&](int i, int step, double lo, double o, double d) {
    if (d == 0.0) return inf;
    return (lo + static_cast<double>(i + (step > 0 ? 1 : 0)) * cell_ - o) / d;
  };
  double next_x = boundary(ix, step_x, min_.x(), origin.x(), dir.x());
  double next_y = boundary(iy, step_y, min_.y(), origin.y(), dir.y());
  double t_enter = t0;
  for (;;) {
    const double t_exit = std::min({next_x, next_y, t1});
    const std::size_t c = static_cast<std::size_t>(iy) * static_cast<std::size_t>(nx_) + static_cast<std::size_t>(ix);
    const std::uint32_t b = cell_start_[c], e = cell_start_[c + 1];
    if (visit(items_.data() + b, static_cast<std::size_t>(e - b), t_enter, t_exit)) return;
    if (t_exit >= t1) return;
    if (next_x < next_y) {
      ix += step_x;
      next_x += delta_x;
    } else {
      iy += step_y;
      next_y += delta_y;
    }
    if (ix < 0 || ix >= nx_ || iy < 0 || iy >= ny_) return;
    t_enter = t_exit;
  }
}

}  // namespace umbra::sim
