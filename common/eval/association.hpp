#pragma once
// Pairs each estimated pose with the ground truth at its timestamp: the nearest ground
// truth pose when it lies within a tolerance, else the linear interpolation between the
// two ground truth poses around it (heading wrapped), else nothing (outside the ground
// truth's time span, or inside a gap too long to interpolate across).
#include <cstddef>
#include <vector>

#include "core/timed_pose.hpp"

namespace umbra::eval {

struct AssociationConfig {
  double time_tolerance_s = 1e-3;  ///< |t_est - t_gt| up to this is an exact match
  double max_gap_s = 0.5;          ///< never interpolate between ground truth poses further apart
};

enum class MatchKind { kExact, kInterpolated };

struct AssociatedPose {
  double timestamp_s = 0.0;       ///< of the estimate
  Pose2 estimate;
  Pose2 reference;                ///< ground truth at timestamp_s
  std::size_t estimate_index = 0; ///< position in the estimate trajectory as given
  MatchKind kind = MatchKind::kExact;
};

struct AssociationResult {
  std::vector<AssociatedPose> pairs;  ///< sorted by timestamp (stable for equal times)
  std::size_t estimates = 0;          ///< poses offered
  std::size_t exact = 0;
  std::size_t interpolated = 0;
  std::size_t skipped_outside_span = 0;  ///< before the first or after the last ground truth pose
  std::size_t skipped_in_gap = 0;        ///< between ground truth poses more than max_gap_s apart
  std::vector<std::size_t> skipped_indices;  ///< positions in the estimate of the skipped poses

  std::size_t matched() const { return exact + interpolated; }
  std::size_t skipped() const { return skipped_outside_span + skipped_in_gap; }
};

/// Associates every pose of `estimate` with `reference`. Neither needs to be sorted;
/// an empty reference skips everything as outside the span.
AssociationResult associate(const Trajectory& reference, const Trajectory& estimate,
                            const AssociationConfig& config = {});

}  // namespace umbra::eval
