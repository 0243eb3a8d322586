#pragma once
// Yang et al. 2011, section 3.3: map frames M_i = {X_i, S_i}. A new frame is taken
// after a set travel or turn (the paper records a scan about every metre), holding the
// odometry pose, its timestamp and the preprocessed scan.
#include <Eigen/Core>
#include <cstddef>
#include <vector>

#include "core/pose2.hpp"
#include "core/scan_points.hpp"

namespace umbra::mapping {

struct KeyFrame {
  double timestamp_s = 0.0;
  Pose2 odometry;  ///< robot pose in the odometry frame at the scan
  ScanPoints scan;  ///< robot frame
  /// Which drive (0-based, the mapper's --log order) the frame came from. A map of several
  /// drives holds each drive's frames together, in time order within the drive.
  int drive = 0;
  /// Every return of the scan (robot frame), kept only when the scan adjustment measures
  /// them (optimization::ScanAdjustmentConfig::use_returns); empty otherwise.
  std::vector<Eigen::Vector2d> returns = {};
};

struct FrameSelectionConfig {
  double min_travel_m = 1.0;   ///< new frame after this much travel ...
  double min_turn_deg = 10.0;  ///< ... or this much turn since the last frame
  int min_points = 30;         ///< scans with fewer preprocessed points never become frames
};

/// Streaming decision: offer every scan in time order.
class FrameSelector {
 public:
  explicit FrameSelector(const FrameSelectionConfig& config) : config_(config) {}
  /// True when the scan at `odometry` with `points` preprocessed points starts a new frame.
  bool accept(const Pose2& odometry, std::size_t points);

 private:
  FrameSelectionConfig config_;
  bool has_last_ = false;
  Pose2 last_;
};

}  // namespace umbra::mapping
