// bench_map_io: time and size of map files (io/map_file.hpp) for a synthetic map of
// FRAMES x POINTS, median of REPEATS runs of each step, one core.
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <functional>
#include <iostream>
#include <random>
#include <string>
#include <vector>

#include "app/options.hpp"
#include "app/run_main.hpp"
#include "core/angles.hpp"
#include "io/carmen_reader.hpp"
#include "io/map_file.hpp"
#include "io/pose_file.hpp"
#include "scan/preprocess.hpp"

namespace umbra {
namespace {

/// A campus-like map: frames along a loop, points on the walls around each frame.
Map synthetic_map(int frames, int points) {
  std::mt19937 rng(1);
  std::normal_distribution<double> noise(0.0, 0.02);
  Map map;
  map.georeferenced = true;
  map.origin = {47.9959, 7.8506, 280.0};
  map.provenance = {{"tool", "bench_map_io"}, {"parameters", "frames: " + std::to_string(frames) + "\npoints: " +
                                                                 std::to_string(points) + "\n"}};
  for (int i = 0; i < frames; ++i) {
    MapFrame f;
    f.id = static_cast<std::uint32_t>(i);
    f.timestamp_s = 1.2e9 + 1.1 * i;
    const double s = 2.0 * kPi * i / frames;
    f.pose = Pose2(150.0 * std::cos(s), 100.0 * std::sin(s), wrap_angle(s + kPi / 2));
    f.covariance = Eigen::Vector3d(0.01 + 1e-4 * i, 0.02, 1e-4).asDiagonal();
    for (int k = 0; k < points; ++k) {
      const double a = -kPi / 2 + kPi * k / points;
      const double r = 5.0 + 75.0 * std::fabs(std::sin(3.0 * a + 0.01 * i)) + noise(rng);
      f.scan.points.emplace_back(r * std::cos(a), r * std::sin(a));
      f.scan.normals.emplace_back(-std::cos(a), -std::sin(a));
    }
    map.frames.push_back(std::move(f));
  }
  return map;
}

/// A map of a real drive: one frame per scan of PREFIX-map.log.gz at its ground-truth
/// pose (PREFIX-map.gt.tum), the scan preprocessed with the default configuration.
/// Only the size and the timings mean something (the covariances are placeholders).
Map dataset_map(const std::string& prefix) {
  const Drive drive = io::read_drive(prefix + "-map.log.gz");
  const Trajectory truth = io::read_tum(prefix + "-map.gt.tum");
  Map map;
  map.georeferenced = true;
  map.origin = io::read_origin(prefix + ".origin");
  map.mounting = drive.mounting;
  map.provenance = {{"tool", "bench_map_io"}, {"source_log", prefix + "-map.log.gz"}, {"method", "ground truth"}};
  std::size_t g = 0;
  for (const LaserScan& scan : drive.scans) {
    while (g < truth.size() && truth[g].timestamp_s < scan.timestamp_s - 1e-3) ++g;
    if (g == truth.size()) break;
    if (truth[g].timestamp_s > scan.timestamp_s + 1e-3) continue;
    if (!map.frames.empty() && !(scan.timestamp_s > map.frames.back().timestamp_s)) continue;
    MapFrame f;
    f.id = static_cast<std::uint32_t>(map.frames.size());
    f.timestamp_s = scan.timestamp_s;
    f.pose = truth[g].pose;
    f.covariance = Eigen::Vector3d(0.01, 0.01, 1e-4).asDiagonal();
    f.scan = scan::preprocess(scan, drive.mounting, {}).points;
    map.frames.push_back(std::move(f));
  }
  return map;
}

struct Step {
  Step(const char* step_name, const char* step_note, std::function<void()> step)
      : name(step_name), note(step_note), run(std::move(step)) {}
  const char* name;
  const char* note;
  std::function<void()> run;
  std::vector<double> ms;
};

/// One untimed warm-up round of every step (page faults, allocator, caches), then
/// `repeats` rounds, the steps interleaved so that they see the same machine state.
void time_steps(std::vector<Step>& steps, int repeats) {
  for (Step& s : steps) s.run();
  for (int r = 0; r < repeats; ++r)
    for (Step& s : steps) {
      const auto t0 = std::chrono::steady_clock::now();
      s.run();
      s.ms.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
    }
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

int run(int argc, char** argv) {
  std::string frames_text = "1000", points_text = "300", repeats_text = "5", dir, keep, dataset;
  app::Options opts("bench_map_io", "[options]",
                    "Times encode/write/read/decode/info of a synthetic (or --dataset) map and reports the\n"
                    "file size: one warm-up round, then the median of --repeats interleaved rounds.");
  opts.value("frames", "N", "map frames (default 1000)", &frames_text);
  opts.value("points", "N", "points per frame (default 300)", &points_text);
  opts.value("repeats", "N", "runs of each step; the median is reported (default 5)", &repeats_text);
  opts.value("dir", "DIR", "where the file is written (default: the system temporary folder)", &dir);
  opts.value("dataset", "PREFIX",
             "instead of a synthetic map, one frame per scan of PREFIX-map.log.gz at its ground truth\n"
             "      (e.g. ../shared/datasets/freiburg-campus); --frames/--points are then ignored",
             &dataset);
  opts.value("keep", "FILE", "also write the synthetic map to FILE and keep it (an example map)", &keep);
  if (!opts.parse(argc, argv)) return 0;
  const int frames = app::parse_int("frames", frames_text);
  const int points = app::parse_int("points", points_text);
  const int repeats = app::parse_int("repeats", repeats_text);
  if (frames < 0 || points < 0 || repeats < 1) throw app::UsageError("--frames, --points >= 0 and --repeats >= 1");
  if (dir.empty()) dir = std::filesystem::temp_directory_path().string();
  const std::string path = dir + "/bench_map_io_" + std::to_string(::getpid()) + ".umap";

  const Map map = dataset.empty() ? synthetic_map(frames, points) : dataset_map(dataset);
  std::size_t total_points = 0;
  for (const MapFrame& f : map.frames) total_points += f.scan.size();
  std::vector<std::uint8_t> bytes;
  std::size_t loaded = 0;
  std::uint64_t header_frames = 0;
  std::vector<Step> steps = {
      {"encode_map", "", [&] {
         bytes = {};  // as in write_map: the previous encoding is gone before the next one
         bytes = io::encode_map(map);
       }},
      {"write_map", "(encode + write + fsync + rename)", [&] { io::write_map(path, map); }},
      {"read_map", "(validating)", [&] { loaded = io::read_map(path).frames.size(); }},
      {"decode_map", "(validating, from memory)", [&] { loaded = io::decode_map(bytes).frames.size(); }},
      {"read_map_info", "(header only)", [&] { header_frames = io::read_map_info(path).frame_count; }},
  };
  time_steps(steps, repeats);
  std::filesystem::remove(path);
  if (!keep.empty()) io::write_map(keep, map);

  std::printf("map: %zu frames, %zu points (%.1f per frame), %zu bytes (%.2f MB, %.1f bytes/point), median of %d\n",
              map.frames.size(), total_points,
              map.frames.empty() ? 0.0 : double(total_points) / double(map.frames.size()), bytes.size(),
              double(bytes.size()) / 1e6, total_points > 0 ? double(bytes.size()) / double(total_points) : 0.0,
              repeats);
  for (const Step& step : steps) std::printf("%-14s %8.2f ms  %s\n", step.name, median(step.ms), step.note);
  return loaded == map.frames.size() && header_frames == map.frames.size() ? 0 : 1;
}

}  // namespace
}  // namespace umbra

int main(int argc, char** argv) {
  return umbra::app::run_main("bench_map_io", [&] { return umbra::run(argc, argv); });
}
