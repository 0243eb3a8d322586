#include "evaluation.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <tuple>

#include "geo/local_frame.hpp"
#include "io/error.hpp"
#include "io/pose_file.hpp"

namespace umbra::evaluate {
namespace {

// The column `status`, -1 without one.
int status_column(const io::PoseTable& table) {
  const auto& c = table.extra_columns;
  const auto it = std::find(c.begin(), c.end(), "status");
  return it == c.end() ? -1 : static_cast<int>(it - c.begin());
}

// A localizer's row written before it found its heading (status `initializing`) has a
// position but no heading.
bool without_heading(const io::PoseRow& row, int status) {
  return status >= 0 && static_cast<std::size_t>(status) < row.extra.size() &&
         row.extra[static_cast<std::size_t>(status)] == "initializing";
}

bool has_geodetic(const io::PoseRow& row) {
  return std::isfinite(row.latitude_deg) && std::isfinite(row.longitude_deg);
}

std::string seconds(double t) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.3f", t);
  return buf;
}

std::pair<double, double> time_span(const Trajectory& t) {
  double lo = HUGE_VAL, hi = -HUGE_VAL;
  for (const auto& p : t) lo = std::min(lo, p.timestamp_s), hi = std::max(hi, p.timestamp_s);
  return {lo, hi};
}

}  // namespace

GroundTruth load_ground_truth(const std::string& gt_path, const std::string& origin_path) {
  GroundTruth gt;
  gt.path = gt_path, gt.origin_path = origin_path;
  gt.origin = io::read_origin(origin_path);
  gt.poses = io::read_tum(gt_path);
  if (gt.poses.empty()) throw InputError(gt_path, 0, "", "no poses in the ground truth");
  std::tie(gt.start_s, gt.end_s) = time_span(gt.poses);
  return gt;
}

Estimate load_estimate(const std::string& label, const std::string& path, const GeodeticPoint& origin) {
  const io::PoseTable table = io::read_poses(path);
  Estimate e;
  e.label = label, e.path = path, e.rows = table.rows.size();
  if (table.rows.empty()) throw InputError(path, 0, "", "no poses");
  const bool geodetic = std::any_of(table.rows.begin(), table.rows.end(), has_geodetic);
  e.source = geodetic ? PositionSource::kGeodetic : PositionSource::kLocalXY;
  const geo::LocalFrame frame(origin);
  const int status = status_column(table);
  for (const io::PoseRow& row : table.rows) {
    if (geodetic && !has_geodetic(row)) {
      ++e.rows_without_geodetic;
      continue;
    }
    const bool no_heading = without_heading(row, status);
    e.rows_without_heading += no_heading ? 1 : 0;
    const double heading = no_heading ? std::numeric_limits<double>::quiet_NaN() : row.pose.heading;
    if (!geodetic) {
      e.poses.push_back({row.timestamp_s, Pose2(row.pose.x, row.pose.y, heading)});
      continue;
    }
    // The row's altitude is unknown; the origin's is used (its effect on east/north is negligible).
    const Eigen::Vector3d enu = frame.to_enu({row.latitude_deg, row.longitude_deg, origin.altitude_m});
    e.poses.push_back({row.timestamp_s, Pose2(enu.x(), enu.y(), heading)});
  }
  return e;
}

EstimateScore score_estimate(const GroundTruth& gt, Estimate estimate, const eval::AssociationConfig& config) {
  EstimateScore s;
  s.association = eval::associate(gt.poses, estimate.poses, config);
  if (s.association.matched() == 0) {
    const auto [lo, hi] = time_span(estimate.poses);
    const std::string spans = "poses span " + seconds(lo) + " .. " + seconds(hi) + " s, ground truth " +
                              seconds(gt.start_s) + " .. " + seconds(gt.end_s) + " s";
    if (s.association.skipped_in_gap == 0)
      throw InputError(estimate.path, 0, "", "no overlap in time with the ground truth (" + spans + ")");
    throw InputError(estimate.path, 0, "",
                     "no pose associates with the ground truth: " + std::to_string(s.association.skipped_in_gap) +
                         " fall in gaps longer than --max-gap (" + spans + ")");
  }
  s.scores = eval::score_trajectory(s.association.pairs);
  s.estimate = std::move(estimate);
  return s;
}

}  // namespace umbra::evaluate
