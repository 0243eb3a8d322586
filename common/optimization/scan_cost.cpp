// Scan adjustment: the scans' joint cost (scan_adjustment.hpp's scan_cost) and the whole
// cost of a round (scan_cost.hpp).
#include "optimization/scan_cost.hpp"

#include <Eigen/Cholesky>
#include <cmath>

#include "optimization/constraints.hpp"
#include "optimization/scan_cells.hpp"
#include "optimization/scan_line_terms.hpp"

namespace umbra::optimization {
namespace scan_detail {

double graph_cost(const PoseGraph& graph, const std::vector<Pose2>& poses) {
  double sum = 0.0;
  for (const auto& c : graph.relative) {
    const Eigen::Vector3d r = residual(c, poses[static_cast<std::size_t>(c.from)], poses[static_cast<std::size_t>(c.to)]);
    sum += r.dot(c.covariance.ldlt().solve(r));
  }
  for (const auto& c : graph.priors) {
    const Eigen::Vector3d r = residual(c, poses[static_cast<std::size_t>(c.node)]);
    sum += r.dot(c.covariance.ldlt().solve(r));
  }
  for (const auto& c : graph.positions) {
    const Eigen::Vector2d r = residual(c, poses[static_cast<std::size_t>(c.node)]);
    sum += r.dot(c.covariance.ldlt().solve(r));
  }
  return sum;
}

double total_cost(const PoseGraph& graph, const std::vector<const ScanPoints*>& scans, const std::vector<Pose2>& poses,
                  const ScanAdjustmentConfig& c, const Cells& cells_by) {
  const RoundCells cells = linearise_cells(place_scans(scans, poses, c), poses, c, cells_by, true);
  return cells.robust_cost + graph_cost(graph, poses);
}

}  // namespace scan_detail

ScanCost scan_cost(const std::vector<const ScanPoints*>& scans, const std::vector<Pose2>& poses,
                   const ScanAdjustmentConfig& config, const std::vector<Pose2>* cells_at) {
  using namespace scan_detail;
  const std::vector<WorldScan> world = place_scans(scans, poses, config);
  const RoundCells cells =
      linearise_cells(world, poses, config, make_cells(cells_at ? place_scans(scans, *cells_at, config) : world, config));
  ScanCost out;
  out.cells = static_cast<int>(cells.terms.size());
  out.points = cells.points;
  out.sq_sum_m2 = cells.sq_sum;
  out.robust_cost = cells.robust_cost;
  out.inlier_rms_m = cells.inliers > 0 ? std::sqrt(cells.inlier_sq_sum / static_cast<double>(cells.inliers)) : 0.0;
  return out;
}

}  // namespace umbra::optimization
