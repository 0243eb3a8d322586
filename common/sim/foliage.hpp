#pragma once
// Foliage (trees' crowns, bushes, hedges): a beam crossing a patch returns from a
// random depth inside it or passes through, differently at every scan. Each patch is
// a Poisson process along the beam with rate return_rate_per_m; overlapping patches
// compete and the nearest draw wins.
#include <Eigen/Core>
#include <optional>
#include <vector>

#include "sim/grid.hpp"
#include "sim/noise.hpp"
#include "sim/world.hpp"

namespace umbra::sim {

/// Where a ray is inside one patch: t in [enter_m, exit_m].
struct FoliageInterval {
  double enter_m = 0.0;
  double exit_m = 0.0;
  std::size_t patch = 0;
};

class FoliageField {
 public:
  explicit FoliageField(std::vector<FoliagePatch> patches, GridConfig grid = {});

  bool empty() const { return patches_.empty(); }
  const std::vector<FoliagePatch>& patches() const { return patches_; }

  /// The stretches of origin + t * dir (dir unit), t in [0, max_t], inside each patch,
  /// sorted by enter_m.
  std::vector<FoliageInterval> intervals(const Eigen::Vector2d& origin, const Eigen::Vector2d& dir,
                                         double max_t) const;

  /// Draws where the beam returns from foliage before max_t, or nullopt when it passes
  /// through every patch. One exponential draw per interval crossed.
  std::optional<double> sample_return(const Eigen::Vector2d& origin, const Eigen::Vector2d& dir, double max_t,
                                      NoiseStream& noise) const;

 private:
  std::vector<FoliagePatch> patches_;
  UniformGrid grid_;
};

/// Stretches of the ray inside a patch, clipped to [0, max_t] (unsorted helper).
void patch_intervals(const FoliagePatch& patch, std::size_t index, const Eigen::Vector2d& origin,
                     const Eigen::Vector2d& dir, double max_t, std::vector<FoliageInterval>* out);

}  // namespace umbra::sim
