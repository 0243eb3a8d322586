// scan_cost MAP GT.tum: the map frames' scans' joint cost (optimization/scan_adjustment.hpp)
// at the map's poses and at the ground truth's, to tell whether the scans themselves
// prefer the truth to the map (a development tool; see DEVELOPERS.md).
#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <fstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/angles.hpp"
#include "eval/rigid_fit.hpp"
#include "io/map_file.hpp"
#include "io/pose_file.hpp"
#include "network_start.hpp"
#include "optimization/scan_adjustment.hpp"

namespace {

bool pose_at(const umbra::Trajectory& t, double s, umbra::Pose2* out) {
  const auto it = std::lower_bound(t.begin(), t.end(), s, [](const umbra::TimedPose& p, double v) { return p.timestamp_s < v; });
  if (it == t.end() || it == t.begin()) {
    if (it != t.end() && std::abs(it->timestamp_s - s) < 1e-3) return *out = it->pose, true;
    return false;
  }
  const auto& b = *it;
  const auto& a = *(it - 1);
  *out = umbra::interpolate(a.pose, b.pose, (s - a.timestamp_s) / (b.timestamp_s - a.timestamp_s));
  return true;
}

std::vector<Eigen::Vector2d> positions(const std::vector<umbra::Pose2>& poses) {
  std::vector<Eigen::Vector2d> out;
  for (const auto& p : poses) out.push_back(p.translation());
  return out;
}

// The best rigid fit of b's positions onto a's (eval::fit_rigid_2d).
umbra::eval::RigidFitResult fit(const std::vector<umbra::Pose2>& a, const std::vector<umbra::Pose2>& b) {
  return umbra::eval::fit_rigid_2d(positions(b), positions(a));
}

void print(const char* label, const umbra::optimization::ScanCost& c) {
  std::printf("%-14s cells %6d points %8ld  sum r^2 %10.3f m^2  robust %10.3f  inlier rms %.2f mm\n", label, c.cells,
              c.points, c.sq_sum_m2, c.robust_cost, 1000.0 * c.inlier_rms_m);
}

// With SA_TRUTH_ORIGIN=NAME.origin (the truth's frame: latitude longitude altitude) and a
// map built with mapper --keep-fixes: the map's own odometry and fixes with its scans,
// adjusted from the map's poses and from the truth's (network_start.hpp).
void report_network_start(const umbra::Map& map, const umbra::Trajectory& gt, const char* origin_file,
                          const umbra::optimization::ScanAdjustmentConfig& config) {
  umbra::GeodeticPoint origin;
  std::ifstream in(origin_file);
  if (!(in >> origin.latitude_deg >> origin.longitude_deg >> origin.altitude_m))
    throw std::runtime_error(std::string(origin_file) + ": expected 'latitude longitude altitude'");
  const char* w = std::getenv("SA_ODOMETRY_WEIGHT");
  const double odometry_weight = w ? std::atof(w) : 1.0;
  if (!(odometry_weight > 0.0)) throw std::runtime_error("SA_ODOMETRY_WEIGHT must be above 0");
  const auto r = umbra::tools::adjust_from_map_and_truth(map, gt, origin, config, odometry_weight);
  if (!r.ok) {
    std::printf("the map's network adjusted from the map and from the truth: %s\n", r.message.c_str());
    return;
  }
  std::printf("the map's odometry (weight %.2f) and fixes with its scans, no alignment, %d frames with truth: map %.3f m\n",
              odometry_weight, r.frames_with_truth, r.map_rmse_m);
  const auto line = [](const char* label, const umbra::optimization::ScanAdjustmentResult& a, double rmse) {
    std::printf("  adjusted from %-10s %d rounds over %d associations (converged %d), %d lines, RMS %.1f -> %.1f mm: %.3f m from the truth\n",
                label, a.rounds, a.associations, a.converged, a.cells, 1000 * a.rms_first_m, 1000 * a.rms_last_m, rmse);
  };
  line("the map", r.from_map, r.from_map_rmse_m);
  line("the truth", r.from_truth, r.from_truth_rmse_m);
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 3 || std::string(argv[1]) == "--help") {
    std::fprintf(argc < 3 ? stderr : stdout, "Usage: scan_cost MAP GT.tum [CELL_M [SIGMA_M [W [ROUNDS [ODO_SIGMA_M]]]]]\n");
    return argc < 3 ? 2 : 0;
  }
  try {
    const umbra::Map map = umbra::io::read_map(argv[1]);
    const umbra::Trajectory gt = umbra::io::read_tum(argv[2]);
    umbra::optimization::ScanAdjustmentConfig config;
    if (argc > 3) config.cell_size_m = std::atof(argv[3]);
    if (argc > 4) config.point_sigma_m = std::atof(argv[4]);
    if (const char* e = std::getenv("SA_RANGE")) config.point_range_noise_m = std::atof(e);
    if (const char* e = std::getenv("SA_BEARING")) config.point_bearing_noise_deg = std::atof(e);
    if (const char* e = std::getenv("SA_NORMAL")) config.max_normal_rms_deg = std::atof(e);
    if (const char* e = std::getenv("SA_RANGE_MAX")) config.max_range_m = std::atof(e);
    if (const char* e = std::getenv("SA_LINE_RMS")) config.max_line_rms_m = std::atof(e);
    if (const char* e = std::getenv("SA_MAX_CELL")) config.max_cell_size_m = std::atof(e);
    if (const char* e = std::getenv("SA_SPLIT")) config.split_rms_sigmas = std::atof(e);
    if (const char* e = std::getenv("SA_MAX_FRAMES")) config.max_frames_per_cell = std::atoi(e);
    if (const char* e = std::getenv("SA_PIECES")) config.split_pieces = std::atoi(e);
    if (const char* e = std::getenv("SA_MEAN_SIGMAS")) config.split_mean_sigmas = std::atof(e);
    if (const char* e = std::getenv("SA_FLOOR")) config.split_floor_m = std::atof(e);
    if (const char* e = std::getenv("SA_GAP")) config.offset_gap_m = std::atof(e);
    if (std::getenv("SA_VLINE")) config.variance_from_line = true;
    std::vector<const umbra::ScanPoints*> scans;
    std::vector<umbra::Pose2> est, truth;
    for (const auto& f : map.frames) {
      umbra::Pose2 p;
      if (!pose_at(gt, f.timestamp_s, &p)) continue;
      scans.push_back(&f.scan), est.push_back(f.pose), truth.push_back(p);
    }
    std::printf("%zu of %zu map frames inside the ground truth\n", scans.size(), map.frames.size());
    print("map poses", umbra::optimization::scan_cost(scans, est, config));
    print("ground truth", umbra::optimization::scan_cost(scans, truth, config));
    umbra::optimization::ScanAdjustmentConfig all = config;  // every cell the truth makes, no line test
    all.max_line_rms_m = 10.0;
    std::printf("the ground truth's cells, every one kept:\n");
    print("map poses", umbra::optimization::scan_cost(scans, est, all, &truth));
    print("ground truth", umbra::optimization::scan_cost(scans, truth, all, &truth));
    // The map's smooth error (its difference from the truth, averaged over +-W frames) added
    // to the truth s times: the scans' chi-square along that mode (cells by the truth).
    const int w = argc > 5 ? std::atoi(argv[5]) : 25;
    std::vector<Eigen::Vector3d> diff(truth.size()), smooth(truth.size(), Eigen::Vector3d::Zero());
    for (std::size_t k = 0; k < truth.size(); ++k)
      diff[k] = Eigen::Vector3d(est[k].x - truth[k].x, est[k].y - truth[k].y, umbra::angle_diff(est[k].heading, truth[k].heading));
    // the est is in the map frame, the truth in its own: take out the mean (a rigid shift
    // would cost nothing anyway)
    for (std::size_t k = 0; k < truth.size(); ++k) {
      int m = 0;
      for (int j = static_cast<int>(k) - w; j <= static_cast<int>(k) + w; ++j)
        if (j >= 0 && j < static_cast<int>(truth.size())) smooth[k] += diff[static_cast<std::size_t>(j)], ++m;
      smooth[k] /= m;
    }
    const double s2 = all.point_sigma_m * all.point_sigma_m;
    const double c0 = umbra::optimization::scan_cost(scans, truth, all, &truth).sq_sum_m2;
    std::printf("chi2 along the map's smooth error (+-%d frames), truth + s * error, sigma %.3f m:\n", w, all.point_sigma_m);
    for (double sc : {-1.0, -0.5, -0.25, 0.25, 0.5, 1.0}) {
      std::vector<umbra::Pose2> p(truth.size());
      for (std::size_t k = 0; k < truth.size(); ++k)
        p[k] = umbra::Pose2(truth[k].x + sc * smooth[k].x(), truth[k].y + sc * smooth[k].y(),
                            umbra::wrap_angle(truth[k].heading + sc * smooth[k].z()));
      const double c = umbra::optimization::scan_cost(scans, p, all, &truth).sq_sum_m2;
      std::printf("  s %+5.2f  d chi2 %+10.1f\n", sc, (c - c0) / s2);
    }
    // The cost on the way from the map's poses (t = 0) to the truth's (t = 1), relative
    // motion interpolated after the rigid fit of the map onto the truth, cells fixed.
    {
      const umbra::Pose2 onto_truth = fit(truth, est).transform;
      std::vector<umbra::Pose2> fitted(est.size());
      for (std::size_t k = 0; k < est.size(); ++k) fitted[k] = onto_truth * est[k];
      for (int by = 0; by < 2; ++by) {
        std::printf("cost from the map (t 0) to the truth (t 1), cells by the %s:", by ? "truth" : "map");
        const double base = umbra::optimization::scan_cost(scans, fitted, config, by ? &truth : &fitted).robust_cost;
        for (double t : {0.25, 0.5, 0.75, 1.0}) {
          std::vector<umbra::Pose2> p(truth.size());
          for (std::size_t k = 0; k < truth.size(); ++k) p[k] = umbra::interpolate(fitted[k], truth[k], t);
          std::printf("  %.2f: %+.0f", t, umbra::optimization::scan_cost(scans, p, config, by ? &truth : &fitted).robust_cost - base);
        }
        std::printf("\n");
      }
    }
    // The adjustment alone (no GPS, no odometry; first and last frame held) from the map's
    // poses and from the truth: the RMS position difference to the truth after a rigid fit.
    const int rounds = argc > 6 ? std::atoi(argv[6]) : 5;
    for (int from_truth = 0; from_truth < 2; ++from_truth) {
      umbra::optimization::PoseGraph g;
      const std::vector<umbra::Pose2>& start = from_truth ? truth : est;
      for (const auto& p : start) g.add_node(p);
      // its own consecutive steps as weak odometry (what the frames' chain says)
      const double os = argc > 7 ? std::atof(argv[7]) : 0.0;
      if (os > 0.0)
        for (std::size_t k = 1; k < start.size(); ++k)
          g.add_relative(static_cast<int>(k - 1), static_cast<int>(k), start[k - 1].between(start[k]),
                         Eigen::Vector3d(os * os, os * os, 0.1 * os * 0.1 * os).asDiagonal().toDenseMatrix());
      std::vector<bool> fixed(truth.size(), false);
      fixed.front() = fixed.back() = true;
      umbra::optimization::ScanAdjustmentConfig ac = config;
      ac.max_rounds = rounds;
      const auto r = umbra::optimization::adjust_scans(g, scans, fixed, ac);
      std::printf("adjusted from %-12s ok %d rounds %d converged %d last step %.1f mm rms %.2f -> %.2f mm: rigid-fit RMS to truth %.3f m (before %.3f m)\n",
                  from_truth ? "the truth" : "the map", r.ok, r.rounds, r.converged, 1000 * r.max_step_m, 1000 * r.rms_first_m,
                  1000 * r.rms_last_m, fit(truth, r.poses).rms_after_m, fit(truth, from_truth ? truth : est).rms_after_m);
    }
    if (const char* origin_file = std::getenv("SA_TRUTH_ORIGIN")) report_network_start(map, gt, origin_file, config);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "scan_cost: %s\n", e.what());
    return 2;
  }
  return 0;
}
