// Robust kernels of the map optimisation (Yang et al. 2011, section 3.4).
#include "optimization/robust_kernel.hpp"

#include <cmath>

namespace umbra::optimization {

double robust_weight(const RobustKernel& kernel, double d) {
  const double k = kernel.scale;
  switch (kernel.type) {
    case RobustKernel::Type::kHuber:
      return d <= k ? 1.0 : k / d;
    case RobustKernel::Type::kCauchy:
      return 1.0 / (1.0 + (d / k) * (d / k));
    case RobustKernel::Type::kNone:
      break;
  }
  return 1.0;
}

double robust_cost(const RobustKernel& kernel, double d) {
  const double k = kernel.scale;
  switch (kernel.type) {
    case RobustKernel::Type::kHuber:
      return d <= k ? d * d : 2.0 * k * d - k * k;
    case RobustKernel::Type::kCauchy:
      return k * k * std::log1p((d / k) * (d / k));
    case RobustKernel::Type::kNone:
      break;
  }
  return d * d;
}

bool is_valid(const RobustKernel& kernel) {
  if (kernel.type == RobustKernel::Type::kNone) return true;
  return std::isfinite(kernel.scale) && kernel.scale > 0.0;
}

}  // namespace umbra::optimization
