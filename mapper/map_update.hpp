#pragma once
// mapper --update OLD --log NEW (issue 11): a new drive added to an existing map without
// the old drive's log. The old map's frames (points, poses and covariances are in the map
// file) enter the network as frames of their own drives with a pose prior of their
// stored covariance, so they may move within their uncertainty; the new drives are
// registered against them (mapping::build_map with priors).
#include <string>

#include "core/map.hpp"
#include "mapper/drive_set.hpp"

namespace umbra::mapper {

struct UpdateConfig {
  /// A stored covariance is a marginal: n frames each held by its own would count the
  /// old drive's absolute information (its GPS) n times and freeze the old map where it
  /// was. With this on, each prior's covariance is multiplied by the number of frames of
  /// its drive, so that the priors together hold the old map about as firmly as its GPS
  /// did once; its shape comes back from re-registering its scans (the front end, the
  /// loop closer and the dense pass run over the old frames too), and its stored poses
  /// step to step stand in for its odometry.
  bool spread_over_drive = true;
  /// Floors added to the stored variances (a map made from a given trajectory stores
  /// zero covariances): the smallest uncertainty a prior claims.
  double min_prior_sigma_m = 0.005;
  double min_prior_sigma_deg = 0.05;
};

/// The frames of `old` become drives 0 .. D-1 of `set` (which must be empty), with their
/// stored poses as odometry (identity alignment: they are already in the map frame) and
/// as pose priors. `path` labels drives without a label of their own.
void add_old_map(DriveSet* set, const Map& old, const std::string& path, const UpdateConfig& config);

}  // namespace umbra::mapper
