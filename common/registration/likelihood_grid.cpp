#include "registration/likelihood_grid.hpp"

#include <algorithm>
#include <cmath>

namespace umbra::registration {

LikelihoodGrid::LikelihoodGrid(const std::vector<Eigen::Vector2d>& points, const Eigen::Vector2d& min,
                               const Eigen::Vector2d& max, double resolution_m, double sigma_m, int levels) {
  rebuild(points, min, max, resolution_m, sigma_m, levels);
  std::vector<float>().swap(scratch_);  // a grid built once keeps no scratch memory
}

void LikelihoodGrid::rebuild(const std::vector<Eigen::Vector2d>& points, const Eigen::Vector2d& min,
                             const Eigen::Vector2d& max, double resolution_m, double sigma_m, int levels) {
  resolution_ = resolution_m;
  origin_ = min;
  width_ = std::max(1, static_cast<int>(std::ceil((max.x() - min.x()) / resolution_m)) + 1);
  height_ = std::max(1, static_cast<int>(std::ceil((max.y() - min.y()) / resolution_m)) + 1);
  const std::size_t w = static_cast<std::size_t>(width_);
  const std::size_t n = w * static_cast<std::size_t>(height_);
  level_.resize(static_cast<std::size_t>(std::max(1, levels)));
  std::vector<float>& base = level_[0];
  base.assign(n, 0.0f);
  const int reach = std::max(1, static_cast<int>(std::ceil(3.0 * sigma_m / resolution_m)));
  // exp(-d^2 / 2 sigma^2) tabulated over d^2 in cell units, out to the stamp's corner.
  const double max_d2 = 2.0 * (reach + 1.0) * (reach + 1.0);
  constexpr int kBins = 2048;
  std::vector<float> table(kBins + 1);
  const double cell2 = resolution_m * resolution_m / (2.0 * sigma_m * sigma_m);
  for (int b = 0; b <= kBins; ++b) table[static_cast<std::size_t>(b)] = static_cast<float>(std::exp(-cell2 * max_d2 * b / kBins));
  const double to_bin = kBins / max_d2;
  for (const auto& p : points) {
    const double fx = (p.x() - origin_.x()) / resolution_m, fy = (p.y() - origin_.y()) / resolution_m;
    const int cx = static_cast<int>(std::lround(fx)), cy = static_cast<int>(std::lround(fy));
    for (int y = std::max(0, cy - reach); y <= std::min(height_ - 1, cy + reach); ++y) {
      const double dy = y - fy;
      float* row = &base[static_cast<std::size_t>(y) * w];
      for (int x = std::max(0, cx - reach); x <= std::min(width_ - 1, cx + reach); ++x) {
        const double dx = x - fx;
        const double f = std::min<double>(kBins, (dx * dx + dy * dy) * to_bin);
        const std::size_t b = std::min<std::size_t>(kBins - 1, static_cast<std::size_t>(f));
        const float u = static_cast<float>(f - static_cast<double>(b));
        const float v = table[b] + u * (table[b + 1] - table[b]);
        row[x] = std::max(row[x], v);
      }
    }
  }
  // Level l: maximum over the 2^l x 2^l block whose lower-left cell is (x, y): the
  // maximum of level l-1 at x and x + 2^(l-1), then likewise in y (separable).
  std::vector<float>& tmp = scratch_;
  tmp.resize(n);
  const std::size_t h = static_cast<std::size_t>(height_);
  for (int l = 1; l < levels; ++l) {
    const std::size_t half = static_cast<std::size_t>(1) << (l - 1);
    const float* prev = level_[static_cast<std::size_t>(l - 1)].data();
    // Row by row, the cells with a partner half a block to the right, then the rest
    // (plain loops the compiler vectorises).
    const std::size_t split = std::min(half, w);
    for (std::size_t y = 0; y < h; ++y) {
      const float* in = prev + y * w;
      float* out = tmp.data() + y * w;
      for (std::size_t x = 0; x + split < w; ++x) out[x] = std::max(in[x], in[x + half]);
      for (std::size_t x = w - split; x < w; ++x) out[x] = in[x];
    }
    std::vector<float>& next_level = level_[static_cast<std::size_t>(l)];
    next_level.resize(n);
    float* next = next_level.data();
    const std::size_t rows = std::min(half, h);
    for (std::size_t y = 0; y + rows < h; ++y) {
      const float* a = tmp.data() + y * w;
      const float* b = a + half * w;
      float* out = next + y * w;
      for (std::size_t x = 0; x < w; ++x) out[x] = std::max(a[x], b[x]);
    }
    std::copy(tmp.begin() + static_cast<std::ptrdiff_t>((h - rows) * w), tmp.begin() + static_cast<std::ptrdiff_t>(n),
              next + (h - rows) * w);
  }
}

Eigen::Vector2i LikelihoodGrid::cell(const Eigen::Vector2d& p) const {
  return {static_cast<int>(std::lround((p.x() - origin_.x()) / resolution_)),
          static_cast<int>(std::lround((p.y() - origin_.y()) / resolution_))};
}

}  // namespace umbra::registration
