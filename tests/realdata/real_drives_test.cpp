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
  const std::string origin = dataset((name.rfind("freiburg", 0) == 0 ? "freiburg-campus" : name) + ".origin");
  const std::string map = dir + name + ".map", frames = dir + name + "-frames.csv", poses = dir + name + "-loc.csv";

  const RunResult m = run({bin("mapper"), "--log", dataset(name + "-map.log.gz"), "--out", map, "--poses", frames,
                           "--no-picture", "--quiet"});
  expect_success(m);
  expect_within(name + " map", dataset(name + "-map.gt.tum"), origin, frames, dir, d.map_rmse_m, d.map_max_m);

  const RunResult l = run({bin("localizer"), "--map", map, "--log", dataset(name + "-loc.log.gz"), "--poses", poses});
  expect_success(l);
  const Score ls =
      expect_within(name + " localization", dataset(name + "-loc.gt.tum"), origin, poses, dir, d.loc_rmse_m, d.loc_max_m);
  EXPECT_GE(ls.matched, ls.poses * 9 / 10) << "too few poses fall within the ground truth's time span";
}

// Measured (2026-12-12): map 0.079 m RMSE / 0.24 m max; localization 0.078 / 0.22.
TEST(RealDrives, IntelMapAndLocalize) { map_and_localize({"intel", 0.12, 0.6, 0.12, 0.5}); }

// Measured (2026-12-12): map 0.50 m RMSE / 0.85 m max; localization 0.50 / 0.89.
TEST(RealDrives, FreiburgCampusMapAndLocalize) { map_and_localize({"freiburg-campus", 0.7, 2.0, 0.7, 1.5}); }

}  // namespace
}  // namespace umbra::faults
