#pragma once
// The parameters of mapper --update (map_update.hpp).
namespace umbra::mapper {

struct UpdateConfig {
  /// A stored covariance is a marginal: n frames each held by its own would count the
  /// old drive's absolute information (its GPS) about n times and freeze the old map
  /// where it was, for the frames of one drive share its errors (one chain between the
  /// same anchors). Instead each frame keeps its share w_i = tr(C_i^-1) / sum_j tr(C_j^-1)
  /// of this many frames' worth of information per GPS window the drive's kept fixes span
  /// (at least one window): its covariance divided by anchors * w_i. With 1, the priors
  /// of a drive are a covariance intersection weighted by the frames' information
  /// (consistent whatever their correlation) per window: the drive is held about as
  /// firmly as its best-held frames, one per window, and frames far from GPS loosely.
  /// The old map's shape comes back from re-registering its scans (the front end, the
  /// loop closer and the dense pass run over the old frames too), its stored poses step
  /// to step standing in for its odometry. 0: each frame held by its full marginal.
  /// (20 anchors per drive were chosen when the frames' covariances counted the
  /// registrations of one scan as independent, 2-6x too small in variance; with honest
  /// covariances 20 put only 85 % of the frames within their 3 sigma of the three-drive
  /// map: the city loop, seeds 1-3, drives 2 and 3 added one by one.)
  double prior_anchors = 1.0;
  /// Fixes further apart than this start a new window (mapping::GpsAnchorConfig's).
  double window_gap_s = 20.0;
  /// Floors added to the stored variances (a map made from a given trajectory stores
  /// zero covariances): the smallest uncertainty a prior claims.
  double min_prior_sigma_m = 0.005;
  double min_prior_sigma_deg = 0.05;
};

}  // namespace umbra::mapper
