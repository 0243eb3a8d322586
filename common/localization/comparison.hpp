#pragma once
// The side-by-side estimates of Yang et al. 2011, Fig. 23, from the same start as the
// localizer:
//  - dead reckoning: the start pose moved by the odometry alone;
//  - map matching without the UKF: each scan predicted from the previous estimate by
//    eq. (5) (the localizer's process model), matched to the map, and replaced by the raw eq. (6) pose when the match
//    verifies (else the prediction stands: odometry fallback).
#include "core/pose2.hpp"
#include "filter/motion_model.hpp"
#include "localization/map_matcher.hpp"
#include "localization/process_model.hpp"

namespace umbra::localization {

class DeadReckoning {
 public:
  DeadReckoning(const Pose2& start, const Pose2& start_odometry) : start_(start), start_odometry_(start_odometry) {}
  /// start (+) (start_odometry^-1 (+) odometry).
  Pose2 at(const Pose2& odometry) const { return start_.compose(start_odometry_.between(odometry)); }

 private:
  Pose2 start_, start_odometry_;
};

struct MapMatchingOnlyConfig {
  ProcessModel process_model = ProcessModel::kRelativePose;  ///< set to the localizer's
  /// ICP prior 1-sigma about the prediction (each step starts from the last match).
  double prior_sigma_translation_m = 0.3;
  double prior_sigma_rotation_rad = 0.05;
};

struct MapMatchingStep {
  Pose2 pose;
  bool matched = false;  ///< the raw eq. (6) pose of a verified match; else the prediction
};

class MapMatchingOnly {
 public:
  MapMatchingOnly(const MapMatcher& matcher, const MapMatchingOnlyConfig& config, const Pose2& start,
                  const Pose2& start_odometry);
  /// One scan; `usable` false: the scan only predicts.
  MapMatchingStep process(const Pose2& odometry, const ScanPoints& points, bool usable);

 private:
  const MapMatcher& matcher_;
  MapMatchingOnlyConfig config_;
  Pose2 pose_, odometry_;
};

}  // namespace umbra::localization
