// GPS faults: which fixes they cover, the codes and errors they write, and that they
// never shift the nominal noise.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstring>

#include "sim/drive.hpp"
#include "sim/gps_model.hpp"
#include "sim/sim_test_util.hpp"

namespace umbra::sim {
namespace {

using test::bits;
GpsFixPlace place(std::size_t index, double s_m, double t_s) {
  GpsFixPlace p;
  p.index = index;
  p.count = 10;
  p.s_m = s_m;
  p.path_length_m = 100.0;
  p.t_s = t_s;
  p.duration_s = 30.0;
  p.window_open = true;
  return p;
}

TEST(GpsFaultSpan, FixesArcLengthAndTimeWithBoundsFromTheEnd) {
  GpsFaultSpan fixes;
  fixes.by = GpsFaultSpan::By::kFixes;
  fixes.fixes = {2, -1};
  EXPECT_TRUE(gps_fault_covers(fixes, place(2, 0.0, 0.0)));
  EXPECT_TRUE(gps_fault_covers(fixes, place(9, 0.0, 0.0)));  // -1: the last of 10
  EXPECT_FALSE(gps_fault_covers(fixes, place(3, 0.0, 0.0)));
  EXPECT_FALSE(gps_fault_covers(fixes, place(8, 0.0, 0.0)));

  GpsFaultSpan arc;  // [10, 20] m, inclusive
  arc.from = 10.0, arc.to = 20.0;
  EXPECT_FALSE(gps_fault_covers(arc, place(0, 9.99, 0.0)));
  EXPECT_TRUE(gps_fault_covers(arc, place(0, 10.0, 0.0)));
  EXPECT_TRUE(gps_fault_covers(arc, place(0, 20.0, 0.0)));
  EXPECT_FALSE(gps_fault_covers(arc, place(0, 20.01, 0.0)));
  GpsFaultSpan exit;  // the last 15 m of the 100 m path
  exit.from = -15.0;
  EXPECT_FALSE(gps_fault_covers(exit, place(0, 84.9, 0.0)));
  EXPECT_TRUE(gps_fault_covers(exit, place(0, 85.0, 0.0)));
  EXPECT_TRUE(gps_fault_covers(exit, place(0, 100.0, 0.0)));

  GpsFaultSpan time;  // from 5 s after the start to 5 s before the end (30 s)
  time.by = GpsFaultSpan::By::kTime;
  time.from = 5.0, time.to = -5.0;
  EXPECT_FALSE(gps_fault_covers(time, place(0, 0.0, 4.9)));
  EXPECT_TRUE(gps_fault_covers(time, place(0, 0.0, 5.0)));
  EXPECT_TRUE(gps_fault_covers(time, place(0, 0.0, 25.0)));
  EXPECT_FALSE(gps_fault_covers(time, place(0, 0.0, 25.1)));
}

GpsFault fault(GpsFaultKind kind, double from_m, double to_m) {
  GpsFault f;
  f.kind = kind;
  f.span.from = from_m, f.span.to = to_m;
  return f;
}

TEST(GpsFaultPlan, TheLastCoveringFaultDecides) {
  NoiseStream noise(1, 0, NoiseSource::kGpsFault);
  GpsFault dropout;
  dropout.kind = GpsFaultKind::kDropout;
  dropout.span.by = GpsFaultSpan::By::kFixes;
  dropout.span.fixes = {3};
  const GpsFaultPlan plan({fault(GpsFaultKind::kFloat, 0.0, 50.0), dropout}, noise);
  EXPECT_EQ(plan.condition(place(3, 30.0, 3.0)).state, GpsCondition::State::kDropout);
  EXPECT_EQ(plan.condition(place(2, 20.0, 2.0)).state, GpsCondition::State::kFloat);
  GpsFixPlace later = place(6, 60.0, 6.0);
  EXPECT_EQ(plan.condition(later).state, GpsCondition::State::kFix);
  later.window_open = false;
  EXPECT_EQ(plan.condition(later).state, GpsCondition::State::kBlocked);
  // Faults that make no sense.
  GpsFault jump = fault(GpsFaultKind::kMultipath, 0.0, 10.0);
  jump.offset_m = 0.0;
  EXPECT_THROW(GpsFaultPlan({jump}, noise), std::invalid_argument);
  GpsFault none = dropout;
  none.span.fixes.clear();
  EXPECT_THROW(GpsFaultPlan({none}, noise), std::invalid_argument);
}

const geo::LocalFrame kFrame(GeodeticPoint{31.0, 121.4, 10.0});

Eigen::Vector3d error_of(const GpsFix& f, const Eigen::Vector2d& truth) {
  return kFrame.to_enu({f.latitude_deg, f.longitude_deg, f.altitude_m}) - Eigen::Vector3d(truth.x(), truth.y(), 0.0);
}

TEST(GpsFix, FloatReportsQualityFiveWithItsOwnNoise) {
  GpsConfig c;  // nominal: 2 cm
  NoiseStream noise(9, 0, NoiseSource::kGps), faults(9, 0, NoiseSource::kGpsFault);
  GpsCondition fl;
  fl.state = GpsCondition::State::kFloat;
  fl.reported = {5, 9, 1.6};
  fl.sigma_horizontal_m = 0.5;
  fl.sigma_vertical_m = 0.8;
  double e2 = 0.0, n2 = 0.0, u2 = 0.0;
  const int n = 4000;
  const Eigen::Vector2d truth(100.0, 200.0);
  for (int k = 0; k < n; ++k) {
    const GpsFix f = make_gps_fix(k, truth, fl, c, kFrame, noise, &faults);
    ASSERT_EQ(f.quality, 5);
    ASSERT_EQ(f.satellites, 9);
    ASSERT_NEAR(f.hdop, 1.6, 1e-12);
    const Eigen::Vector3d e = error_of(f, truth);
    e2 += e.x() * e.x(), n2 += e.y() * e.y(), u2 += e.z() * e.z();
  }
  // Sample sigma of 4000 normals: within ~1.1% at one sigma.
  EXPECT_NEAR(std::sqrt(e2 / n), 0.5, 0.03);
  EXPECT_NEAR(std::sqrt(n2 / n), 0.5, 0.03);
  EXPECT_NEAR(std::sqrt(u2 / n), 0.8, 0.05);
  EXPECT_THROW(make_gps_fix(0.0, truth, fl, c, kFrame, noise, nullptr), std::invalid_argument);
}

TEST(GpsFix, MultipathJumpsByTheOffsetWithAGoodLookingFix) {
  GpsConfig c;
  c.sigma_horizontal_m = 0.0;  // so the error is the jump alone
  c.sigma_vertical_m = 0.0;
  NoiseStream noise(3, 0, NoiseSource::kGps), faults(3, 0, NoiseSource::kGpsFault);
  GpsFault configured = fault(GpsFaultKind::kMultipath, 0.0, 1e9);
  configured.offset_m = 35.0;
  configured.direction_rad = deg_to_rad(135.0);
  const GpsFaultPlan plan({configured}, faults);
  const GpsCondition jump = plan.condition(place(0, 5.0, 0.0));
  ASSERT_EQ(jump.state, GpsCondition::State::kMultipath);
  const Eigen::Vector2d truth(-30.0, 40.0);
  const GpsFix f = make_gps_fix(1.0, truth, jump, c, kFrame, noise, &faults);
  EXPECT_EQ(f.quality, 4);  // what a good fix says
  EXPECT_EQ(f.satellites, 12);
  EXPECT_NEAR(f.hdop, 0.8, 1e-12);
  const Eigen::Vector3d e = error_of(f, truth);
  EXPECT_NEAR(e.x(), -35.0 * std::sqrt(0.5), 1e-6);
  EXPECT_NEAR(e.y(), 35.0 * std::sqrt(0.5), 1e-6);
  // Drawn directions: exactly the offset long, the same for every fix of the fault,
  // the same for a seed, another for another seed.
  GpsFault drawn = fault(GpsFaultKind::kMultipath, 0.0, 1e9);
  drawn.offset_m = 20.0;
  NoiseStream seed_a(3, 0, NoiseSource::kGpsFault), seed_a2(3, 0, NoiseSource::kGpsFault),
      seed_b(4, 0, NoiseSource::kGpsFault);
  const GpsFaultPlan a({drawn, drawn}, seed_a), a2({drawn, drawn}, seed_a2), b({drawn, drawn}, seed_b);
  const Eigen::Vector2d ja = a.condition(place(0, 1.0, 0.0)).jump_m;
  EXPECT_NEAR(ja.norm(), 20.0, 1e-12);
  EXPECT_LT((ja - a.condition(place(7, 70.0, 7.0)).jump_m).norm(), 1e-12);
  EXPECT_LT((ja - a2.condition(place(0, 1.0, 0.0)).jump_m).norm(), 1e-12);
  EXPECT_GT((ja - b.condition(place(0, 1.0, 0.0)).jump_m).norm(), 1e-3);
  // With the nominal noise on top the error stays within a few sigma of the offset.
  GpsConfig noisy;
  const GpsFix g = make_gps_fix(2.0, truth, a.condition(place(0, 1.0, 0.0)), noisy, kFrame, noise, &faults);
  EXPECT_NEAR(error_of(g, truth).head<2>().norm(), 20.0, 5.0 * 0.02 * std::sqrt(2.0));
}

TEST(GpsFix, DropoutHasNoPosition) {
  GpsConfig c;
  NoiseStream noise(3, 0, NoiseSource::kGps), faults(3, 0, NoiseSource::kGpsFault);
  GpsCondition out;
  out.state = GpsCondition::State::kDropout;
  const GpsFix f = make_gps_fix(5.0, {10.0, 10.0}, out, c, kFrame, noise, &faults);
  EXPECT_EQ(f.quality, 0);
  EXPECT_EQ(f.satellites, 2);
  EXPECT_NEAR(f.hdop, 99.9, 1e-12);
  EXPECT_NEAR(f.latitude_deg, 0.0, 1e-15);
  EXPECT_NEAR(f.longitude_deg, 0.0, 1e-15);
  EXPECT_NEAR(f.timestamp_s, 5.0, 1e-12);
}

World walls() {
  World w;
  w.origin = {48.0, 11.0, 500.0};
  w.polygons.push_back({{{-20.0, 10.0}, {230.0, 10.0}}, false});
  w.polygons.push_back({{{-20.0, -10.0}, {230.0, -10.0}}, false});
  return w;
}

DriveScenario drive(std::vector<GpsFault> faults) {
  DriveScenario s;
  s.path.waypoints = {{0.0, 0.0}, {200.0, 0.0}};
  s.speed_profile = {{0.0, 4.0}};  // a fix every 4 m: s = 0, 4, ..., 200
  s.laser_rate_hz = 1.0;
  s.gps_windows = {15.0, 15.0};
  s.gps_faults = std::move(faults);
  return s;
}

TEST(DriveGps, FaultIntervalsCodesAndCountsInADrive) {
  GpsFault entry_jump;
  entry_jump.kind = GpsFaultKind::kMultipath;
  entry_jump.span.by = GpsFaultSpan::By::kFixes;
  entry_jump.span.fixes = {1};
  entry_jump.offset_m = 30.0;
  GpsFault exit_dropout = fault(GpsFaultKind::kDropout, -15.0, std::numeric_limits<double>::infinity());
  GpsFault middle_float = fault(GpsFaultKind::kFloat, 100.0, 120.0);
  const SimulatedDrive nominal = simulate_drive(walls(), drive({}), 7);
  const SimulatedDrive faulty = simulate_drive(walls(), drive({entry_jump, exit_dropout, middle_float}), 7);
  ASSERT_EQ(faulty.drive.gps.size(), 51u);  // 200 m at 4 m/s, 1 Hz, both ends
  ASSERT_EQ(nominal.drive.gps.size(), 51u);
  const geo::LocalFrame frame(walls().origin);
  std::size_t floats = 0;
  for (std::size_t k = 0; k < 51; ++k) {
    const double s = 4.0 * static_cast<double>(k);
    const GpsFix& f = faulty.drive.gps[k];
    const GpsFix& n = nominal.drive.gps[k];
    const Eigen::Vector3d e = frame.to_enu({f.latitude_deg, f.longitude_deg, f.altitude_m}) - Eigen::Vector3d(s, 0.0, 0.0);
    if (k == 1) {  // s = 4: in the entry window, jumped
      EXPECT_EQ(f.quality, 4);
      EXPECT_NEAR(e.head<2>().norm(), 30.0, 0.15);
    } else if (s >= 185.0) {  // exit window: dropped out
      EXPECT_EQ(f.quality, 0) << k;
      EXPECT_NEAR(f.latitude_deg, 0.0, 1e-15);
      EXPECT_EQ(n.quality, 4) << k;
    } else if (s >= 100.0 && s <= 120.0) {  // float where the nominal receiver has none
      EXPECT_EQ(f.quality, 5) << k;
      EXPECT_EQ(n.quality, 0) << k;
      ++floats;
    } else {  // untouched: the very same fix, bit for bit
      EXPECT_EQ(f.quality, n.quality) << k;
      EXPECT_EQ(bits(f.latitude_deg), bits(n.latitude_deg)) << k;
      EXPECT_EQ(bits(f.longitude_deg), bits(n.longitude_deg)) << k;
    }
  }
  EXPECT_EQ(floats, 6u);  // s = 100, 104, ..., 120
  const DriveStats& st = faulty.stats;
  EXPECT_EQ(st.gps_multipath, 1u);
  EXPECT_EQ(st.gps_float, 6u);
  EXPECT_EQ(st.gps_dropout, 4u);  // s = 188, 192, 196, 200
  EXPECT_EQ(st.gps_good, 3u);     // s = 0, 8, 12
  EXPECT_EQ(st.gps_good + st.gps_float + st.gps_multipath + st.gps_dropout + st.gps_blocked, st.gps_fixes);
  EXPECT_EQ(nominal.stats.gps_good, 8u);
  // The scans and the odometry do not notice.
  for (std::size_t i = 0; i < faulty.drive.scans.size(); ++i) {
    ASSERT_EQ(faulty.drive.scans[i].ranges_m, nominal.drive.scans[i].ranges_m);
    ASSERT_EQ(bits(faulty.drive.odometry[i].pose.x), bits(nominal.drive.odometry[i].pose.x));
  }
}

}  // namespace
}  // namespace umbra::sim
