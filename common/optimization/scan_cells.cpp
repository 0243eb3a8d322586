// Scan adjustment internals: fixed and adaptive cells (scan_cells.hpp).
#include "optimization/scan_cells.hpp"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <unordered_map>
#include <utility>

#include "optimization/scan_line_fit.hpp"

namespace umbra::optimization::scan_detail {
namespace {

// The normal's angle from the bins' first edge (offset_deg from the x axis), in [0, pi): a
// line's normal is a direction modulo pi.
double from_first_edge(const Eigen::Vector2d& n, double offset_deg) {
  const double angle = std::fmod(std::atan2(n.y(), n.x()) - offset_deg * M_PI / 180.0 + 2.0 * M_PI, M_PI);
  return angle < 0.0 ? angle + M_PI : angle;
}

std::uint64_t cell_key(const Eigen::Vector2d& q, const Eigen::Vector2d& n, const ScanAdjustmentConfig& c) {
  const auto ix = static_cast<std::int64_t>(std::floor(q.x() / c.cell_size_m));
  const auto iy = static_cast<std::int64_t>(std::floor(q.y() / c.cell_size_m));
  const double angle = from_first_edge(n, c.normal_bin_offset_deg);
  const int bins = std::max(1, c.normal_bins);
  const auto bin = static_cast<std::int64_t>(std::min(bins - 1, static_cast<int>(angle / M_PI * bins)));
  return (static_cast<std::uint64_t>(ix & 0x1FFFFFF) << 39) ^ (static_cast<std::uint64_t>(iy & 0x1FFFFFF) << 14) ^
         static_cast<std::uint64_t>(bin);
}

// Fixed cells: square cells of cell_size_m per normal bin.
Cells associate(const std::vector<WorldScan>& world, const ScanAdjustmentConfig& c) {
  std::unordered_map<std::uint64_t, int> index;
  Cells cells;
  for (std::size_t k = 0; k < world.size(); ++k)
    for (std::size_t i = 0; i < world[k].points.size(); ++i) {
      const auto [it, added] = index.emplace(cell_key(world[k].points[i], world[k].normals[i], c), static_cast<int>(cells.size()));
      if (added) cells.emplace_back();
      cells[static_cast<std::size_t>(it->second)].push_back({static_cast<int>(k), static_cast<int>(i)});
    }
  return cells;
}

// ---- Long lines: adaptive cells (ScanAdjustmentConfig::max_cell_size_m) ----

int distinct_frames(const std::vector<Observation>& obs) {
  int count = 0;
  for (std::size_t i = 0; i < obs.size(); ++i) count += (i == 0 || obs[i].frame != obs[i - 1].frame) ? 1 : 0;
  return count;
}

// Frame order (a function object, so that the sort inlines it).
struct ByFrame {
  bool operator()(const Observation& a, const Observation& b) const {
    return a.frame != b.frame ? a.frame < b.frame : a.point < b.point;
  }
};

// The indices of `key` (value, index) in the order of their values, cut where the value jumps
// by more than `gap`.
std::vector<std::vector<std::size_t>> cut_at_gaps(std::vector<std::pair<double, std::size_t>> key, double gap) {
  std::sort(key.begin(), key.end());
  std::vector<std::vector<std::size_t>> runs(1);
  for (std::size_t i = 0; i < key.size(); ++i) {
    if (i > 0 && key[i].first - key[i - 1].first > gap) runs.emplace_back();
    runs.back().push_back(key[i].second);
  }
  return runs;
}

// The points parted at gaps wider than offset_gap_m along their mean normal (the principal
// axis of the normals, a direction modulo pi), then each part at gaps wider than
// along_gap_m along the line (when above 0); each part in frame order.
Cells part_by_offset(const std::vector<WorldScan>& world, const std::vector<Observation>& obs, const ScanAdjustmentConfig& c) {
  const CellPoints p = gather(world, obs);
  Eigen::Matrix2d nn = Eigen::Matrix2d::Zero();
  for (const auto& m : p.normals) nn += m * m.transpose();
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> eig(nn);
  const Eigen::Vector2d axis = eig.eigenvectors().col(1), along(-axis.y(), axis.x());
  std::vector<std::pair<double, std::size_t>> offset(obs.size());
  for (std::size_t i = 0; i < obs.size(); ++i) offset[i] = {axis.dot(p.q[i]), i};
  Cells parts;
  for (const auto& run : cut_at_gaps(std::move(offset), c.offset_gap_m)) {
    std::vector<std::vector<std::size_t>> pieces{run};
    if (c.along_gap_m > 0.0) {
      std::vector<std::pair<double, std::size_t>> position(run.size());
      for (std::size_t i = 0; i < run.size(); ++i) position[i] = {along.dot(p.q[run[i]]), run[i]};
      pieces = cut_at_gaps(std::move(position), c.along_gap_m);
    }
    for (const auto& piece : pieces) {
      parts.emplace_back();
      for (const std::size_t i : piece) parts.back().push_back(obs[i]);
      std::sort(parts.back().begin(), parts.back().end(), ByFrame{});
    }
  }
  return parts;
}

// Enough points, from enough frames, for a line.
bool enough(const std::vector<Observation>& obs, const ScanAdjustmentConfig& c) {
  return static_cast<int>(obs.size()) >= c.min_points_per_cell && distinct_frames(obs) >= c.min_frames_per_cell;
}

// The part's points fit one line within their noise (split_rms_sigmas) and do not bend.
bool one_line(const std::vector<WorldScan>& world, const std::vector<Observation>& part, const ScanAdjustmentConfig& c,
              CellPoints* p) {
  Eigen::Vector2d mu, n;
  const bool line = fit_line(p->q, p->normals, p->variance, c, &mu, &n, false) &&
                    refit_by_line(world, part, p->q, p->normals, &p->variance, c, &mu, &n, false);
  return line && mean_chi2(p->q, p->variance, mu, n) <= c.split_rms_sigmas * c.split_rms_sigmas &&
         !lacks_fit(*p, mu, n, c.split_pieces, c.split_mean_sigmas, c.split_floor_m, c.split_trend);
}

// One cell (lower-left `corner`, side `size`) of one normal bin: each part of its points
// that fits one line within the noise is a line; the others are split into four.
void split_cell(const std::vector<WorldScan>& world, const std::vector<Observation>& obs, const Eigen::Vector2d& corner,
                double size, const ScanAdjustmentConfig& c, Cells* out) {
  if (!enough(obs, c)) return;
  for (auto& part : part_by_offset(world, obs, c)) {
    if (!enough(part, c)) continue;
    CellPoints p = gather(world, part);
    if (one_line(world, part, c, &p)) {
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

// The first edge of binning b: 0, normal_bin_offset_deg; 1, half a bin from it (staggered_bins).
double binning_offset_deg(const ScanAdjustmentConfig& c, int b) {
  return c.normal_bin_offset_deg + (b == 0 ? 0.0 : 90.0 / std::max(1, c.normal_bins));
}

// The root cells (max_cell_size_m, per normal bin), each split to lines. Point i of frame k
// is binned by the normal `bin_normal(k, i)` in binning `binning(k, i)` (binning_offset_deg).
template <class Normal, class Binning>
Cells split_roots(const std::vector<WorldScan>& world, const ScanAdjustmentConfig& c, Normal bin_normal, Binning binning) {
  ScanAdjustmentConfig root[2] = {c, c};
  for (int b = 0; b < 2; ++b) root[b].cell_size_m = c.max_cell_size_m, root[b].normal_bin_offset_deg = binning_offset_deg(c, b);
  std::unordered_map<std::uint64_t, int> index[2];
  Cells roots;
  std::vector<Eigen::Vector2d> corners;
  for (std::size_t k = 0; k < world.size(); ++k)
    for (std::size_t i = 0; i < world[k].points.size(); ++i) {
      const Eigen::Vector2d& q = world[k].points[i];
      const int b = binning(k, i);
      const auto [it, added] = index[b].emplace(cell_key(q, bin_normal(k, i), root[b]), static_cast<int>(roots.size()));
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

// Every point binned by its own normal in the first binning: the cells without staggered_bins.
Cells own_normal_cells(const std::vector<WorldScan>& world, const ScanAdjustmentConfig& c) {
  return split_roots(
      world, c, [&](std::size_t k, std::size_t i) { return world[k].normals[i]; }, [](std::size_t, std::size_t) { return 0; });
}

// The angle from `normal` to the nearest edge of binning b.
double from_nearest_edge(const Eigen::Vector2d& normal, const ScanAdjustmentConfig& c, int b) {
  const double width = M_PI / std::max(1, c.normal_bins);
  const double a = std::fmod(from_first_edge(normal, binning_offset_deg(c, b)), width);
  return std::min(a, width - a);
}

// Staggered bins: a wall whose normal lies near a bin's edge has its points split between two
// bins by their noisy normals, and each half, chosen by its own noise, tilts its own way. The
// lines of a first pass lend their normal to their points; each point is then binned by that
// normal (its own when on no line) in whichever of two binnings, half a bin apart, has its
// edges farther from it, so that all of a wall's points share one bin.
Cells staggered_cells(const std::vector<WorldScan>& world, const ScanAdjustmentConfig& c) {
  const Cells pass = own_normal_cells(world, c);
  std::vector<std::vector<Eigen::Vector2d>> normal(world.size());
  for (std::size_t k = 0; k < world.size(); ++k) normal[k] = world[k].normals;
  for (const auto& cell : pass) {
    CellPoints p = gather(world, cell);
    Eigen::Vector2d mu, n;
    if (!fit_line(p.q, p.normals, p.variance, c, &mu, &n, false)) continue;
    for (const auto& o : cell) normal[static_cast<std::size_t>(o.frame)][static_cast<std::size_t>(o.point)] = n;
  }
  return split_roots(
      world, c, [&](std::size_t k, std::size_t i) { return normal[k][i]; },
      [&](std::size_t k, std::size_t i) { return from_nearest_edge(normal[k][i], c, 0) >= from_nearest_edge(normal[k][i], c, 1) ? 0 : 1; });
}

Cells adaptive_cells(const std::vector<WorldScan>& world, const ScanAdjustmentConfig& c) {
  return c.staggered_bins ? staggered_cells(world, c) : own_normal_cells(world, c);
}

// The frames a cell keeps (ascending): all when few, else max_frames spread evenly over them.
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

// The members of `obs` whose frame is in `frames` (ascending), in their order.
std::vector<Observation> kept_members(const std::vector<Observation>& obs, const std::vector<int>& frames) {
  std::vector<Observation> used;
  for (const auto& o : obs)
    if (std::binary_search(frames.begin(), frames.end(), o.frame)) used.push_back(o);
  return used;
}

}  // namespace

Cells make_cells(const std::vector<WorldScan>& world, const ScanAdjustmentConfig& c) {
  return c.max_cell_size_m > c.cell_size_m ? adaptive_cells(world, c) : associate(world, c);
}

bool fit_cell(const std::vector<WorldScan>& world, const std::vector<Observation>& obs, const ScanAdjustmentConfig& c,
              CellLine* out) {
  out->frames = kept_frames(obs, c.max_frames_per_cell);
  if (static_cast<int>(out->frames.size()) < c.min_frames_per_cell) return false;
  out->used = kept_members(obs, out->frames);
  if (static_cast<int>(out->used.size()) < c.min_points_per_cell) return false;
  CellPoints& p = out->points;
  p = gather(world, out->used);
  return fit_line(p.q, p.normals, p.variance, c, &out->mu, &out->n, rms_test(c)) &&
         refit_by_line(world, out->used, p.q, p.normals, &p.variance, c, &out->mu, &out->n, rms_test(c));
}

Cells inliers_only(const std::vector<WorldScan>& world, const Cells& cells, const ScanAdjustmentConfig& c) {
  Cells out;
  for (const auto& obs : cells) {
    CellLine line;
    if (!fit_cell(world, obs, c, &line)) continue;
    std::vector<Observation> kept;
    for (std::size_t i = 0; i < line.used.size(); ++i)
      if (std::abs(line.n.dot(line.points.q[i] - line.mu)) <= c.robust_scale * std::sqrt(line.points.variance[i]))
        kept.push_back(line.used[i]);
    if (static_cast<int>(kept.size()) >= c.min_points_per_cell) out.push_back(std::move(kept));
  }
  return out;
}

}  // namespace umbra::optimization::scan_detail
