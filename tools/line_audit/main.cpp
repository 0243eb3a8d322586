// line_audit: the scan adjustment's lines (optimization/scan_adjustment.hpp) at a map's
// poses, or at the ground truth's, worst first (a development tool; see DEVELOPERS.md).
//   line_audit --map MAP [--truth GT.tum] [--top N] [--dump K] [--config FILE] [--set key=value]
// The map frames' scans as the map stores them (the mapper adjusts the network's scans,
// which may hold more points) go to cells as the adjustment's first association does, each
// cell's line is fitted and tested, and every line is listed with its length, frames,
// points and RMS distance of its inliers. At exact truth (a simulated drive) a line whose
// points lie off it is a wrong association: two walls taken for one, a hedge taken for a
// wall; that is how the trend test (split_trend) was found. On a real drive the truth's
// lines against the map's tell whether the scans agree better with the map or with the
// truth (README "Designs tried on acapulco and the street").
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <optional>
#include <string>
#include <vector>

#include "app/options.hpp"
#include "app/run_main.hpp"
#include "config/param_set.hpp"
#include "eval/association.hpp"
#include "io/map_file.hpp"
#include "io/pose_file.hpp"
#include "mapper/mapper_config.hpp"
#include "optimization/scan_cells.hpp"
#include "optimization/scan_world.hpp"

namespace {

namespace opt_detail = umbra::optimization::scan_detail;

struct LineRow {
  double sq_sum = 0.0, rms_m = 0.0, max_m = 0.0, length_m = 0.0;
  opt_detail::CellLine line;
};

// The frames' poses: the map's, or the truth's at the frames' timestamps (eval::associate's
// exact matches, within 1 ms; frames without one are left out), in the map's order.
void frames_at(const umbra::Map& map, const std::string& truth_path, std::vector<const umbra::ScanPoints*>* scans,
               std::vector<umbra::Pose2>* poses) {
  std::vector<std::optional<umbra::Pose2>> at(map.frames.size());
  for (std::size_t k = 0; k < map.frames.size(); ++k) at[k] = map.frames[k].pose;
  if (!truth_path.empty()) {
    umbra::Trajectory frame_poses;
    for (const auto& f : map.frames) frame_poses.push_back({f.timestamp_s, f.pose});
    umbra::eval::AssociationConfig exact_only;
    exact_only.max_gap_s = 0.0;  // no interpolation
    at.assign(map.frames.size(), std::nullopt);
    for (const auto& pair : umbra::eval::associate(umbra::io::read_tum(truth_path), frame_poses, exact_only).pairs)
      at[pair.estimate_index] = pair.reference;
  }
  for (std::size_t k = 0; k < map.frames.size(); ++k)
    if (at[k]) scans->push_back(&map.frames[k].scan), poses->push_back(*at[k]);
}

LineRow measure(const opt_detail::CellLine& line, const umbra::optimization::ScanAdjustmentConfig& c) {
  LineRow r;
  r.line = line;
  double lo = 1e300, hi = -1e300;
  int inliers = 0;
  const Eigen::Vector2d t = opt_detail::perp(line.n);
  for (std::size_t i = 0; i < line.used.size(); ++i) {
    const double d = line.n.dot(line.points.q[i] - line.mu);
    if (std::abs(d) > c.robust_scale * std::sqrt(line.points.variance[i])) continue;
    r.sq_sum += d * d, r.max_m = std::max(r.max_m, std::abs(d)), ++inliers;
    lo = std::min(lo, t.dot(line.points.q[i] - line.mu)), hi = std::max(hi, t.dot(line.points.q[i] - line.mu));
  }
  r.rms_m = std::sqrt(r.sq_sum / std::max(1, inliers));
  r.length_m = inliers > 0 ? hi - lo : 0.0;
  return r;
}

void print_points(const LineRow& r) {
  const Eigen::Vector2d t = opt_detail::perp(r.line.n);
  std::vector<std::pair<double, std::size_t>> order;
  for (std::size_t i = 0; i < r.line.used.size(); ++i) order.push_back({t.dot(r.line.points.q[i] - r.line.mu), i});
  std::sort(order.begin(), order.end());
  std::printf("  along [m]        x [m]     y [m]  residual [mm]  sigma [mm]  frame\n");
  for (const auto& [s, i] : order)
    std::printf("  %8.2f  %11.3f %9.3f  %+13.1f  %10.1f  %5d\n", s, r.line.points.q[i].x(), r.line.points.q[i].y(),
                1000.0 * r.line.n.dot(r.line.points.q[i] - r.line.mu), 1000.0 * std::sqrt(r.line.points.variance[i]),
                r.line.used[i].frame);
}

int run(int argc, char** argv) {
  std::string map_path, truth_path, top_text = "25", dump_text;
  std::vector<std::string> configs, sets;
  bool print_config = false;
  umbra::app::Options opt("line_audit", "--map MAP [--truth GT.tum] [--top N] [--dump K] [--config FILE] [--set key=value]",
                          "The scan adjustment's lines at a map's poses (or at the truth's), worst first.");
  opt.value("map", "MAP", "map built by the mapper", &map_path, true);
  opt.value("truth", "GT.tum", "place the frames by this ground truth instead (TUM, the frames' timestamps)", &truth_path);
  opt.value("top", "N", "list the N lines with the largest sum of squared residuals (default 25)", &top_text);
  opt.value("dump", "K", "also print every point of line K of the list (0: the worst)", &dump_text);
  opt.config_options(&configs, &sets, &print_config);
  if (!opt.parse(argc, argv)) return 0;
  umbra::mapper::MapperConfig config;
  umbra::config::ParamSet params = umbra::mapper::bind(config);
  params.apply(configs, sets);
  if (print_config) return std::cout << params.to_yaml("line_audit configuration (the mapper's)"), 0;
  const int top = umbra::app::parse_int("--top", top_text);
  const int dump = dump_text.empty() ? -1 : umbra::app::parse_int("--dump", dump_text);
  if (top < 0 || (!dump_text.empty() && dump < 0)) throw umbra::app::UsageError("--top and --dump take a count from 0");

  const umbra::Map map = umbra::io::read_map(map_path);
  std::vector<const umbra::ScanPoints*> scans;
  std::vector<umbra::Pose2> poses;
  frames_at(map, truth_path, &scans, &poses);
  umbra::optimization::ScanAdjustmentConfig c = config.mapping.scan_adjustment;
  if (!(c.point_range_noise_m > 0.0) && !(c.point_bearing_noise_deg > 0.0)) {  // as the mapper does
    c.point_range_noise_m = config.mapping.icp.point_range_noise_m;
    c.point_bearing_noise_deg = config.mapping.icp.point_bearing_noise_deg;
  }
  const auto world = opt_detail::place_scans(scans, poses, c);
  std::vector<LineRow> rows;
  double total = 0.0;
  long points = 0;
  for (const auto& obs : opt_detail::make_cells(world, c)) {
    opt_detail::CellLine line;
    if (!opt_detail::fit_cell(world, obs, c, &line)) continue;
    rows.push_back(measure(line, c));
    total += rows.back().sq_sum, points += static_cast<long>(line.used.size());
  }
  std::sort(rows.begin(), rows.end(), [](const LineRow& a, const LineRow& b) { return a.sq_sum > b.sq_sum; });
  std::printf("%zu frames (%s), %zu lines, %ld points, RMS %.2f mm\n", poses.size(),
              truth_path.empty() ? "the map's poses" : "the truth's poses", rows.size(), points,
              1000.0 * std::sqrt(total / static_cast<double>(std::max(1L, points))));
  for (std::size_t k = 0; k < rows.size() && static_cast<int>(k) < top; ++k) {
    const LineRow& r = rows[k];
    std::printf("%3zu  mu (%9.2f, %8.2f) n (%+.3f, %+.3f)  %6.1f m  %4zu frames  %5zu points  RMS %5.1f mm  max %5.1f mm  "
                "%4.1f %% of the sum\n",
                k, r.line.mu.x(), r.line.mu.y(), r.line.n.x(), r.line.n.y(), r.length_m, r.line.frames.size(),
                r.line.used.size(), 1000.0 * r.rms_m, 1000.0 * r.max_m, total > 0.0 ? 100.0 * r.sq_sum / total : 0.0);
  }
  if (dump >= 0) {
    if (dump >= static_cast<int>(rows.size())) throw umbra::app::UsageError("--dump " + dump_text + ": there are only " +
                                                                            std::to_string(rows.size()) + " lines");
    std::printf("line %d, its points along it:\n", dump);
    print_points(rows[static_cast<std::size_t>(dump)]);
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) { return umbra::app::run_main("line_audit", [&] { return run(argc, argv); }); }
