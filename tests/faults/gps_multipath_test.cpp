// GPS multipath at the entry or the exit of the blocked stretch: fixes moved by 10-50 m
// that still say quality 4 (RTK fixed), as under the buildings of a street canyon
// (Yang et al. 2011 anchor the map at exactly these fixes). Expected: the mapper
// rejects them (its summary counts "rejected as multipath") and the map stays within a
// bounded distance of the clean one; the localizer starts and localizes as usual or
// refuses with a clear error, never a silent empty run.
#include <gtest/gtest.h>

#include "faults/log_edits.hpp"
#include "faults/runs.hpp"

namespace umbra::faults {
namespace {

struct Jump {
  long fix;  ///< index among the good fixes; negative counts from the last
  double east_m, north_m;
};

Lines with_jumps(const Lines& in, const std::vector<Jump>& jumps) {
  Lines out = in;
  const std::vector<std::size_t> good = good_fix_lines(in);
  for (const Jump& j : jumps) {
    const long k = j.fix >= 0 ? j.fix : static_cast<long>(good.size()) + j.fix;
    const std::size_t i = good.at(static_cast<std::size_t>(k));
    out[i] = shift_fix(out[i], j.east_m, j.north_m);
  }
  return out;
}

// The edit itself: moves a fix by the stated metres and nothing else.
TEST(GpsMultipath, ShiftMovesTheFixByTheStatedMetres) {
  const std::string line =
      "NMEAGGA 0 000140.000 3112.02904 N 12125.85686 E 4 12 0.8 13.944 13.944 0 0 0 100.000000 umbra 100.000000";
  const std::string moved = shift_fix(line, 30.0, -40.0);
  const auto a = split(line), b = split(moved);
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    if (i != 3 && i != 5) {
      EXPECT_EQ(a[i], b[i]) << i;
    }
  }
  const GeodeticPoint p{nmea_to_degrees(a[3], a[4]), nmea_to_degrees(a[5], a[6]), 0.0};
  const GeodeticPoint q{nmea_to_degrees(b[3], b[4]), nmea_to_degrees(b[5], b[6]), 0.0};
  const Eigen::Vector3d enu = geo::LocalFrame(p).to_enu(q);
  EXPECT_NEAR(enu.x(), 30.0, 0.02);  // 1e-5 minute ~ 1.9 cm of resolution in the log
  EXPECT_NEAR(enu.y(), -40.0, 0.02);
}

struct MapperCase {
  const char* name;
  std::vector<Jump> jumps;
};

// Measured (clean 0.106 / 0.233 m): entry 0.105 / 0.223, exit 0.110 / 0.247, both
// 0.163 / 0.357 m; every moved fix rejected.
TEST(GpsMultipath, MapperRejectsJumpsAtEntryAndExit) {
  const StreetBaseline& s = street();
  ASSERT_FALSE(HasFailure());
  const Lines clean = read_lines(s.map_log);
  ASSERT_GE(good_fix_lines(clean).size(), 8u);
  const std::string root = test_dir();
  for (const MapperCase& c : {MapperCase{"entry", {{2, 25.0, 0.0}, {3, 0.0, -40.0}}},
                              MapperCase{"exit", {{-2, -15.0, 30.0}}},
                              MapperCase{"entry and exit", {{1, 10.0, 10.0}, {-1, 0.0, 50.0}}}}) {
    SCOPED_TRACE(c.name);
    const std::string dir = root + c.name + "/";
    fs::create_directories(dir);
    write_lines(dir + "map.log.gz", with_jumps(clean, c.jumps));
    const MapperOutcome m = map_log(s, dir + "map.log.gz", dir);
    expect_bounded_map(std::string("multipath at ") + c.name, m, s, 0.15, 0.25);
    EXPECT_EQ(count_before(m.run.err, "rejected as multipath"), static_cast<long>(c.jumps.size())) << m.run.err;
  }
}

// The localizer only uses GPS to start; a jump at the exit changes nothing.
// Measured: as clean (0.106 / 0.227 m).
TEST(GpsMultipath, LocalizerIgnoresAJumpAtTheExit) {
  const StreetBaseline& s = street();
  ASSERT_FALSE(HasFailure());
  const std::string dir = test_dir();
  write_lines(dir + "loc.log.gz", with_jumps(read_lines(s.loc_log), {{-1, -30.0, 10.0}}));
  expect_bounded_localization("multipath at the exit", localize_log(s, dir + "loc.log.gz", s.map, dir), s,
                              s.localizer.poses - 2, 0.05, 0.3);
}

// One fix among the first few moved by 20 m: the start's consensus fit
// (GpsInitConfig::outlier_m) leaves it out and the localizer starts as on the clean log.
// Before that fit, the outlier pushed the fit RMS over max_rms_m for good and the
// localizer exited 0 with no pose at all. A clear refusal (exit 2) would also pass.
TEST(GpsMultipath, LocalizerStartsDespiteAJumpAtTheEntry) {
  const StreetBaseline& s = street();
  ASSERT_FALSE(HasFailure());
  const std::string dir = test_dir();
  write_lines(dir + "loc.log.gz", with_jumps(read_lines(s.loc_log), {{1, 20.0, 0.0}}));
  const LocalizerOutcome l = localize_log(s, dir + "loc.log.gz", s.map, dir);
  EXPECT_TRUE(l.run.exited()) << l.run.describe();
  if (l.run.exit_code == 2) {  // a clear refusal is acceptable
    expect_clear_error(l.run, "localizer", dir + "loc.log.gz");
    return;
  }
  EXPECT_NE(l.run.err.find("1 left out as outliers"), std::string::npos) << l.run.err;
  expect_bounded_localization("multipath at the entry", l, s, s.localizer.poses - 20, 0.1, 0.5);
}

}  // namespace
}  // namespace umbra::faults
