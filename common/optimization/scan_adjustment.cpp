// Scan adjustment (scan_adjustment.hpp): lines per cell, eliminated, poses solved with the
// pose graph by sparse Cholesky.
#include "optimization/scan_adjustment.hpp"

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <unordered_map>
#include <utility>

#include "optimization/block_matrix.hpp"
#include "optimization/constraints.hpp"
#include "optimization/normal_equations.hpp"
#include "optimization/sparse_solver.hpp"

namespace umbra::optimization {
namespace {

using Row23 = Eigen::Matrix<double, 2, 3>;

Eigen::Vector2d perp(const Eigen::Vector2d& v) { return {-v.y(), v.x()}; }

struct Observation {
  int frame = 0;
  int point = 0;
};

struct WorldScan {
  std::vector<Eigen::Vector2d> points, normals;
  std::vector<double> variance;  // of the point's distance to its line along its normal, m^2
  std::vector<Eigen::Vector2d> local;  // the points in the robot frame
  Pose2 pose;
};

// The point-noise variance along the normal (ScanAdjustmentConfig::point_range_noise_m).
double point_variance(const Eigen::Vector2d& p, const Eigen::Vector2d& n, const ScanAdjustmentConfig& c) {
  const double base = c.point_sigma_m * c.point_sigma_m;
  const double r = p.norm();
  if (!(r > 0.0) || (c.point_range_noise_m <= 0.0 && c.point_bearing_noise_deg <= 0.0)) return base;
  const double cos_inc = std::abs(n.dot(p) / r);
  const double sin2 = std::max(0.0, 1.0 - cos_inc * cos_inc);
  const double b = r * c.point_bearing_noise_deg * M_PI / 180.0;
  return base + c.point_range_noise_m * c.point_range_noise_m * cos_inc * cos_inc + b * b * sin2;
}

// One cell's line, linearised and ready to be eliminated: the line's two unknowns (its
// turn about the points' centroid, its shift along its normal) against the poses of the
// frames that saw it.
struct LineTerm {
  Eigen::Matrix2d a = Eigen::Matrix2d::Zero();  // line x line
  Eigen::Vector2d g_line = Eigen::Vector2d::Zero();
  std::vector<int> frames;                        // distinct, ascending
  std::vector<Row23> b;                           // line x pose, per frame
  std::vector<Eigen::Matrix3d> d;                 // pose x pose, per frame
  std::vector<Eigen::Vector3d> g_pose;            // per frame
};

struct RoundCells {
  std::vector<LineTerm> terms;
  long points = 0;
  double inlier_sq_sum = 0.0;
  long inliers = 0;
  double sq_sum = 0.0;
  double robust_cost = 0.0;
};

std::uint64_t cell_key(const Eigen::Vector2d& q, const Eigen::Vector2d& n, const ScanAdjustmentConfig& c) {
  const auto ix = static_cast<std::int64_t>(std::floor(q.x() / c.cell_size_m));
  const auto iy = static_cast<std::int64_t>(std::floor(q.y() / c.cell_size_m));
  double angle = std::fmod(std::atan2(n.y(), n.x()) - c.normal_bin_offset_deg * M_PI / 180.0 + 2.0 * M_PI, M_PI);
  if (angle < 0.0) angle += M_PI;  // a line's normal: direction modulo pi
  const int bins = std::max(1, c.normal_bins);
  const auto bin = static_cast<std::int64_t>(std::min(bins - 1, static_cast<int>(angle / M_PI * bins)));
  return (static_cast<std::uint64_t>(ix & 0x1FFFFFF) << 39) ^ (static_cast<std::uint64_t>(iy & 0x1FFFFFF) << 14) ^
         static_cast<std::uint64_t>(bin);
}

std::vector<WorldScan> place_scans(const std::vector<const ScanPoints*>& scans, const std::vector<Pose2>& poses,
                                   const ScanAdjustmentConfig& c) {
  std::vector<WorldScan> out(poses.size());
  for (std::size_t k = 0; k < poses.size() && k < scans.size(); ++k) {
    if (!scans[k]) continue;
    const ScanPoints& s = *scans[k];
    out[k].points.reserve(s.size()), out[k].normals.reserve(s.size());
    out[k].pose = poses[k];
    for (std::size_t i = 0; i < s.size(); ++i) {
      if (s.points[i].squaredNorm() > c.max_range_m * c.max_range_m) continue;
      out[k].points.push_back(poses[k].transform(s.points[i]));
      out[k].normals.push_back(poses[k].rotate(s.normals[i]));
      out[k].variance.push_back(point_variance(s.points[i], s.normals[i], c));
      out[k].local.push_back(s.points[i]);
    }
  }
  return out;
}

std::vector<std::vector<Observation>> associate(const std::vector<WorldScan>& world, const ScanAdjustmentConfig& c) {
  std::unordered_map<std::uint64_t, int> index;
  std::vector<std::vector<Observation>> cells;
  for (std::size_t k = 0; k < world.size(); ++k)
    for (std::size_t i = 0; i < world[k].points.size(); ++i) {
      const auto [it, added] = index.emplace(cell_key(world[k].points[i], world[k].normals[i], c), static_cast<int>(cells.size()));
      if (added) cells.emplace_back();
      cells[static_cast<std::size_t>(it->second)].push_back({static_cast<int>(k), static_cast<int>(i)});
    }
  return cells;
}

// The frames a cell keeps: all when few, else max_frames spread evenly over them.
std::vector<int> kept_frames(const std::vector<Observation>& obs, int max_frames) {
  std::vector<int> frames;
  for (const auto& o : obs)
    if (frames.empty() || frames.back() != o.frame) frames.push_back(o.frame);  // obs are in frame order
  if (max_frames <= 0 || static_cast<int>(frames.size()) <= max_frames) return frames;
  std::vector<int> kept;
  const double step = static_cast<double>(frames.size() - 1) / static_cast<double>(max_frames - 1);
  for (int m = 0; m < max_frames; ++m) kept.push_back(frames[static_cast<std::size_t>(std::lround(m * step))]);
  kept.erase(std::unique(kept.begin(), kept.end()), kept.end());
  return kept;
}

// The cell's line by principal axes; false when the cell holds no straight piece of wall.
// The fixed-size cells' straightness test (max_line_rms_m); long lines and returns are
// tested by their residuals in their own sigmas when the cells are made instead.
bool rms_test(const ScanAdjustmentConfig& c) { return !(c.max_cell_size_m > c.cell_size_m) && !c.use_returns; }

// The mean of the points' squared distances to the line (mu, n) in their own variances.
double mean_chi2(const std::vector<Eigen::Vector2d>& q, const std::vector<double>& variance, const Eigen::Vector2d& mu,
                 const Eigen::Vector2d& n) {
  double sum = 0.0;
  for (std::size_t i = 0; i < q.size(); ++i) sum += std::pow(n.dot(q[i] - mu), 2) / variance[i];
  return q.empty() ? 0.0 : sum / static_cast<double>(q.size());
}

bool fit_line(const std::vector<Eigen::Vector2d>& q, const std::vector<Eigen::Vector2d>& normals,
              const std::vector<double>& variance, const ScanAdjustmentConfig& c, Eigen::Vector2d* centroid,
              Eigen::Vector2d* normal, bool check_rms = true) {
  Eigen::Vector2d mean = Eigen::Vector2d::Zero(), nsum = Eigen::Vector2d::Zero();
  double wsum = 0.0;
  for (std::size_t i = 0; i < q.size(); ++i) mean += q[i] / variance[i], wsum += 1.0 / variance[i];
  mean /= wsum;
  Eigen::Matrix2d scatter = Eigen::Matrix2d::Zero();
  for (std::size_t i = 0; i < q.size(); ++i) scatter += (q[i] - mean) * (q[i] - mean).transpose() / variance[i];
  scatter /= wsum;
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> eig(scatter);
  if (eig.info() != Eigen::Success) return false;
  if (check_rms && std::sqrt(std::max(0.0, eig.eigenvalues()(0))) > c.max_line_rms_m) return false;
  if (std::sqrt(std::max(0.0, eig.eigenvalues()(1))) < 2.0 * c.point_sigma_m) return false;  // a spot, no line
  Eigen::Vector2d n = eig.eigenvectors().col(0);
  for (const auto& m : normals) nsum += m;
  if (n.dot(nsum) < 0.0) n = -n;
  double turn2 = 0.0;
  for (const auto& m : normals) {
    const double a = std::atan2(n.x() * m.y() - n.y() * m.x(), n.dot(m));
    turn2 += a * a;
  }
  if (std::sqrt(turn2 / static_cast<double>(normals.size())) > c.max_normal_rms_deg * M_PI / 180.0) return false;
  *centroid = mean, *normal = n;
  return true;
}

using Cells = std::vector<std::vector<Observation>>;

// ScanAdjustmentConfig::variance_from_line: the points' variances along the fitted line's
// normal `n` instead of their own (noisy) normals', and the line fitted again with them.
bool refit_by_line(const std::vector<WorldScan>& world, const std::vector<Observation>& used,
                   const std::vector<Eigen::Vector2d>& q, const std::vector<Eigen::Vector2d>& normals,
                   std::vector<double>* variance, const ScanAdjustmentConfig& c, Eigen::Vector2d* mu, Eigen::Vector2d* n,
                   bool check_rms) {
  if (!c.variance_from_line) return true;
  for (std::size_t i = 0; i < used.size(); ++i) {
    const WorldScan& ws = world[static_cast<std::size_t>(used[i].frame)];
    (*variance)[i] = point_variance(ws.local[static_cast<std::size_t>(used[i].point)], ws.pose.inverse().rotate(*n), c);
  }
  return fit_line(q, normals, *variance, c, mu, n, check_rms);
}

RoundCells linearise_cells(const std::vector<WorldScan>& world, const std::vector<Pose2>& poses,
                           const ScanAdjustmentConfig& c, const Cells& cells, bool plain = false) {
  RoundCells out;
  for (const auto& obs : cells) {
    const std::vector<int> frames = kept_frames(obs, c.max_frames_per_cell);
    if (static_cast<int>(frames.size()) < c.min_frames_per_cell) continue;
    std::vector<Observation> used;
    std::vector<Eigen::Vector2d> q, normals;
    std::vector<double> variance;
    for (const auto& o : obs)
      if (std::binary_search(frames.begin(), frames.end(), o.frame)) {
        const WorldScan& ws = world[static_cast<std::size_t>(o.frame)];
        used.push_back(o);
        q.push_back(ws.points[static_cast<std::size_t>(o.point)]);
        normals.push_back(ws.normals[static_cast<std::size_t>(o.point)]);
        variance.push_back(ws.variance[static_cast<std::size_t>(o.point)]);
      }
    if (static_cast<int>(used.size()) < c.min_points_per_cell) continue;
    Eigen::Vector2d mu, n;
    if (!fit_line(q, normals, variance, c, &mu, &n, rms_test(c)) ||
        !refit_by_line(world, used, q, normals, &variance, c, &mu, &n, rms_test(c)))
      continue;
    const Eigen::Vector2d t = perp(n);
    LineTerm term;
    term.frames = frames;
    term.b.assign(frames.size(), Row23::Zero());
    term.d.assign(frames.size(), Eigen::Matrix3d::Zero());
    term.g_pose.assign(frames.size(), Eigen::Vector3d::Zero());
    std::size_t slot = 0;
    for (std::size_t i = 0; i < used.size(); ++i) {
      while (term.frames[slot] != used[i].frame) ++slot;
      const Pose2& pose = poses[static_cast<std::size_t>(used[i].frame)];
      const Eigen::Vector2d rel = q[i] - mu;
      const double r = n.dot(rel);  // distance to the line
      const double u = r / std::sqrt(variance[i]);
      const double w = (plain ? 1.0 : 1.0 / (1.0 + (u / c.robust_scale) * (u / c.robust_scale))) / variance[i];  // Cauchy IRLS weight
      const Eigen::Vector3d j(n.x(), n.y(), n.dot(perp(q[i] - pose.translation())));  // d r / d pose
      const Eigen::Vector2d a(t.dot(rel), -1.0);                                       // d r / d line
      term.a += w * a * a.transpose();
      term.g_line += w * a * r;
      term.b[slot] += w * a * j.transpose();
      term.d[slot] += w * j * j.transpose();
      term.g_pose[slot] += w * j * r;
      ++out.points;
      out.sq_sum += r * r;
      out.robust_cost += plain ? u * u : c.robust_scale * c.robust_scale * std::log1p((u / c.robust_scale) * (u / c.robust_scale));
      if (std::abs(u) < c.robust_scale) out.inlier_sq_sum += r * r, ++out.inliers;
    }
    out.terms.push_back(std::move(term));
  }
  return out;
}

// The cells with their outliers taken out: the points farther than robust_scale sigma from
// their cell's line at `world` (a cell that holds no line keeps none). Between two
// re-associations the cost is then a plain least-squares one the damped steps descend
// exactly (lines refitted by principal axes, weights 1 / variance).
Cells inliers_only(const std::vector<WorldScan>& world, const Cells& cells, const ScanAdjustmentConfig& c) {
  Cells out;
  for (const auto& obs : cells) {
    const std::vector<int> frames = kept_frames(obs, c.max_frames_per_cell);
    if (static_cast<int>(frames.size()) < c.min_frames_per_cell) continue;
    std::vector<Observation> used;
    std::vector<Eigen::Vector2d> q, normals;
    std::vector<double> variance;
    for (const auto& o : obs)
      if (std::binary_search(frames.begin(), frames.end(), o.frame)) {
        const WorldScan& ws = world[static_cast<std::size_t>(o.frame)];
        used.push_back(o);
        q.push_back(ws.points[static_cast<std::size_t>(o.point)]);
        normals.push_back(ws.normals[static_cast<std::size_t>(o.point)]);
        variance.push_back(ws.variance[static_cast<std::size_t>(o.point)]);
      }
    Eigen::Vector2d mu, n;
    if (static_cast<int>(used.size()) < c.min_points_per_cell || !fit_line(q, normals, variance, c, &mu, &n, rms_test(c)) ||
        !refit_by_line(world, used, q, normals, &variance, c, &mu, &n, rms_test(c)))
      continue;
    std::vector<Observation> kept;
    for (std::size_t i = 0; i < used.size(); ++i)
      if (std::abs(n.dot(q[i] - mu)) <= c.robust_scale * std::sqrt(variance[i])) kept.push_back(used[i]);
    if (static_cast<int>(kept.size()) >= c.min_points_per_cell) out.push_back(std::move(kept));
  }
  return out;
}

// ---- Long lines: adaptive cells (ScanAdjustmentConfig::max_cell_size_m) ----

struct CellPoints {
  std::vector<Eigen::Vector2d> q, normals;
  std::vector<double> variance;
};

CellPoints gather(const std::vector<WorldScan>& world, const std::vector<Observation>& obs) {
  CellPoints p;
  for (const auto& o : obs) {
    const WorldScan& ws = world[static_cast<std::size_t>(o.frame)];
    p.q.push_back(ws.points[static_cast<std::size_t>(o.point)]);
    p.normals.push_back(ws.normals[static_cast<std::size_t>(o.point)]);
    p.variance.push_back(ws.variance[static_cast<std::size_t>(o.point)]);
  }
  return p;
}

int distinct_frames(const std::vector<Observation>& obs) {
  int count = 0;
  for (std::size_t i = 0; i < obs.size(); ++i) count += (i == 0 || obs[i].frame != obs[i - 1].frame) ? 1 : 0;
  return count;
}

bool by_frame(const Observation& a, const Observation& b) { return a.frame != b.frame ? a.frame < b.frame : a.point < b.point; }

// The points parted at gaps wider than offset_gap_m along their mean normal (the principal
// axis of the normals, a direction modulo pi); each part in frame order.
std::vector<std::vector<Observation>> part_by_offset(const std::vector<WorldScan>& world, const std::vector<Observation>& obs,
                                                     const ScanAdjustmentConfig& c) {
  const CellPoints p = gather(world, obs);
  Eigen::Matrix2d nn = Eigen::Matrix2d::Zero();
  for (const auto& m : p.normals) nn += m * m.transpose();
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> eig(nn);
  const Eigen::Vector2d axis = eig.eigenvectors().col(1);
  std::vector<std::pair<double, std::size_t>> offset(obs.size());
  for (std::size_t i = 0; i < obs.size(); ++i) offset[i] = {axis.dot(p.q[i]), i};
  std::sort(offset.begin(), offset.end());
  std::vector<std::vector<Observation>> parts(1);
  for (std::size_t i = 0; i < offset.size(); ++i) {
    if (i > 0 && offset[i].first - offset[i - 1].first > c.offset_gap_m) parts.emplace_back();
    parts.back().push_back(obs[offset[i].second]);
  }
  for (auto& part : parts) std::sort(part.begin(), part.end(), by_frame);
  return parts;
}

// Lack of fit: the line's points cut into `pieces` of equal length along it, a piece whose
// mean distance to the line (weights 1 / variance) is more than `sigmas` of its own
// standard error (plus floor_m) off the line says the points bend or step.
bool lacks_fit(const CellPoints& p, const Eigen::Vector2d& mu, const Eigen::Vector2d& n, int pieces, double sigmas,
               double floor_m) {
  if (pieces < 2) return false;
  const Eigen::Vector2d t = perp(n);
  double t0 = 1e300, t1 = -1e300;
  for (const auto& q : p.q) t0 = std::min(t0, t.dot(q - mu)), t1 = std::max(t1, t.dot(q - mu));
  if (!(t1 > t0)) return false;
  std::vector<double> sum(static_cast<std::size_t>(pieces), 0.0), weight(static_cast<std::size_t>(pieces), 0.0);
  for (std::size_t i = 0; i < p.q.size(); ++i) {
    const auto b = static_cast<std::size_t>(std::min(pieces - 1, static_cast<int>((t.dot(p.q[i] - mu) - t0) / (t1 - t0) * pieces)));
    sum[b] += n.dot(p.q[i] - mu) / p.variance[i], weight[b] += 1.0 / p.variance[i];
  }
  for (std::size_t b = 0; b < sum.size(); ++b)
    if (weight[b] > 0.0 && std::abs(sum[b] / weight[b]) > sigmas / std::sqrt(weight[b]) + floor_m) return true;
  return false;
}

// One cell (lower-left `corner`, side `size`) of one normal bin: each part of its points
// that fits one line within the noise is a line; the others are split into four.
void split_cell(const std::vector<WorldScan>& world, const std::vector<Observation>& obs, const Eigen::Vector2d& corner,
                double size, const ScanAdjustmentConfig& c, Cells* out) {
  if (static_cast<int>(obs.size()) < c.min_points_per_cell || distinct_frames(obs) < c.min_frames_per_cell) return;
  for (auto& part : part_by_offset(world, obs, c)) {
    if (static_cast<int>(part.size()) < c.min_points_per_cell || distinct_frames(part) < c.min_frames_per_cell) continue;
    CellPoints p = gather(world, part);
    Eigen::Vector2d mu, n;
    const bool line = fit_line(p.q, p.normals, p.variance, c, &mu, &n, false) &&
                      refit_by_line(world, part, p.q, p.normals, &p.variance, c, &mu, &n, false);
    if (line && mean_chi2(p.q, p.variance, mu, n) <= c.split_rms_sigmas * c.split_rms_sigmas &&
        !lacks_fit(p, mu, n, c.split_pieces, c.split_mean_sigmas, c.split_floor_m)) {
      out->push_back(std::move(part));
      continue;
    }
    const double half = 0.5 * size;
    if (half < c.cell_size_m * (1.0 - 1e-9)) continue;  // the smallest cell, and still no line
    std::vector<Observation> quarter[4];
    for (std::size_t i = 0; i < part.size(); ++i) {
      const int ix = p.q[i].x() - corner.x() >= half ? 1 : 0, iy = p.q[i].y() - corner.y() >= half ? 1 : 0;
      quarter[2 * iy + ix].push_back(part[i]);
    }
    for (int k = 0; k < 4; ++k)
      split_cell(world, quarter[k], corner + half * Eigen::Vector2d(k % 2, k / 2), half, c, out);
  }
}

Cells adaptive_cells(const std::vector<WorldScan>& world, const ScanAdjustmentConfig& c) {
  ScanAdjustmentConfig root = c;
  root.cell_size_m = c.max_cell_size_m;
  std::unordered_map<std::uint64_t, int> index;
  Cells roots;
  std::vector<Eigen::Vector2d> corners;
  for (std::size_t k = 0; k < world.size(); ++k)
    for (std::size_t i = 0; i < world[k].points.size(); ++i) {
      const Eigen::Vector2d& q = world[k].points[i];
      const auto [it, added] = index.emplace(cell_key(q, world[k].normals[i], root), static_cast<int>(roots.size()));
      if (added) {
        roots.emplace_back();
        corners.emplace_back(std::floor(q.x() / c.max_cell_size_m) * c.max_cell_size_m,
                             std::floor(q.y() / c.max_cell_size_m) * c.max_cell_size_m);
      }
      roots[static_cast<std::size_t>(it->second)].push_back({static_cast<int>(k), static_cast<int>(i)});
    }
  Cells out;
  for (std::size_t r = 0; r < roots.size(); ++r) split_cell(world, roots[r], corners[r], c.max_cell_size_m, c, &out);
  return out;
}

// The cells the points make: fixed or adaptive.
Cells make_cells(const std::vector<WorldScan>& world, const ScanAdjustmentConfig& c) {
  return c.max_cell_size_m > c.cell_size_m ? adaptive_cells(world, c) : associate(world, c);
}

// ---- Far returns (ScanAdjustmentConfig::use_returns) ----

struct Line {
  Eigen::Vector2d mu, n;
  double t0 = 0.0, t1 = 0.0;  // extent along perp(n) about mu
};

std::vector<Line> cell_lines(const std::vector<WorldScan>& world, const Cells& cells, const ScanAdjustmentConfig& c) {
  std::vector<Line> lines;
  for (const auto& obs : cells) {
    CellPoints p = gather(world, obs);
    Line l;
    if (!fit_line(p.q, p.normals, p.variance, c, &l.mu, &l.n, false) ||
        !refit_by_line(world, obs, p.q, p.normals, &p.variance, c, &l.mu, &l.n, false))
      continue;
    l.t0 = 1e300, l.t1 = -1e300;
    for (const auto& q : p.q) l.t0 = std::min(l.t0, perp(l.n).dot(q - l.mu)), l.t1 = std::max(l.t1, perp(l.n).dot(q - l.mu));
    lines.push_back(l);
  }
  return lines;
}

struct ReturnAssociation {
  std::vector<ScanPoints> scans;  // per frame: the returns joined to a line, each with its line's normal (robot frame)
  Cells cells;
  long used = 0;
};

std::uint64_t grid_key(const Eigen::Vector2d& q, double size) {
  const auto ix = static_cast<std::int64_t>(std::floor(q.x() / size)), iy = static_cast<std::int64_t>(std::floor(q.y() / size));
  return (static_cast<std::uint64_t>(ix & 0xFFFFFFFF) << 32) | static_cast<std::uint64_t>(iy & 0xFFFFFFFF);
}

// Each return to the line nearest in its own sigma, within return_gate_sigmas and within
// line_margin_m of the line's ends.
ReturnAssociation associate_returns(const std::vector<Line>& lines, const std::vector<const ScanPoints*>& scans,
                                    const std::vector<const std::vector<Eigen::Vector2d>*>& returns,
                                    const std::vector<Pose2>& poses, const ScanAdjustmentConfig& c) {
  constexpr double kGrid = 2.0;  // m; a return looks at the lines through its cell and the 8 around it
  std::unordered_map<std::uint64_t, std::vector<int>> grid;
  for (std::size_t l = 0; l < lines.size(); ++l) {
    const Line& line = lines[l];
    for (double t = line.t0 - c.line_margin_m; t <= line.t1 + c.line_margin_m + 0.25 * kGrid; t += 0.25 * kGrid) {
      auto& ids = grid[grid_key(line.mu + std::min(t, line.t1 + c.line_margin_m) * perp(line.n), kGrid)];
      if (ids.empty() || ids.back() != static_cast<int>(l)) ids.push_back(static_cast<int>(l));
    }
  }
  ReturnAssociation out;
  out.scans.resize(poses.size());
  std::vector<std::vector<Observation>> members(lines.size());
  std::vector<int> candidates;
  for (std::size_t k = 0; k < poses.size() && k < scans.size(); ++k) {
    const std::vector<Eigen::Vector2d>* own = k < returns.size() ? returns[k] : nullptr;
    const std::vector<Eigen::Vector2d>* pts = own && !own->empty() ? own : (scans[k] ? &scans[k]->points : nullptr);
    if (!pts) continue;
    for (const auto& p : *pts) {
      if (p.squaredNorm() > c.max_range_m * c.max_range_m) continue;
      const Eigen::Vector2d q = poses[k].transform(p);
      candidates.clear();
      for (int dx = -1; dx <= 1; ++dx)
        for (int dy = -1; dy <= 1; ++dy) {
          const auto it = grid.find(grid_key(q + kGrid * Eigen::Vector2d(dx, dy), kGrid));
          if (it != grid.end()) candidates.insert(candidates.end(), it->second.begin(), it->second.end());
        }
      int best = -1;
      double best_u2 = c.return_gate_sigmas * c.return_gate_sigmas, best_var = 0.0;
      for (int l : candidates) {
        const Line& line = lines[static_cast<std::size_t>(l)];
        const double t = perp(line.n).dot(q - line.mu);
        if (t < line.t0 - c.line_margin_m || t > line.t1 + c.line_margin_m) continue;
        const double var = point_variance(p, poses[k].inverse().rotate(line.n), c);
        const double u2 = std::pow(line.n.dot(q - line.mu), 2) / var;
        if (u2 < best_u2) best = l, best_u2 = u2, best_var = var;
      }
      if (best < 0 || !(best_var > 0.0)) continue;
      ScanPoints& s = out.scans[k];
      members[static_cast<std::size_t>(best)].push_back({static_cast<int>(k), static_cast<int>(s.size())});
      s.points.push_back(p);
      s.normals.push_back(poses[k].inverse().rotate(lines[static_cast<std::size_t>(best)].n));
      ++out.used;
    }
  }
  for (auto& m : members)
    if (static_cast<int>(m.size()) >= c.min_points_per_cell) out.cells.push_back(std::move(m));
  return out;
}

// The graph's constraints and the eliminated lines in one system H dx = rhs.
class ReducedSystem {
 public:
  ReducedSystem(const PoseGraph& graph, const RoundCells& cells, const std::vector<int>& block_of_node, int blocks)
      : graph_(graph), block_(block_of_node), matrix_(blocks, pattern(graph, cells, block_of_node)),
        rhs_(Eigen::VectorXd::Zero(3 * blocks)), diagonal_(Eigen::VectorXd::Zero(3 * blocks)) {}

  void add_graph(const std::vector<Pose2>& poses) {
    for (const auto& c : graph_.relative) {
      const RelativeLinearization lin = linearize(c, poses[static_cast<std::size_t>(c.from)], poses[static_cast<std::size_t>(c.to)]);
      const Eigen::LLT<Eigen::Matrix3d> llt(c.covariance);
      const Eigen::Matrix3d jf = llt.matrixL().solve(lin.jacobian_from), jt = llt.matrixL().solve(lin.jacobian_to);
      const Eigen::Vector3d e = llt.matrixL().solve(lin.residual);
      add_pair(c.from, c.to, jf.transpose() * jf, jt.transpose() * jt, jf.transpose() * jt, jf.transpose() * e,
               jt.transpose() * e);
    }
    for (const auto& c : graph_.priors) {
      const PriorLinearization lin = linearize(c, poses[static_cast<std::size_t>(c.node)]);
      const Eigen::LLT<Eigen::Matrix3d> llt(c.covariance);
      const Eigen::Matrix3d jw = llt.matrixL().solve(lin.jacobian);
      add_unary(c.node, jw.transpose() * jw, jw.transpose() * llt.matrixL().solve(lin.residual));
    }
    for (const auto& c : graph_.positions) {
      const PositionLinearization lin = linearize(c, poses[static_cast<std::size_t>(c.node)]);
      const Eigen::LLT<Eigen::Matrix2d> llt(c.covariance);
      const Eigen::Matrix<double, 2, 3> jw = llt.matrixL().solve(lin.jacobian);
      add_unary(c.node, jw.transpose() * jw, jw.transpose() * llt.matrixL().solve(lin.residual));
    }
  }

  // Each line eliminated: H_kl -= B_k^T A^-1 B_l, rhs_k -= g_k - B_k^T A^-1 g_line.
  bool add_cells(const RoundCells& cells) {
    for (const auto& term : cells.terms) {
      const Eigen::LDLT<Eigen::Matrix2d> a(term.a);
      if (a.info() != Eigen::Success || !(a.vectorD().minCoeff() > 1e-12 * a.vectorD().maxCoeff())) continue;
      std::vector<Row23> ab(term.frames.size());  // A^-1 B_k
      for (std::size_t k = 0; k < term.frames.size(); ++k) ab[k] = a.solve(term.b[k]);
      const Eigen::Vector2d ag = a.solve(term.g_line);
      for (std::size_t k = 0; k < term.frames.size(); ++k) {
        const int bk = block(term.frames[k]);
        if (bk < 0) continue;
        add_diagonal(bk, term.d[k] - term.b[k].transpose() * ab[k]);
        rhs_.segment<3>(3 * bk) -= term.g_pose[k] - term.b[k].transpose() * ag;
        for (std::size_t l = k + 1; l < term.frames.size(); ++l) {
          const int bl = block(term.frames[l]);
          if (bl < 0) continue;
          const int slot = matrix_.find_slot(bk, bl);
          if (slot < 0) return false;
          matrix_.add_off_diagonal(slot, bk, -term.b[k].transpose() * ab[l]);
        }
      }
    }
    return true;
  }

  const SymmetricBlockMatrix& matrix() const { return matrix_; }
  const Eigen::VectorXd& rhs() const { return rhs_; }
  /// The matrix with Levenberg-Marquardt damping: lambda times its own diagonal added.
  SymmetricBlockMatrix damped(double lambda) const {
    SymmetricBlockMatrix m = matrix_;
    for (int b = 0; b < m.num_blocks(); ++b)
      m.add_diagonal(b, Eigen::Matrix3d(lambda * diagonal_.segment<3>(3 * b).asDiagonal()));
    return m;
  }

 private:
  void add_diagonal(int b, const Eigen::Matrix3d& h) {
    matrix_.add_diagonal(b, h);
    diagonal_.segment<3>(3 * b) += h.diagonal();
  }
  static std::vector<std::pair<int, int>> pattern(const PoseGraph& graph, const RoundCells& cells,
                                                  const std::vector<int>& block_of_node) {
    const auto block = [&](int node) { return block_of_node[static_cast<std::size_t>(node)]; };
    std::vector<std::pair<int, int>> pairs;
    for (const auto& c : graph.relative)
      if (block(c.from) >= 0 && block(c.to) >= 0) pairs.emplace_back(block(c.from), block(c.to));
    for (const auto& term : cells.terms)
      for (std::size_t k = 0; k < term.frames.size(); ++k)
        for (std::size_t l = k + 1; l < term.frames.size(); ++l)
          if (block(term.frames[k]) >= 0 && block(term.frames[l]) >= 0)
            pairs.emplace_back(block(term.frames[k]), block(term.frames[l]));
    std::sort(pairs.begin(), pairs.end());
    pairs.erase(std::unique(pairs.begin(), pairs.end()), pairs.end());
    return pairs;
  }
  int block(int node) const { return block_[static_cast<std::size_t>(node)]; }
  void add_unary(int node, const Eigen::Matrix3d& h, const Eigen::Vector3d& g) {
    const int b = block(node);
    if (b < 0) return;
    add_diagonal(b, h);
    rhs_.segment<3>(3 * b) -= g;
  }
  void add_pair(int from, int to, const Eigen::Matrix3d& hff, const Eigen::Matrix3d& htt, const Eigen::Matrix3d& hft,
                const Eigen::Vector3d& gf, const Eigen::Vector3d& gt) {
    add_unary(from, hff, gf);
    add_unary(to, htt, gt);
    const int bf = block(from), bt = block(to);
    if (bf < 0 || bt < 0) return;
    matrix_.add_off_diagonal(matrix_.find_slot(bf, bt), bf, hft);
  }

  const PoseGraph& graph_;
  const std::vector<int>& block_;
  SymmetricBlockMatrix matrix_;
  Eigen::VectorXd rhs_;
  Eigen::VectorXd diagonal_;
};

// The graph's cost at `poses`: sum of squared Mahalanobis distances.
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

// The whole cost in chi-square units, the points going to the cells that `cells_by` makes.
double total_cost(const PoseGraph& graph, const std::vector<const ScanPoints*>& scans, const std::vector<Pose2>& poses,
                  const ScanAdjustmentConfig& c, const Cells& cells_by) {
  const RoundCells cells = linearise_cells(place_scans(scans, poses, c), poses, c, cells_by, true);
  return cells.robust_cost + graph_cost(graph, poses);
}

}  // namespace

ScanCost scan_cost(const std::vector<const ScanPoints*>& scans, const std::vector<Pose2>& poses,
                   const ScanAdjustmentConfig& config, const std::vector<Pose2>* cells_at) {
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

ScanAdjustmentResult adjust_scans(const PoseGraph& graph, const std::vector<const ScanPoints*>& scans,
                                  const std::vector<bool>& fixed, const ScanAdjustmentConfig& config,
                                  const OptimizerConfig& solver,
                                  const std::vector<const std::vector<Eigen::Vector2d>*>& returns) {
  ScanAdjustmentResult result;
  result.poses = graph.initial_poses;
  const std::string bad = validate(graph);
  if (!bad.empty()) return result.message = "bad graph: " + bad, result;
  const int n = graph.num_nodes();
  std::vector<bool> held(static_cast<std::size_t>(n), false);
  for (std::size_t k = 0; k < fixed.size() && k < held.size(); ++k) held[k] = fixed[k];
  if (!graph.has_absolute_constraints() && std::none_of(held.begin(), held.end(), [](bool b) { return b; }) && n > 0)
    held[0] = true;
  int blocks = 0;
  const std::vector<int> block_of_node = number_free_nodes(held, &blocks);
  if (blocks == 0) return result.ok = true, result.converged = true, result;
  SolverOptions options;
  options.method = solver.cholesky;
  options.ordering = solver.ordering;
  double lambda = 1e-4;
  Cells association;
  // The points the residuals measure: the preprocessed ones, or (use_returns) the returns
  // joined to the lines the preprocessed points make.
  std::vector<const ScanPoints*> measured = scans;
  std::vector<ScanPoints> joined;
  for (int round = 1; round <= config.max_rounds; ++round) {
    // The points go to cells afresh every reassociate_rounds rounds; between, the same
    // cells (a smooth cost the damped steps can descend).
    if ((round - 1) % std::max(1, config.reassociate_rounds) == 0) {
      const std::vector<WorldScan> at = place_scans(scans, result.poses, config);
      association = inliers_only(at, make_cells(at, config), config);
      const std::vector<Line> lines = cell_lines(at, association, config);
      double length = 0.0;
      for (const auto& l : lines) length += l.t1 - l.t0;
      result.mean_line_length_m = lines.empty() ? 0.0 : length / static_cast<double>(lines.size());
      if (config.use_returns) {
        ReturnAssociation ra = associate_returns(lines, scans, returns, result.poses, config);
        joined = std::move(ra.scans);
        measured.assign(joined.size(), nullptr);
        for (std::size_t k = 0; k < joined.size(); ++k) measured[k] = &joined[k];
        association = inliers_only(place_scans(measured, result.poses, config), ra.cells, config);
        result.returns_used = ra.used;
      }
    }
    const std::vector<WorldScan> world = place_scans(measured, result.poses, config);
    const RoundCells cells = linearise_cells(world, result.poses, config, association, true);
    const double rms = cells.inliers > 0 ? std::sqrt(cells.inlier_sq_sum / static_cast<double>(cells.inliers)) : 0.0;
    if (round == 1) result.rms_first_m = rms;
    result.rms_last_m = rms, result.cells = static_cast<int>(cells.terms.size()), result.points = cells.points;
    ReducedSystem system(graph, cells, block_of_node, blocks);
    system.add_graph(result.poses);
    if (!system.add_cells(cells)) return result.message = "internal: a line's frame pair is not in the pattern", result;
    const double cost = total_cost(graph, measured, result.poses, config, association);
    // Levenberg-Marquardt: a step is taken only when it lowers the cost (same cells).
    bool stepped = false;
    double step_t = 0.0, step_h = 0.0;
    for (int attempt = 0; attempt < 8 && !stepped; ++attempt, lambda *= 10.0) {
      const SymmetricBlockMatrix m = system.damped(lambda);
      SparseCholesky cholesky(options);
      FactorReport f = cholesky.analyze(m);
      if (f.ok()) f = cholesky.factorize(m);
      Eigen::VectorXd dx;
      if (f.ok()) f = cholesky.solve(system.rhs(), &dx);
      if (!f.ok()) continue;  // more damping
      std::vector<Pose2> next = result.poses;
      step_t = 0.0, step_h = 0.0;
      for (int k = 0; k < n; ++k) {
        const int b = block_of_node[static_cast<std::size_t>(k)];
        if (b < 0) continue;
        const Eigen::Vector3d d = dx.segment<3>(3 * b);
        step_t = std::max(step_t, std::hypot(d.x(), d.y())), step_h = std::max(step_h, std::abs(d.z()));
        next[static_cast<std::size_t>(k)] = apply_update(next[static_cast<std::size_t>(k)], d);
      }
      if (total_cost(graph, measured, next, config, association) < cost) result.poses = std::move(next), stepped = true;
    }
    lambda = std::max(1e-8, lambda / 30.0);  // the last attempt multiplied it once more
    result.rounds = round, result.max_step_m = stepped ? step_t : 0.0;
    const bool small = !stepped || (step_t < config.convergence_translation_m && step_h < config.convergence_heading_rad);
    if (small && round % std::max(1, config.reassociate_rounds) == 0) {  // converged on fresh cells
      result.converged = true;
      break;
    }
    if (small) round = (round / std::max(1, config.reassociate_rounds) + 1) * std::max(1, config.reassociate_rounds);
  }
  result.ok = true;
  return result;
}

}  // namespace umbra::optimization
