#pragma once
// The evaluate tool's model: ground truth and estimates loaded into the east/north
// frame of the origin, associated and scored. Formatting lives in report.hpp.
#include <string>
#include <vector>

#include "core/geodetic.hpp"
#include "core/timed_pose.hpp"
#include "eval/association.hpp"
#include "eval/metrics.hpp"

namespace umbra::evaluate {

struct GroundTruth {
  std::string path, origin_path;
  GeodeticPoint origin;
  Trajectory poses;  ///< east/north of the origin, as read
  double start_s = 0.0, end_s = 0.0;
};

enum class PositionSource {
  kGeodetic,  ///< latitude/longitude converted to east/north of the origin
  kLocalXY,   ///< x, y taken as east/north of the origin (no latitude/longitude in the file)
};

struct Estimate {
  std::string label, path;
  PositionSource source = PositionSource::kLocalXY;
  std::size_t rows = 0;                   ///< poses in the file
  std::size_t rows_without_geodetic = 0;  ///< dropped: the file has lat/lon, these rows do not
  Trajectory poses;                       ///< east/north of the origin
  /// Rows whose `status` column reads `initializing` (a localizer that has a position but
  /// has not found its heading yet): their heading is NaN, scored for position only.
  std::size_t rows_without_heading = 0;
};

struct EstimateScore {
  Estimate estimate;
  eval::AssociationResult association;
  eval::TrajectoryScores scores;
};

struct Evaluation {
  GroundTruth ground_truth;
  eval::AssociationConfig association;
  std::vector<EstimateScore> results;
};

/// Reads GT (TUM) and the origin file. Throws InputError kinds (file, line, field).
GroundTruth load_ground_truth(const std::string& gt_path, const std::string& origin_path);
/// Reads a pose CSV or TUM and brings it into the origin's east/north frame.
Estimate load_estimate(const std::string& label, const std::string& path, const GeodeticPoint& origin);
/// Associates and scores; throws InputError naming the estimate when nothing associates.
EstimateScore score_estimate(const GroundTruth& gt, Estimate estimate, const eval::AssociationConfig& config);

}  // namespace umbra::evaluate
