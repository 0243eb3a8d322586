#pragma once
// A likelihood field of a reference scan (Olson 2009, "Real-time correlative scan
// matching"): each cell holds exp(-d^2 / 2 sigma^2) of its distance d to the nearest
// reference point, and a pyramid of block-maximum grids so a branch-and-bound search
// can bound the score of a whole block of translations at once.
#include <Eigen/Core>
#include <vector>

namespace umbra::registration {

class LikelihoodGrid {
 public:
  /// An empty grid (one cell, zero), to be rebuilt.
  LikelihoodGrid() = default;
  /// Covers `min`..`max` (reference frame, m) at `resolution_m`; `levels` pyramid levels
  /// (level l: maximum over 2^l x 2^l blocks of level 0).
  LikelihoodGrid(const std::vector<Eigen::Vector2d>& points, const Eigen::Vector2d& min, const Eigen::Vector2d& max,
                 double resolution_m, double sigma_m, int levels);
  /// The same construction in this grid's storage: a grid rebuilt again and again (the
  /// localizer's searches) allocates and first-touches its memory once, which on a busy
  /// machine costs more than filling it.
  void rebuild(const std::vector<Eigen::Vector2d>& points, const Eigen::Vector2d& min, const Eigen::Vector2d& max,
               double resolution_m, double sigma_m, int levels);

  int width() const { return width_; }
  int height() const { return height_; }
  int levels() const { return static_cast<int>(level_.size()); }
  double resolution() const { return resolution_; }
  const Eigen::Vector2d& origin() const { return origin_; }
  /// Cell of a point (may be outside the grid).
  Eigen::Vector2i cell(const Eigen::Vector2d& p) const;
  /// Value at a cell of a level; 0 outside.
  float at(int level, int cx, int cy) const {
    if (cx < 0 || cy < 0 || cx >= width_ || cy >= height_) return 0.0f;
    return level_[static_cast<std::size_t>(level)][static_cast<std::size_t>(cy) * static_cast<std::size_t>(width_) +
                                                   static_cast<std::size_t>(cx)];
  }

 private:
  double resolution_ = 1.0;
  Eigen::Vector2d origin_ = Eigen::Vector2d::Zero();
  int width_ = 1, height_ = 1;
  std::vector<std::vector<float>> level_ = {std::vector<float>(1, 0.0f)};
  std::vector<float> scratch_;  ///< the pyramid's separable pass
};

}  // namespace umbra::registration
