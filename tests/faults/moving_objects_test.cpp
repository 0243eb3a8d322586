// Moving objects: the street world with pedestrians and cars on their own paths
// (config/worlds/street-movers.yaml: the same streets). Required by the issue: map and
// localization error no worse than 1.5 times the static street's.
//
// One seed is not a measurement here: the mapper's RMSE on the static street alone is
// 0.106, 0.611 and 0.229 m for seeds 1, 2, 3 (the localization error follows the map's),
// so a single-seed ratio says more about the noise draw than about the movers. The
// figures compared are therefore means over seeds 1-3, and the localizer's own
// robustness is measured apart: the movers' localization drive against the static map.
#include <gtest/gtest.h>

#include "faults/runs.hpp"

namespace umbra::faults {
namespace {

struct WorldRun {
  StreetBaseline drive;  ///< paths of this world's drive; scores of its map and localization
  Consistency consistency;
};

WorldRun run_world(const std::string& name, int seed, const std::string& root) {
  WorldRun w;
  const std::string dir = root + name + "-" + std::to_string(seed) + "/";
  fs::create_directories(dir);
  StreetBaseline& d = w.drive;
  d.dir = dir;
  d.map_log = dir + name + "-map.log.gz", d.loc_log = dir + name + "-loc.log.gz";
  d.map_truth = dir + name + "-map.gt.tum", d.loc_truth = dir + name + "-loc.gt.tum";
  d.origin = dir + name + ".origin";
  const RunResult sim = run({bin("simulate"), "--world", source("config/worlds/" + name + ".yaml"), "--out", dir,
                             "--seed", std::to_string(seed)});
  EXPECT_EQ(sim.exit_code, 0) << name << " seed " << seed << ": " << sim.describe() << "\n" << sim.err;
  if (sim.exit_code != 0) return w;
  const MapperOutcome m = map_log(d, d.map_log, dir);
  expect_success(m.run);
  d.map = m.map, d.mapper = m.score, w.consistency = m.consistency;
  const LocalizerOutcome l = localize_log(d, d.loc_log, d.map, dir);
  expect_success(l.run);
  d.localizer = l.score;
  report(name + " seed " + std::to_string(seed), "map " + describe(d.mapper) + "; localization " + describe(d.localizer));
  return w;
}

TEST(MovingObjects, StreetWithMoversWithinOneAndAHalfTimesTheStaticError) {
  if (!fs::exists(source("config/worlds/street-movers.yaml"))) GTEST_SKIP() << "config/worlds/street-movers.yaml is missing";
  const StreetBaseline& s = street();
  ASSERT_FALSE(HasFailure());
  const std::string root = test_dir();
  double map_static = 0, map_movers = 0, loc_static = 0, loc_movers = 0;
  for (int seed = 1; seed <= 3; ++seed) {
    WorldRun st;
    if (seed == 1)
      st.drive = s;  // the static street, seed 1, is the suite's baseline
    else
      st = run_world("street", seed, root);
    const WorldRun mv = run_world("street-movers", seed, root);
    ASSERT_FALSE(HasFailure());
    ASSERT_TRUE(st.drive.mapper.ok && st.drive.localizer.ok && mv.drive.mapper.ok && mv.drive.localizer.ok);
    EXPECT_LE(mv.consistency.worst_sigmas, kMaxSigmas) << "seed " << seed << ": " << describe(mv.consistency);
    EXPECT_GE(mv.drive.localizer.poses, st.drive.localizer.poses - 20) << "seed " << seed;
    map_static += st.drive.mapper.rmse_m / 3, map_movers += mv.drive.mapper.rmse_m / 3;
    loc_static += st.drive.localizer.rmse_m / 3, loc_movers += mv.drive.localizer.rmse_m / 3;
  }
  char buf[200];
  std::snprintf(buf, sizeof buf, "mean RMSE over seeds 1-3: map %.3f m (static %.3f m, ratio %.2f), localization %.3f m "
                "(static %.3f m, ratio %.2f)", map_movers, map_static, map_movers / map_static, loc_movers, loc_static,
                loc_movers / loc_static);
  report("moving objects", buf);
  EXPECT_LE(map_movers, 1.5 * map_static);
  EXPECT_LE(loc_movers, 1.5 * loc_static);

  // The localizer alone: the movers' drive (seed 1) in the clean static map.
  const std::string dir = root + "movers-in-static-map/";
  fs::create_directories(dir);
  StreetBaseline movers = s;
  movers.loc_truth = root + "street-movers-1/street-movers-loc.gt.tum";
  movers.origin = root + "street-movers-1/street-movers.origin";
  const LocalizerOutcome l = localize_log(movers, root + "street-movers-1/street-movers-loc.log.gz", s.map, dir);
  expect_success(l.run);
  ASSERT_TRUE(l.score.ok) << l.score.error;
  report("moving objects, localization in the static map", describe(l.score) + "; static drive: " + describe(s.localizer));
  EXPECT_LE(l.score.rmse_m, 1.5 * s.localizer.rmse_m);
  EXPECT_LE(l.score.max_m, 1.5 * s.localizer.max_m);
}

}  // namespace
}  // namespace umbra::faults
