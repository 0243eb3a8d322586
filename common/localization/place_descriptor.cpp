#include "localization/place_descriptor.hpp"

#include <algorithm>
#include <cmath>

namespace umbra::localization {

PlaceDescriptor place_descriptor(const ScanPoints& scan, const PlaceDescriptorConfig& config) {
  PlaceDescriptor out{};
  const double lo = std::log(std::max(config.min_range_m, 1e-6));
  const double hi = std::log(std::max(config.max_range_m, config.min_range_m * (1.0 + 1e-9) + 1e-9));
  std::array<int, kPlaceBins> counts{};
  int total = 0;
  for (const Eigen::Vector2d& p : scan.points) {
    const double r = p.norm();
    if (!(r >= config.min_range_m) || !(r < config.max_range_m)) continue;
    const int bin = static_cast<int>((std::log(r) - lo) / (hi - lo) * kPlaceBins);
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
