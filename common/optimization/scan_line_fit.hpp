#pragma once
// Scan adjustment internals (scan_adjustment.hpp; not for use outside this stage): a cell's
// line fitted to its points by principal axes, and the tests that say it is one line.
#include <Eigen/Core>
#include <vector>

#include "optimization/scan_adjustment.hpp"
#include "optimization/scan_world.hpp"

namespace umbra::optimization::scan_detail {

/// The fixed-size cells' straightness test (max_line_rms_m) applies; long lines and
/// returns are tested by their residuals in their own sigmas when the cells are made instead.
bool rms_test(const ScanAdjustmentConfig& c);

/// The cell's line (weights 1 / variance) by principal axes: `centroid` and unit `normal`
/// (turned to the points' normals); false when the cell holds no straight piece of wall
/// (max_line_rms_m when check_rms, a spot, or normals turned beyond max_normal_rms_deg).
bool fit_line(const std::vector<Eigen::Vector2d>& q, const std::vector<Eigen::Vector2d>& normals,
              const std::vector<double>& variance, const ScanAdjustmentConfig& c, Eigen::Vector2d* centroid,
              Eigen::Vector2d* normal, bool check_rms = true);

/// ScanAdjustmentConfig::variance_from_line: the points' variances along the fitted line's
/// normal `n` instead of their own (noisy) normals', and the line fitted again with them.
/// `used[i]` is the observation of q[i]. True (nothing done) when the option is off.
bool refit_by_line(const std::vector<WorldScan>& world, const std::vector<Observation>& used,
                   const std::vector<Eigen::Vector2d>& q, const std::vector<Eigen::Vector2d>& normals,
                   std::vector<double>* variance, const ScanAdjustmentConfig& c, Eigen::Vector2d* mu, Eigen::Vector2d* n,
                   bool check_rms);

/// The mean of the points' squared distances to the line (mu, n) in their own variances.
double mean_chi2(const std::vector<Eigen::Vector2d>& q, const std::vector<double>& variance, const Eigen::Vector2d& mu,
                 const Eigen::Vector2d& n);

/// Lack of fit: the line's points cut into `pieces` of equal length along it, a piece whose
/// mean distance to the line (weights 1 / variance) is more than `sigmas` of its own
/// standard error (plus floor_m) off the line says the points bend or step. With `trend`,
/// also a piece whose points trend across the line along it (their own slope, at the
/// piece's ends more than `sigmas` of its standard error plus floor_m): the line is tilted
/// through them.
bool lacks_fit(const CellPoints& p, const Eigen::Vector2d& mu, const Eigen::Vector2d& n, int pieces, double sigmas,
               double floor_m, bool trend);

}  // namespace umbra::optimization::scan_detail
