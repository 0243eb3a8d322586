#include "localization/place_descriptor.hpp"

#include <algorithm>
#include <cmath>

namespace umbra::localization {

PlaceDescriptor place_descriptor(const ScanPoints& scan, const PlaceDescriptorConfig& config) {
  PlaceDescriptor out{};
  const double nearest = std::max(config.min_range_m, 1e-6);  // log-spaced bins begin above 0
  if (!(config.max_range_m > nearest)) return out;
  const double lo = std::log(nearest);
  const double bins_per_log = kPlaceBins / (std::log(config.max_range_m) - lo);
  std::array<int, kPlaceBins> counts{};
  int total = 0;
  for (const Eigen::Vector2d& p : scan.points) {
    const double r = p.norm();
    if (!(r >= nearest) || !(r < config.max_range_m)) continue;
    const int bin = static_cast<int>((std::log(r) - lo) * bins_per_log);
    ++counts[static_cast<std::size_t>(std::clamp(bin, 0, kPlaceBins - 1))];
    ++total;
  }
  if (total == 0) return out;
  int cumulative = 0;
  for (int b = 0; b < kPlaceBins; ++b) {
    cumulative += counts[static_cast<std::size_t>(b)];
    out[static_cast<std::size_t>(b)] = static_cast<float>(cumulative) / static_cast<float>(total);
  }
  return out;
}

double place_distance(const PlaceDescriptor& a, const PlaceDescriptor& b) {
  double sum = 0.0;
  for (std::size_t k = 0; k < a.size(); ++k) sum += std::abs(static_cast<double>(a[k]) - static_cast<double>(b[k]));
  return sum;
}

}  // namespace umbra::localization
