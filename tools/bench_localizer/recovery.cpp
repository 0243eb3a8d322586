// recovery: scores a localizer run that started off the map or off its pose: the first
// scan with status matched, the error then and afterwards, and any scan that said
// matched while wrong (a false re-acquisition).
#include <algorithm>
#include <cmath>
#include <cstdio>

#include "app/options.hpp"
#include "commands.hpp"
#include "geo/local_frame.hpp"
#include "io/error.hpp"
#include "io/pose_file.hpp"

namespace umbra::bench_localizer {
namespace {

const TimedPose* at(const Trajectory& gt, double t) {
  const auto it = std::lower_bound(gt.begin(), gt.end(), t - 1e-3,
                                   [](const TimedPose& p, double s) { return p.timestamp_s < s; });
  return it != gt.end() && std::abs(it->timestamp_s - t) <= 1e-3 ? &*it : nullptr;
}

}  // namespace

int recovery_main(int argc, char** argv) {
  std::string gt_path, origin, poses, wrong = "0.3";
  app::Options o("bench_localizer recovery", "GT.tum ORIGIN POSES.csv [--wrong M]",
                 "Prints one line: scans, first_matched (index of the first scan whose status is matched, -1\n"
                 "if none), error_at_first_m, max_matched_error_m (largest error of a scan saying matched),\n"
                 "false_matched (scans that said matched with an error above --wrong, default 0.3 m),\n"
                 "travelled_m (ground-truth path length up to the first match), matched_ok (scans that said\n"
                 "matched within --wrong). Positions from the CSV's latitude/longitude.");
  o.positional("GT.tum", "ground truth, metres east/north of ORIGIN", &gt_path);
  o.positional("ORIGIN", "origin file", &origin);
  o.positional("POSES.csv", "localizer --poses output", &poses);
  o.value("wrong", "M", "a matched scan this far from the truth is a false match (default 0.3)", &wrong);
  if (!o.parse(argc, argv)) return 0;
  const double wrong_m = app::parse_number("wrong", wrong);
  const Trajectory gt = io::read_tum(gt_path);
  const geo::LocalFrame frame(io::read_origin(origin));
  const io::PoseTable t = io::read_pose_csv(poses);
  const auto status_col = std::find(t.extra_columns.begin(), t.extra_columns.end(), "status");
  if (status_col == t.extra_columns.end()) throw ParseError(poses, 1, "status", "no status column");
  const std::size_t sc = static_cast<std::size_t>(status_col - t.extra_columns.begin());
  int first = -1, scans = 0, false_matched = 0, matched_ok = 0;
  double first_error = 0.0, worst_after = 0.0, travelled = 0.0;
  const TimedPose* previous = nullptr;
  for (const io::PoseRow& r : t.rows) {
    const TimedPose* g = at(gt, r.timestamp_s);
    if (!g || !std::isfinite(r.latitude_deg)) continue;
    const Eigen::Vector2d en = frame.to_enu({r.latitude_deg, r.longitude_deg, frame.origin().altitude_m}).head<2>();
    const double e = (en - g->pose.translation()).norm();
    const bool matched = r.extra[sc] == "matched";
    if (first < 0 && previous) travelled += translation_distance(previous->pose, g->pose);
    previous = g;
    if (matched && e > wrong_m) ++false_matched;
    if (matched && e <= wrong_m) ++matched_ok;
    if (matched && first < 0) first = scans, first_error = e;
    if (matched) worst_after = std::max(worst_after, e);
    ++scans;
  }
  std::printf(
      "scans %d first_matched %d error_at_first_m %.3f max_matched_error_m %.3f false_matched %d travelled_m %.1f "
      "matched_ok %d\n",
      scans, first, first_error, worst_after, false_matched, travelled, matched_ok);
  return 0;
}

}  // namespace umbra::bench_localizer
