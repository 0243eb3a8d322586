// Scans lost and scans out of order: dropped scans (every 5th; a 20 s laser gap),
// duplicated timestamps, reversed timestamps. Documented behaviour (io/carmen_reader.hpp):
// a message whose time does not increase over the previous one of its kind is dropped
// and counted; the programs go on. Expected: a bounded degradation of the map and the
// localization against the clean street drive, and the drops counted in the summary.
//
// Margins are set from the measured runs (seed 1, the street world as of this suite):
// dropping a single scan already moves the clean map's RMSE between 0.094 and 0.183 m
// (the clean map: 0.106 m), so no margin is smaller than 0.15 m unless the data the
// programs see is unchanged by the fault.
#include <gtest/gtest.h>

#include "faults/log_edits.hpp"
#include "faults/runs.hpp"

namespace umbra::faults {
namespace {

long loc_poses_expected(long scans) { return static_cast<long>(0.97 * static_cast<double>(scans)); }

// Measured: map RMSE 0.545 m, max 0.839 m (clean 0.106 / 0.233): five times the clean
// RMSE for a fifth of the scans, worth a look by the mapper's owner (reported);
// localization unchanged (0.105 / 0.223).
TEST(DroppedScans, EveryFifthScanRemoved) {
  const StreetBaseline& s = street();
  ASSERT_FALSE(HasFailure());
  const std::string dir = test_dir();
  write_lines(dir + "map.log.gz", drop_every_nth_scan(read_lines(s.map_log), 5));
  expect_bounded_map("every 5th scan dropped", map_log(s, dir + "map.log.gz", dir), s, 0.7, 1.0);
  const Lines loc = drop_every_nth_scan(read_lines(s.loc_log), 5);
  write_lines(dir + "loc.log.gz", loc);
  expect_bounded_localization("every 5th scan dropped", localize_log(s, dir + "loc.log.gz", s.map, dir), s,
                              loc_poses_expected(count_scans(loc)), 0.05, 0.3);
}

// No laser for 20 s (about 65 m of the drive, inside the GPS-blocked stretch) while
// odometry and GPS go on. The two halves of the map are tied by odometry only, so the
// map's error there is the odometry's over the gap (1 % scale error: ~0.65 m).
// Measured: map RMSE 0.687 m, max 1.535 m; localization 0.109 / 0.227 m (it coasts
// through the gap and re-matches at once).
TEST(DroppedScans, TwentySecondLaserGap) {
  const StreetBaseline& s = street();
  ASSERT_FALSE(HasFailure());
  const std::string dir = test_dir();
  write_lines(dir + "map.log.gz", drop_scans_between(read_lines(s.map_log), 200.0, 20.0));
  expect_bounded_map("20 s laser gap", map_log(s, dir + "map.log.gz", dir), s, 0.9, 2.0);
  const Lines loc = drop_scans_between(read_lines(s.loc_log), 200.0, 20.0);
  ASSERT_LT(count_scans(loc), s.loc_scans - 50);  // the gap is real
  write_lines(dir + "loc.log.gz", loc);
  expect_bounded_localization("20 s laser gap", localize_log(s, dir + "loc.log.gz", s.map, dir), s,
                              loc_poses_expected(count_scans(loc)), 0.05, 0.3);
}

// Every 7th scan written twice: the copies are dropped and counted, and the programs see
// exactly the clean drive. Measured: identical to the clean runs.
TEST(DuplicatedTimestamps, ExactCopiesAreDroppedAndCounted) {
  const StreetBaseline& s = street();
  ASSERT_FALSE(HasFailure());
  const std::string dir = test_dir();
  const Lines map_in = read_lines(s.map_log);
  write_lines(dir + "map.log.gz", duplicate_every_nth_scan(map_in, 7));
  const MapperOutcome m = map_log(s, dir + "map.log.gz", dir);
  expect_bounded_map("duplicated scans", m, s, 0.01, 0.01);
  EXPECT_EQ(count_before(m.run.err, "non-increasing time"), count_scans(map_in) / 7) << m.run.err;
  const Lines loc_in = read_lines(s.loc_log);
  write_lines(dir + "loc.log.gz", duplicate_every_nth_scan(loc_in, 7));
  const LocalizerOutcome l = localize_log(s, dir + "loc.log.gz", s.map, dir);
  expect_bounded_localization("duplicated scans", l, s, s.localizer.poses, 0.01, 0.01);
  EXPECT_EQ(count_before(l.run.err, "non-increasing time"), count_scans(loc_in) / 7) << l.run.err;
}

// After every 11th scan, the next scan's data stamped with this scan's time: the
// second scan of the pair is dropped (the reader keeps the first of equal times), the
// next one arrives as usual. Measured: identical to the clean runs.
TEST(DuplicatedTimestamps, TwoScansWithOneTimeKeepTheFirst) {
  const StreetBaseline& s = street();
  ASSERT_FALSE(HasFailure());
  const std::string dir = test_dir();
  const Lines map_in = read_lines(s.map_log);
  write_lines(dir + "map.log.gz", same_time_different_scan(map_in, 11));
  const MapperOutcome m = map_log(s, dir + "map.log.gz", dir);
  expect_bounded_map("two scans, one timestamp", m, s, 0.01, 0.01);
  EXPECT_EQ(count_before(m.run.err, "non-increasing time"), (count_scans(map_in) - 1) / 11) << m.run.err;
  write_lines(dir + "loc.log.gz", same_time_different_scan(read_lines(s.loc_log), 11));
  expect_bounded_localization("two scans, one timestamp", localize_log(s, dir + "loc.log.gz", s.map, dir), s,
                              s.localizer.poses, 0.01, 0.01);
}

// Every 13th scan stamped 5 s in the past: dropped and counted (about 8 % of the scans
// lost). Measured: map RMSE 0.188 m, max 0.450 m; localization 0.106 / 0.226 m.
TEST(ReversedTimestamps, ScansWithAnOlderTimeAreDroppedAndCounted) {
  const StreetBaseline& s = street();
  ASSERT_FALSE(HasFailure());
  const std::string dir = test_dir();
  const Lines map_in = read_lines(s.map_log);
  write_lines(dir + "map.log.gz", reverse_every_nth_scan_time(map_in, 13, 5.0));
  const MapperOutcome m = map_log(s, dir + "map.log.gz", dir);
  expect_bounded_map("reversed timestamps", m, s, 0.2, 0.4);
  EXPECT_EQ(count_before(m.run.err, "non-increasing time"), count_scans(map_in) / 13) << m.run.err;
  const Lines loc_in = read_lines(s.loc_log);
  write_lines(dir + "loc.log.gz", reverse_every_nth_scan_time(loc_in, 13, 5.0));
  const LocalizerOutcome l = localize_log(s, dir + "loc.log.gz", s.map, dir);
  const long kept = count_scans(loc_in) - count_scans(loc_in) / 13;
  expect_bounded_localization("reversed timestamps", l, s, loc_poses_expected(kept), 0.05, 0.3);
  EXPECT_EQ(count_before(l.run.err, "non-increasing time"), count_scans(loc_in) / 13) << l.run.err;
}

}  // namespace
}  // namespace umbra::faults
