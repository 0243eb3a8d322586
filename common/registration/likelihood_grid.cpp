#include "registration/likelihood_grid.hpp"

#include <algorithm>
#include <cmath>

namespace umbra::registration {

LikelihoodGrid::LikelihoodGrid(const std::vector<Eigen::Vector2d>& points, const Eigen::Vector2d& min,
                               const Eigen::Vector2d& max, double resolution_m, double sigma_m, int levels)
    : resolution_(resolution_m), origin_(min) {
  width_ = std::max(1, static_cast<int>(std::ceil((max.x() - min.x()) / resolution_m)) + 1);
  height_ = std::max(1, static_cast<int>(std::ceil((max.y() - min.y()) / resolution_m)) + 1);
  const std::size_t n = static_cast<std::size_t>(width_) * static_cast<std::size_t>(height_);
  std::vector<float> base(n, 0.0f);
  const int reach = std::max(1, static_cast<int>(std::ceil(3.0 * sigma_m / resolution_m)));
  const double inv2s2 = 1.0 / (2.0 * sigma_m * sigma_m);
  for (const auto& p : points) {
    const Eigen::Vector2i c = cell(p);
    for (int dy = -reach; dy <= reach; ++dy) {
      const int y = c.y() + dy;
      if (y < 0 || y >= height_) continue;
      for (int dx = -reach; dx <= reach; ++dx) {
        const int x = c.x() + dx;
        if (x < 0 || x >= width_) continue;
        const Eigen::Vector2d centre = origin_ + resolution_m * Eigen::Vector2d(x, y);
        const float v = static_cast<float>(std::exp(-(centre - p).squaredNorm() * inv2s2));
        float& cellv = base[static_cast<std::size_t>(y) * static_cast<std::size_t>(width_) + static_cast<std::size_t>(x)];
        cellv = std::max(cellv, v);
      }
    }
  }
  level_.push_back(std::move(base));
  // Level l: maximum over the 2^l x 2^l block whose lower-left cell is (x, y),
  // from two 2^(l-1) blocks of level l-1 in each direction.
  for (int l = 1; l < levels; ++l) {
    const int half = 1 << (l - 1);
    const auto& prev = level_.back();
    std::vector<float> next(n, 0.0f);
    for (int y = 0; y < height_; ++y)
      for (int x = 0; x < width_; ++x) {
        float m = 0.0f;
        for (int dy = 0; dy <= half; dy += half)
          for (int dx = 0; dx <= half; dx += half) {
            const int xx = x + dx, yy = y + dy;
            if (xx < width_ && yy < height_)
              m = std::max(m, prev[static_cast<std::size_t>(yy) * static_cast<std::size_t>(width_) + static_cast<std::size_t>(xx)]);
          }
        next[static_cast<std::size_t>(y) * static_cast<std::size_t>(width_) + static_cast<std::size_t>(x)] = m;
      }
    level_.push_back(std::move(next));
  }
}

Eigen::Vector2i LikelihoodGrid::cell(const Eigen::Vector2d& p) const {
  return {static_cast<int>(std::lround((p.x() - origin_.x()) / resolution_)),
          static_cast<int>(std::lround((p.y() - origin_.y()) / resolution_))};
}

}  // namespace umbra::registration
