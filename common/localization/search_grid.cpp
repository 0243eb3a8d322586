#include "localization/search_grid.hpp"

#include <algorithm>

namespace umbra::localization {

namespace {

// The square about `centre` that holds the disk of `radius_m` and its blur.
Eigen::Vector2d half_size(double radius_m, const registration::CorrelativeConfig& search) {
  return Eigen::Vector2d::Constant(radius_m + 3.0 * search.sigma_m);
}

}  // namespace

void SearchGrid::reserve(double radius_m, const registration::CorrelativeConfig& search) {
  reserved_radius_m_ = std::max(0.0, radius_m);
  const Eigen::Vector2d half = half_size(reserved_radius_m_, search);
  grid_.rebuild({}, -half, half, search.resolution_m, search.sigma_m, std::max(1, search.levels));
  clear();
}

bool SearchGrid::covers(const Eigen::Vector2d& centre, double radius_m) const {
  return built_ && (centre - centre_).norm() + radius_m <= radius_m_;
}

void SearchGrid::build(const MapCloud& cloud, const Eigen::Vector2d& centre, double radius_m, double margin_m,
                       const registration::CorrelativeConfig& search) {
  centre_ = centre;
  // Never smaller than the reserved grid: the same cell count reuses its storage (a
  // grid a single cell larger would be new memory).
  radius_m_ = std::max(std::max(0.0, radius_m) + std::max(0.0, margin_m), reserved_radius_m_);
  const ScanPoints points = cloud.within(centre, radius_m_);
  points_ = points.size();
  const Eigen::Vector2d half = half_size(radius_m_, search);
  grid_.rebuild(points.points, centre - half, centre + half, search.resolution_m, search.sigma_m,
                std::max(1, search.levels));
  built_ = true;
}

}  // namespace umbra::localization
