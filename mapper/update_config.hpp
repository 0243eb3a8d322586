#pragma once
// The parameters of mapper --update (map_update.hpp).
namespace umbra::mapper {

struct UpdateConfig {
  /// A stored covariance is a marginal: n frames each held by its own would count the
  /// old drive's absolute information (its GPS) about n times and freeze the old map
  /// where it was. Instead each frame keeps its share w_i = tr(C_i^-1) / sum_j tr(C_j^-1)
  /// of this many frames' worth of information (its covariance divided by
  /// anchors * w_i): the priors of a drive together hold it about as firmly as its
  /// best-held frames (those its GPS windows anchored), one per window; frames far from
  /// GPS are held loosely. The old map's shape comes back from re-registering its scans
  /// (the front end, the loop closer and the dense pass run over the old frames too),
  /// its stored poses step to step standing in for its odometry. 0: each frame held by
  /// its full marginal. 20 chosen on the simulated city loop's map drives (seeds 1 and 2,
  /// drive 2 added to the map of drive 1: RMSE 0.198 / 0.175 / 0.187 / 0.246 m for 2, 20,
  /// 50, 200 against 0.17 m mapping both together).
  double prior_anchors = 20.0;
  /// Floors added to the stored variances (a map made from a given trajectory stores
  /// zero covariances): the smallest uncertainty a prior claims.
  double min_prior_sigma_m = 0.005;
  double min_prior_sigma_deg = 0.05;
};

}  // namespace umbra::mapper
