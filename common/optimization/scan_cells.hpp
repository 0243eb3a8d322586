#pragma once
// Scan adjustment internals (scan_adjustment.hpp; not for use outside this stage): the
// points go to cells, each cell a straight piece of wall (one line): fixed square cells
// per normal bin, or long lines (BALM's adaptive voxelisation, max_cell_size_m).
#include <Eigen/Core>
#include <vector>

#include "optimization/scan_adjustment.hpp"
#include "optimization/scan_world.hpp"

namespace umbra::optimization::scan_detail {

/// The cells the points make: fixed (cell_size_m) or adaptive (max_cell_size_m > cell_size_m).
Cells make_cells(const std::vector<WorldScan>& world, const ScanAdjustmentConfig& c);

/// A cell's line: the frames it keeps (ascending; max_frames_per_cell), their members, the
/// members' points and the line (mu, n) fitted to them.
struct CellLine {
  std::vector<int> frames;
  std::vector<Observation> used;
  CellPoints points;
  Eigen::Vector2d mu, n;
};

/// The line of the cell `obs` at `world`; false when it holds none (too few frames or
/// points, or not straight).
bool fit_cell(const std::vector<WorldScan>& world, const std::vector<Observation>& obs, const ScanAdjustmentConfig& c,
              CellLine* out);

/// The cells with their outliers taken out: the points farther than robust_scale sigma from
/// their cell's line at `world` (a cell that holds no line keeps none). Between two
/// re-associations the cost is then a plain least-squares one the damped steps descend
/// exactly (lines refitted by principal axes, weights 1 / variance).
Cells inliers_only(const std::vector<WorldScan>& world, const Cells& cells, const ScanAdjustmentConfig& c);

}  // namespace umbra::optimization::scan_detail
