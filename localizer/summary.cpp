#include "localizer/summary.hpp"

#include <algorithm>
#include <cstdio>

#include "app/text_format.hpp"

namespace umbra::localizer {
namespace {

using app::ull;
using app::format;

double share(std::uint64_t part, std::uint64_t whole) {
  return whole ? 100.0 * static_cast<double>(part) / static_cast<double>(whole) : 0.0;
}

}  // namespace

double quantile(std::vector<double> v, double q) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  const double pos = std::clamp(q, 0.0, 1.0) * static_cast<double>(v.size() - 1);
  const std::size_t lo = static_cast<std::size_t>(pos);
  const std::size_t hi = std::min(lo + 1, v.size() - 1);
  return v[lo] + (pos - static_cast<double>(lo)) * (v[hi] - v[lo]);
}

std::string format_summary(const RunReport& r) {
  const auto& s = r.stats;
  std::string out = "localizer summary\n";
  out += format("  map        %s: %zu frames, %zu points, %s, loaded in %.3f s\n", r.map_path.c_str(), r.map_frames,
             r.map_points, r.georeferenced ? "georeferenced" : "NOT georeferenced (latitude/longitude written as nan)",
             r.map_load_s);
  out += format("  log        %s: %llu %s, %llu scans, %llu odometry, %llu GPS; skipped %llu malformed, %llu "
             "non-increasing time, %llu without odometry\n",
             r.log_path.c_str(), ull(r.log.lines), r.log.laserscan > 0 ? "bag messages" : "lines", ull(r.log.scans()), ull(r.log.odometry), ull(r.log.gps), ull(r.log.malformed),
             ull(r.log.non_increasing), ull(r.stream.dropped_no_odometry));
  out += format("  start      %s; %llu scans before it (no pose)\n", r.start.c_str(), ull(r.scans_before_start));
  out += format("  scans      %llu localized: matched %.1f %%, odometry %.1f %%, lost %.1f %%, initializing %.1f %%\n",
             ull(s.scans), share(s.matched, s.scans), share(s.odometry, s.scans), share(s.lost, s.scans),
             share(s.initializing, s.scans));
  out += format("  details    %llu not matchable (invalid ranges / too few points), %llu outside the map, %llu gated, "
             "%llu dropped (time did not advance), %llu recovery searches (%llu map-wide), %llu re-acquisitions (%llu "
             "map-wide), %llu heading-search "
             "hits (%llu not confirmed), %llu numerical failures, %llu tracking searches (%llu verified)\n",
             ull(s.skipped), ull(s.outside_map), ull(s.gated), ull(s.dropped), ull(s.searches), ull(s.map_wide_searches), ull(s.recoveries),
             ull(s.map_wide_recoveries),
             ull(s.heading_hits), ull(s.heading_rejected), ull(s.numerical_failures), ull(s.tracking_searches),
             ull(s.tracking_hits));
  if (r.calibration_states != "none") {
    const auto& c = r.calibration;
    out += format("  odometry   estimated scale %+.3f %% +- %.3f %% (true distance = odometry distance x (1 + s))",
               100.0 * c.scale, 100.0 * c.scale_sigma);
    if (r.calibration_states == "scale_and_heading_bias")
      out += format(", heading bias %+.5f +- %.5f rad/m", c.heading_bias_rad_per_m, c.heading_bias_sigma_rad_per_m);
    out += "\n";
  }
  out += format("  latency    median %.3f ms, p99 %.3f ms, max %.3f ms per scan (wall clock; CPU time: median %.3f, "
             "p99 %.3f, max %.3f ms)\n",
             quantile(r.latency_ms, 0.5), quantile(r.latency_ms, 0.99), quantile(r.latency_ms, 1.0),
             quantile(r.cpu_ms, 0.5), quantile(r.cpu_ms, 0.99), quantile(r.cpu_ms, 1.0));
  out += format("  real time  %.1fx (log %.1f s in %.2f s wall; per-scan work %.3f s)\n",
             r.wall_s > 0.0 ? r.log_span_s / r.wall_s : 0.0, r.log_span_s, r.wall_s, r.work_s);
  return out;
}

}  // namespace umbra::localizer
