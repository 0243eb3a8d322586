// Real-data regression (CTest label `realdata`): the mapper on each mapping drive of
// ../shared/datasets and the localizer on the matching localization drive in that map,
// both scored by the evaluate program against the drives' ground truth, no alignment.
// The bounds sit above what was measured (noted per case) with room for run-to-run
// change but far below a broken stage (dead reckoning is metres off). Skips with a
// message when the datasets folder is absent.
#include <gtest/gtest.h>

#include <string>

#include "faults/fault_support.hpp"

namespace umbra::faults {
namespace {

struct Drive {
  const char* name;
  double map_rmse_m, map_max_m;  ///< bounds on the mapper's frames
  double loc_rmse_m, loc_max_m;  ///< bounds on the localizer in the mapper's map
};

std::string dataset(const std::string& file) { return std::string(UMBRA_DATASETS) + "/" + file; }

/// Scores `poses` against `truth` and checks the bounds; prints what was measured.
Score expect_within(const std::string& what, const std::string& truth, const std::string& origin,
                    const std::string& poses, const std::string& dir, double rmse_m, double max_m) {
  const Score s = evaluate(truth, origin, poses, dir);
  EXPECT_TRUE(s.ok) << what << ": " << s.error;
  std::printf("[ measured ] %s: %s\n", what.c_str(), describe(s).c_str());
  EXPECT_LE(s.rmse_m, rmse_m) << what;
  EXPECT_LE(s.max_m, max_m) << what;
  return s;
}

void map_and_localize(const Drive& d) {
  const std::string name = d.name;
  if (!fs::exists(dataset(name + "-map.log.gz")) || !fs::exists(dataset(name + "-loc.log.gz")))
    GTEST_SKIP() << "no " << name << " drives in " << UMBRA_DATASETS << " (the real-data regression needs them)";
  const std::string dir = test_dir();
  const std::string origin = dataset(name + ".origin");
  const std::string map = dir + name + ".map", frames = dir + name + "-frames.csv", poses = dir + name + "-loc.csv";

  const RunResult m = run({bin("mapper"), "--log", dataset(name + "-map.log.gz"), "--out", map, "--poses", frames,
                           "--no-picture", "--quiet"});
  expect_success(m);
  // The registrations agree with the scan adjustment on every shared drive (median d2 3-9
  // against the limit of 11): an undo here means the adjustment broke, or the limit moved.
  EXPECT_NE(m.err.find("adjusted map kept"), std::string::npos) << name << ": " << m.err;
  expect_within(name + " map", dataset(name + "-map.gt.tum"), origin, frames, dir, d.map_rmse_m, d.map_max_m);

  const RunResult l = run({bin("localizer"), "--map", map, "--log", dataset(name + "-loc.log.gz"), "--poses", poses});
  expect_success(l);
  const Score ls =
      expect_within(name + " localization", dataset(name + "-loc.gt.tum"), origin, poses, dir, d.loc_rmse_m, d.loc_max_m);
  EXPECT_GE(ls.matched, ls.poses * 9 / 10) << "too few poses fall within the ground truth's time span";
}

// One default configuration for every drive. Measured (2026-12-18, map RMSE / max;
// localization RMSE / max in that map); the bounds leave room for the run-to-run spread
// of loop-closure decisions, not for a broken stage.
// intel: 0.077 / 0.24; 0.085 / 0.33 (2026-12-12: 0.079 / 0.24; 0.078 / 0.22).
TEST(RealDrives, IntelMapAndLocalize) { map_and_localize({"intel", 0.12, 0.6, 0.12, 0.6}); }

// freiburg-campus: 0.72 / 1.51; 0.73 / 1.44 (2026-12-12: 0.50 / 0.85; 0.50 / 0.89): the
// new front end and the foliage test that keeps indoor clutter cost this outdoor drive;
// see the issue notes.
TEST(RealDrives, FreiburgCampusMapAndLocalize) { map_and_localize({"freiburg-campus", 0.9, 2.2, 0.9, 2.2}); }

// acapulco: 0.21 / 0.54; 0.35 / 1.76 (2026-12-12: 0.89 / 2.30; 1.20 / 5.84).
TEST(RealDrives, AcapulcoMapAndLocalize) { map_and_localize({"acapulco", 0.4, 1.2, 0.6, 3.0}); }

// edmonton: 0.17 / 0.33; 0.17 / 0.34 (2026-12-12: 0.70 / 1.79; 0.65 / 1.54).
TEST(RealDrives, EdmontonMapAndLocalize) { map_and_localize({"edmonton", 0.35, 0.8, 0.35, 0.8}); }

// fhw: 0.12 / 0.34; 0.12 / 0.34 (2026-12-12: 0.12 / 0.35; 0.13 / 0.34).
TEST(RealDrives, FhwMapAndLocalize) { map_and_localize({"fhw", 0.2, 0.6, 0.2, 0.6}); }

// freiburg-101: 0.043 / 0.12; 0.042 / 0.10 (2026-12-12: 0.045 / 0.12; 0.041 / 0.10).
TEST(RealDrives, Freiburg101MapAndLocalize) { map_and_localize({"freiburg-101", 0.08, 0.25, 0.08, 0.25}); }

// The same recordings with about three times worse odometry.
// acapulco-severe: 0.34 / 1.25; 0.37 / 0.95 (2026-12-12: 3.33 / 6.38; 3.02 / 6.50).
TEST(RealDrives, AcapulcoSevereMapAndLocalize) { map_and_localize({"acapulco-severe", 0.6, 2.0, 0.7, 2.5}); }
// edmonton-severe: 0.29 / 0.65; 0.32 / 0.74 (2026-12-12: 1.02 / 1.85; 2.20 / 7.42).
TEST(RealDrives, EdmontonSevereMapAndLocalize) { map_and_localize({"edmonton-severe", 0.5, 1.2, 0.6, 1.5}); }
// fhw-severe: 0.16 / 0.42; 0.21 / 0.56 (2026-12-12: 0.41 / 1.12; 0.43 / 1.20).
TEST(RealDrives, FhwSevereMapAndLocalize) { map_and_localize({"fhw-severe", 0.3, 0.8, 0.35, 1.0}); }

}  // namespace
}  // namespace umbra::faults
