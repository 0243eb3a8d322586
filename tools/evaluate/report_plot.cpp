// The picture: both paths in the origin's east/north frame (equal aspect, scale bar,
// legend) and the position error over time below.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include "report.hpp"
#include "viz/figure.hpp"
#include "viz/palette.hpp"

namespace umbra::evaluate {
namespace {

/// About three significant digits, never an exponent.
std::string metres(double v) {
  const int decimals = v >= 100.0 ? 0 : v >= 10.0 ? 1 : v >= 1.0 ? 2 : 3;
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f m", decimals, v);
  return buf;
}

std::string base_name(const std::string& path) {
  const auto slash = path.find_last_of('/');
  return slash == std::string::npos ? path : path.substr(slash + 1);
}

std::vector<Eigen::Vector2d> positions(const Trajectory& t, const Pose2& transform) {
  std::vector<Eigen::Vector2d> out;
  out.reserve(t.size());
  for (const auto& p : t) out.push_back(eval::apply_transform(transform, p.pose).translation());
  return out;
}

/// Error over time since `t0`, broken (NaN) where estimates were skipped.
std::pair<std::vector<double>, std::vector<double>> error_series(const EstimateScore& r, bool aligned, double t0) {
  std::vector<std::pair<double, double>> samples;
  const auto& err = aligned ? r.scores.aligned_position_error_m : r.scores.position_error_m;
  for (std::size_t k = 0; k < err.size(); ++k) samples.emplace_back(r.scores.timestamps_s[k] - t0, err[k]);
  for (std::size_t i : r.association.skipped_indices)
    samples.emplace_back(r.estimate.poses[i].timestamp_s - t0, std::numeric_limits<double>::quiet_NaN());
  std::stable_sort(samples.begin(), samples.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
  std::vector<double> t, e;
  for (const auto& [ts, v] : samples) t.push_back(ts), e.push_back(v);
  return {t, e};
}

std::string default_title(const Evaluation& e) {
  const std::string gt = base_name(e.ground_truth.path);
  if (e.results.size() == 1) return e.results[0].estimate.label + " vs ground truth (" + gt + ")";
  return std::to_string(e.results.size()) + " estimates vs ground truth (" + gt + ")";
}

void draw_paths(viz::Canvas2D& map, const Evaluation& e, bool aligned) {
  std::vector<Eigen::Vector2d> gt = positions(e.ground_truth.poses, Pose2());
  map.add_polyline(gt, {viz::palette::kGroundTruth, 3.0, 0.85}, "ground truth");
  for (std::size_t k = 0; k < e.results.size(); ++k) {
    const EstimateScore& r = e.results[k];
    const Pose2 transform = aligned ? r.scores.alignment.transform : Pose2();
    const double rmse = aligned ? r.scores.aligned.position_m.rmse : r.scores.absolute.position_m.rmse;
    map.add_polyline(positions(r.estimate.poses, transform), {viz::palette::series(k), 2.0, 0.9},
                     r.estimate.label + (aligned ? ", aligned" : "") + " (RMSE " + metres(rmse) + ")");
  }
  viz::MarkerStyle start;
  start.fill = viz::palette::kGroundTruth;
  start.size_px = 12.0;
  map.add_marker(gt.front(), start, "start");
  viz::MarkerStyle end = start;
  end.shape = viz::MarkerShape::kSquare;
  map.add_marker(gt.back(), end, "end");
}

}  // namespace

viz::Image render_plot(const Evaluation& e, const PlotOptions& options) {
  viz::Figure fig(options.width_px, options.title.empty() ? default_title(e) : options.title);
  viz::Canvas2DOptions map_options;
  map_options.title = options.aligned ? "paths, estimates after their best 2D rigid fit"
                                      : "paths in the east/north frame of the origin, no alignment";
  draw_paths(fig.add_canvas(map_options), e, options.aligned);

  viz::TimeSeriesOptions err_options;
  err_options.title = options.aligned ? "position error after the rigid fit" : "position error, no alignment";
  err_options.x_label = "time since the start of the ground truth [s]";
  err_options.y_label = "error [m]";
  viz::TimeSeriesPlot& err = fig.add_time_series(err_options);
  for (std::size_t k = 0; k < e.results.size(); ++k) {
    auto [t, v] = error_series(e.results[k], options.aligned, e.ground_truth.start_s);
    err.add_series(std::move(t), std::move(v), {viz::palette::series(k), 2.0, 1.0}, e.results[k].estimate.label);
  }
  err.set_x_range(0.0, e.ground_truth.end_s - e.ground_truth.start_s);
  fig.set_footer("umbra evaluate | ground truth " + base_name(e.ground_truth.path) + " | origin " +
                 base_name(e.ground_truth.origin_path));
  return fig.render();
}

}  // namespace umbra::evaluate
