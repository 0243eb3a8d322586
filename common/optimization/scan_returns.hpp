#pragma once
// Scan adjustment internals (scan_adjustment.hpp; not for use outside this stage): far
// returns (ScanAdjustmentConfig::use_returns) measured against the lines the cells make.
#include <Eigen/Core>
#include <vector>

#include "core/pose2.hpp"
#include "core/scan_points.hpp"
#include "optimization/scan_adjustment.hpp"
#include "optimization/scan_world.hpp"

namespace umbra::optimization::scan_detail {

/// A cell's line: centroid `mu`, unit normal `n`, its points' extent along perp(n) about mu.
struct Line {
  Eigen::Vector2d mu, n;
  double t0 = 0.0, t1 = 0.0;
};

/// Each cell's line at `world` (cells that hold no line are left out).
std::vector<Line> cell_lines(const std::vector<WorldScan>& world, const Cells& cells, const ScanAdjustmentConfig& c);

/// The mean extent of the lines along themselves (0 without lines).
double mean_line_length(const std::vector<Line>& lines);

struct ReturnAssociation {
  std::vector<ScanPoints> scans;  ///< per frame: the returns joined to a line, each with its line's normal (robot frame)
  Cells cells;                    ///< the lines' members among `scans` (lines with min_points_per_cell)
  long used = 0;                  ///< returns joined
};

/// Each return (`returns[k]`, robot frame; none or empty: scans[k]'s points) to the line
/// nearest in its own sigma, within return_gate_sigmas and within line_margin_m of the
/// line's ends, the frames placed by `poses`.
ReturnAssociation associate_returns(const std::vector<Line>& lines, const std::vector<const ScanPoints*>& scans,
                                    const std::vector<const std::vector<Eigen::Vector2d>*>& returns,
                                    const std::vector<Pose2>& poses, const ScanAdjustmentConfig& c);

}  // namespace umbra::optimization::scan_detail
