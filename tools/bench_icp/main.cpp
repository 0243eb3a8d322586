// bench_icp: speed of pairwise registration on real scans (one core).
//   bench_icp [--log LOG] [--pairs N] [--repeats R]
// Reads consecutive scans of a drive, preprocesses them as the mapper does, and times
// registration::align() of each scan against its predecessor (median over pairs of the
// per-pair median over repeats). Also times the nearest-neighbour queries with PCL's
// KdTreeFLANN and with our KdTree2D on the same points, the measurement behind using
// our own tree on this hot path.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <iostream>
#include <string>
#include <vector>

#include "app/options.hpp"
#include "app/run_main.hpp"
#include "io/carmen_reader.hpp"
#include "mapping/motion_prior.hpp"
#include "pipeline/drive_stream.hpp"
#include "registration/icp.hpp"
#include "scan/preprocess.hpp"
#include "tools/bench_icp/pcl_nn.hpp"

namespace {

using Clock = std::chrono::steady_clock;

double median(std::vector<double> v) {
  if (v.empty()) return 0.0;
  std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(v.size() / 2), v.end());
  return v[v.size() / 2];
}

double percentile(std::vector<double> v, double q) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  return v[std::min(v.size() - 1, static_cast<std::size_t>(q * static_cast<double>(v.size())))];
}

int run(int argc, char** argv) {
  std::string log = std::string(UMBRA_DEFAULT_DATASETS) + "/freiburg-campus-map.log.gz", pairs_text = "300",
              repeats_text = "5";
  umbra::app::Options opt("bench_icp", "[--log LOG] [--pairs N] [--repeats R]",
                          "Times pairwise robust ICP of consecutive preprocessed scans (run it on one core:\n"
                          "taskset -c 0 bench_icp).");
  opt.value("log", "LOG", "drive to read (default: the freiburg campus map drive)", &log);
  opt.value("pairs", "N", "consecutive pairs to time (default 300)", &pairs_text);
  opt.value("repeats", "R", "repeats per pair (default 5)", &repeats_text);
  if (!opt.parse(argc, argv)) return 0;
  const int max_pairs = umbra::app::parse_int("pairs", pairs_text);
  const int repeats = umbra::app::parse_int("repeats", repeats_text);
  if (max_pairs < 1 || repeats < 1) throw umbra::app::UsageError("--pairs and --repeats must be >= 1");

  umbra::io::CarmenReader reader(log);
  umbra::pipeline::DriveStream stream(reader);
  std::vector<umbra::ScanPoints> scans;
  std::vector<umbra::Pose2> odometry;
  std::size_t beams = 0;
  umbra::pipeline::DriveEvent e;
  while (stream.next(&e) && static_cast<int>(scans.size()) <= max_pairs)
    if (auto* s = std::get_if<umbra::pipeline::SyncedScan>(&e)) {
      beams = s->scan.size();
      scans.push_back(umbra::scan::preprocess(s->scan, umbra::SensorMounting{}, umbra::scan::PreprocessConfig{}).points);
      odometry.push_back(s->odometry);
    }
  if (scans.size() < 2) throw umbra::app::UsageError(log + ": fewer than 2 scans");

  const umbra::registration::IcpConfig config;
  const umbra::filter::MotionNoiseConfig noise;
  std::vector<double> per_pair_ms, build_ms, iterations;
  std::size_t trusted = 0, points = 0;
  for (std::size_t k = 1; k < scans.size(); ++k) {
    const auto prior = umbra::mapping::odometry_prior(odometry[k - 1], odometry[k], noise);
    std::vector<double> t;
    umbra::registration::IcpResult r;
    for (int rep = 0; rep < repeats; ++rep) {
      const auto t0 = Clock::now();
      const umbra::registration::ReferenceScan ref(scans[k - 1]);  // tree build included
      const auto t1 = Clock::now();
      r = umbra::registration::align(ref, scans[k], prior, config);
      const auto t2 = Clock::now();
      t.push_back(std::chrono::duration<double, std::milli>(t2 - t0).count());
      build_ms.push_back(std::chrono::duration<double, std::milli>(t1 - t0).count());
    }
    per_pair_ms.push_back(median(t));
    iterations.push_back(r.iterations);
    trusted += r.trusted;
    points += scans[k].size();
  }
  const std::size_t n = per_pair_ms.size();
  std::printf("bench_icp: %s\n", log.c_str());
  std::printf("  %zu pairs of %zu-beam scans, %.0f preprocessed points per scan, %zu trusted\n", n, beams,
              static_cast<double>(points) / static_cast<double>(n), trusted);
  std::printf("  pairwise ICP (tree build + align): median %.3f ms, p90 %.3f ms, max %.3f ms; tree build median %.3f ms;"
              " median %.0f iterations\n",
              median(per_pair_ms), percentile(per_pair_ms, 0.9), percentile(per_pair_ms, 1.0), median(build_ms),
              median(iterations));
  const umbra::tools::NnTiming nn = umbra::tools::time_nearest_neighbours(scans);
  std::printf("  nearest-neighbour query: KdTree2D %.3f us, PCL KdTreeFLANN %.3f us (same points and queries)\n",
              nn.ours_us, nn.pcl_us);
  return 0;
}

}  // namespace

int main(int argc, char** argv) { return umbra::app::run_main("bench_icp", [&] { return run(argc, argv); }); }
