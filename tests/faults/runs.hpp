#pragma once
// Running the mapper and the localizer on a faulted log the way the README does (the
// simulated laser's sensor config), scoring the result, and the bounded-degradation
// expectations every case shares. Measured numbers are printed as "[ measured ]" lines.
#include <cstdio>
#include <string>
#include <vector>

#include "faults/consistency.hpp"
#include "faults/fault_support.hpp"
#include "faults/street_baseline.hpp"

namespace umbra::faults {

struct MapperOutcome {
  RunResult run;
  std::string map, frames_csv;
  Score score;              ///< against the map drive's truth (when the mapper succeeded)
  Consistency consistency;  ///< errors against the map's own covariance
};

struct LocalizerOutcome {
  RunResult run;
  std::string poses_csv;
  Score score;  ///< against the localization drive's truth (when there are poses)
};

inline MapperOutcome map_log(const StreetBaseline& s, const std::string& log, const std::string& dir,
                             const std::vector<std::string>& extra = {}) {
  MapperOutcome m;
  m.map = dir + "faulted.map";
  m.frames_csv = dir + "faulted-frames.csv";
  std::vector<std::string> argv = {bin("mapper"), "--log", log, "--config", sensor_config(), "--out", m.map,
                                   "--poses", m.frames_csv, "--no-picture", "--quiet"};
  argv.insert(argv.end(), extra.begin(), extra.end());
  m.run = run(argv);
  if (m.run.exited() && m.run.exit_code == 0) {
    m.score = evaluate(s.map_truth, s.origin, m.frames_csv, dir);
    m.consistency = frame_consistency(m.frames_csv, s.map_truth, s.origin);
  }
  return m;
}

inline LocalizerOutcome localize_log(const StreetBaseline& s, const std::string& log, const std::string& map,
                                     const std::string& dir, const std::vector<std::string>& extra = {}) {
  LocalizerOutcome l;
  l.poses_csv = dir + "faulted-poses.csv";
  std::vector<std::string> argv = {bin("localizer"), "--map", map, "--log", log, "--config", sensor_config(),
                                   "--poses", l.poses_csv};
  argv.insert(argv.end(), extra.begin(), extra.end());
  l.run = run(argv);
  if (l.run.exited() && l.run.exit_code == 0) l.score = evaluate(s.loc_truth, s.origin, l.poses_csv, dir);
  return l;
}

inline void report(const std::string& name, const std::string& what) {
  std::printf("[ measured ] %s: %s\n", name.c_str(), what.c_str());
  std::fflush(stdout);
}

/// A map made despite a fault: a clean exit; RMSE within `rmse_margin_m` of the clean
/// map's and maximum within `max_margin_m` of its maximum; no frame off by more than
/// kMaxSigmas of its own stated uncertainty.
inline void expect_bounded_map(const std::string& name, const MapperOutcome& m, const StreetBaseline& s,
                               double rmse_margin_m, double max_margin_m) {
  expect_success(m.run);
  ASSERT_TRUE(m.score.ok) << m.score.error;
  report(name + " (map)", describe(m.score) + "; clean: " + describe(s.mapper));
  report(name + " (map consistency)", describe(m.consistency));
  EXPECT_LE(m.score.rmse_m, s.mapper.rmse_m + rmse_margin_m) << name;
  EXPECT_LE(m.score.max_m, s.mapper.max_m + max_margin_m) << name;
  EXPECT_GT(m.consistency.frames, 0) << name;
  EXPECT_LE(m.consistency.worst_sigmas, kMaxSigmas) << name << ": the map claims more than it has: "
                                                    << describe(m.consistency);
}

/// A localization despite a fault: a clean exit, a pose for at least `min_poses` scans,
/// RMSE and maximum within the margins of the clean localization's.
inline void expect_bounded_localization(const std::string& name, const LocalizerOutcome& l, const StreetBaseline& s,
                                        long min_poses, double rmse_margin_m, double max_margin_m) {
  expect_success(l.run);
  ASSERT_TRUE(l.score.ok) << l.score.error << "\n" << l.run.err;
  report(name + " (localization)", describe(l.score) + "; clean: " + describe(s.localizer));
  EXPECT_GE(l.score.poses, min_poses) << name;
  EXPECT_LE(l.score.rmse_m, s.localizer.rmse_m + rmse_margin_m) << name;
  EXPECT_LE(l.score.max_m, s.localizer.max_m + max_margin_m) << name;
}

}  // namespace umbra::faults
