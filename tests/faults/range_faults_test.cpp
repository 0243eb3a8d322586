// Ranges that are NaN, negative or all missing. Documented behaviour
// (io/carmen_reader.hpp): invalid ranges (NaN, negative, infinite) become NaN and are
// counted; the scan projection leaves them out; a scan with no returns has no points.
// The localizer does not match a scan with invalid beams (max_invalid_beam_ratio,
// default 0) and coasts on odometry instead. Expected: bounded degradation, the
// invalid values counted, a pose for every scan after the start.
#include <gtest/gtest.h>

#include "faults/log_edits.hpp"
#include "faults/runs.hpp"

namespace umbra::faults {
namespace {

/// The simulator's no-return value (config/worlds/street.yaml: 80 m + 1.91 m margin).
constexpr double kNoReturn_m = 81.91;

// Per 10 scans: one with 30 % NaN beams, one with 20 % negative beams, one with every
// beam missing. Measured: map RMSE 0.196 m, max 0.407 m (clean 0.106 / 0.233); the same
// fault with another random choice of beams (a prototype of this test) gave 0.566 /
// 1.019 m: the mapper is sensitive to which scans lose points, hence the margin.
// Localization 0.107 / 0.232 m, with 30 % of the scans coasting on odometry.
TEST(BadRanges, NanNegativeAndAllMissing) {
  const StreetBaseline& s = street();
  ASSERT_FALSE(HasFailure());
  const std::string dir = test_dir();
  RangeFaultCounts map_counts, loc_counts;
  write_lines(dir + "map.log.gz", range_faults(read_lines(s.map_log), kNoReturn_m, 3, &map_counts));
  ASSERT_GT(map_counts.bad_values, 1000);
  const MapperOutcome m = map_log(s, dir + "map.log.gz", dir);
  expect_bounded_map("NaN / negative / all-missing ranges", m, s, 0.5, 0.8);
  EXPECT_EQ(count_before(m.run.err, "invalid ranges"), map_counts.bad_values) << m.run.err;

  const Lines loc = range_faults(read_lines(s.loc_log), kNoReturn_m, 4, &loc_counts);
  write_lines(dir + "loc.log.gz", loc);
  const LocalizerOutcome l = localize_log(s, dir + "loc.log.gz", s.map, dir);
  expect_bounded_localization("NaN / negative / all-missing ranges", l, s, s.localizer.poses - 2, 0.05, 0.3);
  report("NaN / negative / all-missing ranges (scans)",
         std::to_string(loc_counts.nan_scans) + " with NaN, " + std::to_string(loc_counts.negative_scans) +
             " with negative, " + std::to_string(loc_counts.all_missing_scans) + " all missing of " +
             std::to_string(count_scans(loc)));
}

// Ten seconds (about 30 scans, 33 m) with every beam at the no-return value, as a laser
// blinded or looking at open sky: the localizer coasts, then re-acquires. Measured:
// RMSE 0.110 m, max 0.278 m (clean 0.106 / 0.227).
TEST(BadRanges, TenBlindSeconds) {
  const StreetBaseline& s = street();
  ASSERT_FALSE(HasFailure());
  const std::string dir = test_dir();
  Lines loc = read_lines(s.loc_log);
  long blinded = 0;
  for (auto& line : loc)
    if (is_scan(line) && timestamp_of(line) >= 250.0 && timestamp_of(line) < 260.0) {
      line = edit_ranges(line, [](std::size_t, std::string* r) { *r = "81.910"; });
      ++blinded;
    }
  ASSERT_GT(blinded, 20);
  write_lines(dir + "loc.log.gz", loc);
  expect_bounded_localization("10 s blind laser", localize_log(s, dir + "loc.log.gz", s.map, dir), s,
                              s.localizer.poses - 2, 0.05, 0.3);
}

}  // namespace
}  // namespace umbra::faults
