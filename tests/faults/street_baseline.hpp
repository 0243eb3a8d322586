#pragma once
// The clean street drive every fault case starts from and is compared with: the
// simulator's street world (seed 1), mapped by the mapper and localized by the
// localizer with the simulated laser's sensor config, both scored against the truth.
// Made once per build tree (BUILD/faults-baseline) and reused while the programs, the
// world and the sensor config are unchanged.
#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <string>
#include <vector>

#include "faults/fault_support.hpp"

namespace umbra::faults {

struct StreetBaseline {
  std::string dir;  ///< with a trailing '/'
  std::string map_log, loc_log, map_truth, loc_truth, origin;
  std::string map, frames_csv, loc_csv;  ///< the clean map, its frames, the clean localization
  Score mapper, localizer;
  double mapper_seconds = 0.0, localizer_seconds = 0.0;
  long loc_scans = 0;  ///< ROBOTLASER1 lines in the localization log
};

namespace detail {

/// "path size mtime" of everything the baseline depends on.
inline std::string baseline_stamp(const std::vector<std::string>& inputs) {
  std::string s;
  for (const auto& p : inputs) {
    struct stat st {};
    if (::stat(p.c_str(), &st) != 0) return "";
    s += p + " " + std::to_string(st.st_size) + " " + std::to_string(st.st_mtim.tv_sec) + "." +
         std::to_string(st.st_mtim.tv_nsec) + "\n";
  }
  return s;
}

inline void save_score(std::ofstream& out, const std::string& name, const Score& s) {
  char buf[256];
  std::snprintf(buf, sizeof buf, "%s %ld %ld %.17g %.17g %.17g %.17g\n", name.c_str(), s.poses, s.matched, s.rmse_m,
                s.p95_m, s.max_m, s.heading_rmse_deg);
  out << buf;
}

inline bool load_score(std::istream& in, const std::string& name, Score* s) {
  std::string n;
  in >> n >> s->poses >> s->matched >> s->rmse_m >> s->p95_m >> s->max_m >> s->heading_rmse_deg;
  s->ok = in && n == name;
  return s->ok;
}

inline StreetBaseline baseline_paths(const std::string& dir) {
  StreetBaseline b;
  b.dir = dir;
  b.map_log = dir + "street-map.log.gz";
  b.loc_log = dir + "street-loc.log.gz";
  b.map_truth = dir + "street-map.gt.tum";
  b.loc_truth = dir + "street-loc.gt.tum";
  b.origin = dir + "street.origin";
  b.map = dir + "street.map";
  b.frames_csv = dir + "street-frames.csv";
  b.loc_csv = dir + "street-loc-poses.csv";
  return b;
}

/// Simulates, maps, localizes and scores; the numbers go to dir/baseline.txt.
inline bool make_baseline(StreetBaseline* b, std::string* why) {
  const RunResult sim =
      run({bin("simulate"), "--world", source("config/worlds/street.yaml"), "--out", b->dir, "--seed", "1"});
  if (sim.exit_code != 0) return *why = "simulate: " + sim.describe() + "\n" + sim.err, false;
  const RunResult m = run({bin("mapper"), "--log", b->map_log, "--config", sensor_config(), "--out", b->map, "--poses",
                           b->frames_csv, "--no-picture", "--quiet"});
  if (m.exit_code != 0) return *why = "clean mapper run: " + m.describe() + "\n" + m.err, false;
  const RunResult l = run({bin("localizer"), "--map", b->map, "--log", b->loc_log, "--config", sensor_config(),
                           "--poses", b->loc_csv, "--quiet"});
  if (l.exit_code != 0) return *why = "clean localizer run: " + l.describe() + "\n" + l.err, false;
  b->mapper = evaluate(b->map_truth, b->origin, b->frames_csv, b->dir);
  b->localizer = evaluate(b->loc_truth, b->origin, b->loc_csv, b->dir);
  if (!b->mapper.ok || !b->localizer.ok) return *why = "evaluate failed on the clean runs", false;
  b->mapper_seconds = m.seconds, b->localizer_seconds = l.seconds;
  b->loc_scans = 0;
  for (const auto& line : read_lines(b->loc_log)) b->loc_scans += line.rfind("ROBOTLASER1 ", 0) == 0;
  std::ofstream out(b->dir + "baseline.txt");
  save_score(out, "mapper", b->mapper);
  save_score(out, "localizer", b->localizer);
  out << b->mapper_seconds << " " << b->localizer_seconds << " " << b->loc_scans << "\n";
  return static_cast<bool>(out);
}

inline bool load_baseline(StreetBaseline* b) {
  std::ifstream in(b->dir + "baseline.txt");
  if (!load_score(in, "mapper", &b->mapper) || !load_score(in, "localizer", &b->localizer)) return false;
  in >> b->mapper_seconds >> b->localizer_seconds >> b->loc_scans;
  return static_cast<bool>(in);
}

}  // namespace detail

/// The clean street drive (made on first use; fails the calling test if it cannot be).
inline const StreetBaseline& street() {
  static StreetBaseline b;
  static bool ready = false;
  static std::string failure;
  if (ready) return b;
  if (failure.empty()) {
    const std::string dir = std::string(UMBRA_BIN_DIR) + "/../faults-baseline/";
    fs::create_directories(dir);
    b = detail::baseline_paths(dir);
    const std::string stamp = detail::baseline_stamp(
        {bin("simulate"), bin("mapper"), bin("localizer"), bin("evaluate"), source("config/worlds/street.yaml"),
         sensor_config()});
    const int lock = ::open((dir + "lock").c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
    if (lock < 0 || ::flock(lock, LOCK_EX) != 0) {
      failure = "cannot lock " + dir + "lock";
    } else {
      if (stamp.empty()) {
        failure = "a program or the world file is missing";
      } else if (read_text(dir + "stamp") != stamp || !detail::load_baseline(&b)) {
        std::remove((dir + "stamp").c_str());
        if (detail::make_baseline(&b, &failure)) write_text(dir + "stamp", stamp);
      }
      ::flock(lock, LOCK_UN);
    }
    if (lock >= 0) ::close(lock);
    if (failure.empty()) ready = true;
  }
  if (!ready) ADD_FAILURE() << "no clean street baseline: " << failure;
  return b;
}

}  // namespace umbra::faults
