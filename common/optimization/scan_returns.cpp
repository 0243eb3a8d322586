// Scan adjustment internals: far returns joined to the cells' lines (scan_returns.hpp).
#include "optimization/scan_returns.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <unordered_map>
#include <utility>

#include "optimization/scan_line_fit.hpp"

namespace umbra::optimization::scan_detail {
namespace {

constexpr double kGrid = 2.0;  // m; a return looks at the lines through its cell and the 8 around it

std::uint64_t grid_key(const Eigen::Vector2d& q, double size) {
  const auto ix = static_cast<std::int64_t>(std::floor(q.x() / size)), iy = static_cast<std::int64_t>(std::floor(q.y() / size));
  return (static_cast<std::uint64_t>(ix & 0xFFFFFFFF) << 32) | static_cast<std::uint64_t>(iy & 0xFFFFFFFF);
}

using LineGrid = std::unordered_map<std::uint64_t, std::vector<int>>;

// The grid cells (kGrid) each line passes through, its margins included.
LineGrid grid_lines(const std::vector<Line>& lines, const ScanAdjustmentConfig& c) {
  LineGrid grid;
  for (std::size_t l = 0; l < lines.size(); ++l) {
    const Line& line = lines[l];
    for (double t = line.t0 - c.line_margin_m; t <= line.t1 + c.line_margin_m + 0.25 * kGrid; t += 0.25 * kGrid) {
      auto& ids = grid[grid_key(line.mu + std::min(t, line.t1 + c.line_margin_m) * perp(line.n), kGrid)];
      if (ids.empty() || ids.back() != static_cast<int>(l)) ids.push_back(static_cast<int>(l));
    }
  }
  return grid;
}

// The lines through the grid cell of `q` and the 8 around it (a line may come twice).
void candidates_near(const LineGrid& grid, const Eigen::Vector2d& q, std::vector<int>* candidates) {
  candidates->clear();
  for (int dx = -1; dx <= 1; ++dx)
    for (int dy = -1; dy <= 1; ++dy) {
      const auto it = grid.find(grid_key(q + kGrid * Eigen::Vector2d(dx, dy), kGrid));
      if (it != grid.end()) candidates->insert(candidates->end(), it->second.begin(), it->second.end());
    }
}

// The candidate nearest to return `p` (robot frame; `q` in the map frame) in its own sigma,
// within the gate and the lines' margins; -1 for none.
int nearest_line(const std::vector<Line>& lines, const std::vector<int>& candidates, const Eigen::Vector2d& p,
                 const Eigen::Vector2d& q, const Pose2& pose, const ScanAdjustmentConfig& c) {
  int best = -1;
  double best_u2 = c.return_gate_sigmas * c.return_gate_sigmas, best_var = 0.0;
  for (int l : candidates) {
    const Line& line = lines[static_cast<std::size_t>(l)];
    const double t = perp(line.n).dot(q - line.mu);
    if (t < line.t0 - c.line_margin_m || t > line.t1 + c.line_margin_m) continue;
    const double var = point_variance(p, pose.inverse().rotate(line.n), c);
    const double u2 = std::pow(line.n.dot(q - line.mu), 2) / var;
    if (u2 < best_u2) best = l, best_u2 = u2, best_var = var;
  }
  return best < 0 || !(best_var > 0.0) ? -1 : best;
}

}  // namespace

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

double mean_line_length(const std::vector<Line>& lines) {
  double length = 0.0;
  for (const auto& l : lines) length += l.t1 - l.t0;
  return lines.empty() ? 0.0 : length / static_cast<double>(lines.size());
}

ReturnAssociation associate_returns(const std::vector<Line>& lines, const std::vector<const ScanPoints*>& scans,
                                    const std::vector<const std::vector<Eigen::Vector2d>*>& returns,
                                    const std::vector<Pose2>& poses, const ScanAdjustmentConfig& c) {
  const LineGrid grid = grid_lines(lines, c);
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
      candidates_near(grid, q, &candidates);
      const int best = nearest_line(lines, candidates, p, q, poses[k], c);
      if (best < 0) continue;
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

}  // namespace umbra::optimization::scan_detail
