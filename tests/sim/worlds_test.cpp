// The shipped worlds (config/worlds/): each loads, simulates and has the property it
// was made for: a tunnel that leaves the along-axis position unconstrained, a car
// park under a deck, a closed city loop driven round more than once, the street with
// movers (static geometry and drives exactly street.yaml's) and with GPS faults, a long
// route with a GPS window every 5 km.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <map>
#include <string>
#include <vector>

#include "io/world_file.hpp"
#include "sim/drive.hpp"
#include "sim/movers.hpp"
#include "sim/raycast.hpp"
#include "sim/sim_test_util.hpp"

namespace umbra::sim {
namespace {

struct Simulated {
  SimulationSpec spec;
  SimulatedDrive map, loc;
};

/// Each world simulated once (seed 1) for all the tests below.
const Simulated& world(const std::string& name) {
  static std::map<std::string, Simulated> cache;
  auto it = cache.find(name);
  if (it == cache.end()) {
    Simulated s;
    s.spec = io::read_world_file(std::string(UMBRA_SOURCE_DIR) + "/config/worlds/" + name + ".yaml");
    s.map = simulate_drive(s.spec.world, s.spec.map_drive, 1);
    s.loc = simulate_drive(s.spec.world, s.spec.loc_drive, 1);
    it = cache.emplace(name, std::move(s)).first;
  }
  return it->second;
}

using test::bits;
/// The ground-truth pose at a GPS fix's time (scans and fixes share t = 0).
const Pose2& truth_at(const SimulatedDrive& d, double timestamp_s) {
  std::size_t best = 0;
  for (std::size_t i = 0; i < d.ground_truth.size(); ++i)
    if (std::abs(d.ground_truth[i].timestamp_s - timestamp_s) < std::abs(d.ground_truth[best].timestamp_s - timestamp_s))
      best = i;
  return d.ground_truth[best].pose;
}

void expect_consistent(const SimulatedDrive& d, const DriveScenario& sc) {
  EXPECT_EQ(d.drive.scans.size(), d.ground_truth.size());
  EXPECT_EQ(d.stats.scans, static_cast<std::size_t>(std::floor(d.stats.duration_s * sc.laser_rate_hz + 1e-6)) + 1);
  EXPECT_EQ(d.stats.gps_fixes, d.drive.gps.size());
  EXPECT_EQ(d.stats.gps_good + d.stats.gps_float + d.stats.gps_multipath + d.stats.gps_dropout + d.stats.gps_blocked,
            d.stats.gps_fixes);
  EXPECT_EQ(d.drive.gps.front().quality, 4) << sc.name << ": GPS at the entry";
  EXPECT_EQ(d.drive.gps.back().quality, sc.name == "map" ? 4 : 0) << sc.name << ": GPS at the exit";
}

TEST(Worlds, TunnelIsLongStraightAndBlocksGpsInside) {
  const Simulated& t = world("tunnel");
  expect_consistent(t.map, t.spec.map_drive);
  expect_consistent(t.loc, t.spec.loc_drive);
  EXPECT_NEAR(t.map.stats.path_length_m, 800.0, 1.0);
  EXPECT_NEAR(t.loc.stats.path_length_m, 800.0, 1.0);
  std::size_t inside = 0;
  for (const GpsFix& f : t.map.drive.gps) {
    const Pose2& p = truth_at(t.map, f.timestamp_s);
    if (p.x < -5.0 || p.x > 405.0) continue;
    EXPECT_EQ(f.quality, 0) << "fix at x = " << p.x;
    ++inside;
  }
  EXPECT_GT(inside, 90u);  // 400 m at 4 m/s
}

TEST(Worlds, TunnelLeavesTheAlongAxisPositionUnconstrained) {
  // Between the lamp niches nothing within the laser's 80 m breaks the two walls:
  // every beam that returns hits a wall parallel to the axis (x), so the scan fixes
  // y and the heading but not x. Near a niche (positive control) some beams hit its
  // sides, across the axis.
  const Simulated& t = world("tunnel");
  const Raycaster rc(t.spec.world);
  std::size_t degenerate = 0, control = 0, control_across = 0;
  for (const TimedPose& g : t.map.ground_truth) {
    const Pose2 laser = g.pose.compose(t.spec.map_drive.mounting.laser_in_robot);
    const bool blind = (laser.x > 80.0 && laser.x < 140.0) || (laser.x > 230.0 && laser.x < 290.0);
    const bool near_niche = laser.x > 50.0 && laser.x < 74.0;
    if (!blind && !near_niche) continue;
    std::size_t across = 0, hits = 0;
    for (int i = 0; i <= 360; ++i) {
      const double a = laser.heading + deg_to_rad(-90.0 + 0.5 * i);
      const RayHit h = rc.cast(laser.translation(), direction_of(a), 80.0);
      if (!h.hit) continue;
      ++hits;
      ASSERT_EQ(h.surface, RayHit::Surface::kSegment);
      const Segment& s = rc.segments()[h.index];
      across += std::abs(s.a.y() - s.b.y()) > 1e-9;
    }
    EXPECT_GT(hits, 300u);
    if (blind) {
      EXPECT_EQ(across, 0u) << "scan at x = " << laser.x;
      ++degenerate;
    } else {
      ++control;
      control_across += across > 0;
    }
  }
  EXPECT_GT(degenerate, 80u);  // 120 m at 4 m/s, 3 Hz
  EXPECT_GT(control, 10u);
  EXPECT_GT(control_across, control / 2);
}

TEST(Worlds, CarParkHasPillarsCarsAndNoGpsUnderTheDeck) {
  const Simulated& c = world("carpark");
  expect_consistent(c.map, c.spec.map_drive);
  expect_consistent(c.loc, c.spec.loc_drive);
  std::size_t pillars = 0, cars = 0;
  for (const Polygon& p : c.spec.world.polygons) {
    if (p.points.size() != 4) continue;
    const double a = (p.points[1] - p.points[0]).norm(), b = (p.points[2] - p.points[1]).norm();
    pillars += std::abs(a - 0.6) < 1e-6 && std::abs(b - 0.6) < 1e-6;
    cars += std::abs(std::max(a, b) - 4.5) < 0.011 && std::abs(std::min(a, b) - 1.8) < 0.011;
  }
  EXPECT_EQ(pillars, 33u);
  EXPECT_GT(cars, 140u);
  EXPECT_NEAR(c.map.stats.path_length_m, 630.0, 5.0);
  auto under_deck = [](const Pose2& p) { return p.x > 0.5 && p.x < 103.5 && p.y > 0.5 && p.y < 63.5; };
  std::size_t covered = 0;
  for (const GpsFix& f : c.map.drive.gps)
    if (under_deck(truth_at(c.map, f.timestamp_s))) {
      EXPECT_EQ(f.quality, 0);
      ++covered;
    }
  EXPECT_GT(covered, 150u);
  // In from the street, along all four aisles, out to the street again.
  EXPECT_LT(c.map.ground_truth.front().pose.x, -10.0);
  EXPECT_LT(c.map.ground_truth.back().pose.x, -10.0);
  for (double aisle_y : {8.0, 24.0, 40.0, 56.0}) {
    std::size_t along = 0;
    for (const TimedPose& g : c.map.ground_truth)
      along += under_deck(g.pose) && std::abs(g.pose.y - aisle_y) < 2.0 && g.pose.x > 20.0 && g.pose.x < 80.0;
    EXPECT_GT(along, 60u) << "aisle at y = " << aisle_y;
  }
}

TEST(Worlds, CityLoopIsClosedAndDrivenRoundMoreThanOnce) {
  const Simulated& c = world("cityloop");
  expect_consistent(c.map, c.spec.map_drive);
  expect_consistent(c.loc, c.spec.loc_drive);
  EXPECT_TRUE(c.spec.map_drive.path.closed);
  const double lap = Path(c.spec.loc_drive.path).length_m();  // one lap, the localization line
  EXPECT_GT(lap, 1000.0);
  EXPECT_LT(lap, 2000.0);
  EXPECT_NEAR(c.map.stats.path_length_m / lap, 1.15, 0.02);
  // The mapping drive passes its start again after a lap (within the waves' 2.4 m).
  const Pose2 start = c.map.ground_truth.front().pose;
  double closest = 1e9;
  std::size_t i = 0;
  for (double s = 0.0; i + 1 < c.map.ground_truth.size(); ++i) {
    s += translation_distance(c.map.ground_truth[i].pose, c.map.ground_truth[i + 1].pose);
    if (s > 0.8 * lap) closest = std::min(closest, translation_distance(c.map.ground_truth[i + 1].pose, start));
  }
  EXPECT_LT(closest, 2.5);
  EXPECT_GT(c.map.stats.gps_good, 8u);
  EXPECT_GT(c.map.stats.beams.foliage_returns, 0u);
}

// The long route (issue 11, long drives): a serpentine of streets far apart, RTK GPS at
// the entry, every 5 km of path and at the exit, none between.
TEST(Worlds, LongRouteHasAGpsWindowEveryFiveKilometres) {
  const Simulated& r = world("longroute");
  expect_consistent(r.map, r.spec.map_drive);
  expect_consistent(r.loc, r.spec.loc_drive);
  EXPECT_FALSE(r.spec.map_drive.path.closed);
  EXPECT_GT(r.map.stats.path_length_m, 5000.0);
  // The path length at every good fix, in windows split by a gap of more than 100 m.
  std::vector<double> s_at_scan(1, 0.0);
  for (std::size_t i = 0; i + 1 < r.map.ground_truth.size(); ++i)
    s_at_scan.push_back(s_at_scan.back() + translation_distance(r.map.ground_truth[i].pose, r.map.ground_truth[i + 1].pose));
  std::vector<double> window_starts;
  double last = -1e9;
  for (const GpsFix& f : r.map.drive.gps) {
    if (f.quality != 4) continue;
    std::size_t i = 0;
    while (i + 1 < r.map.ground_truth.size() && r.map.ground_truth[i + 1].timestamp_s <= f.timestamp_s) ++i;
    if (s_at_scan[i] - last > 100.0) window_starts.push_back(s_at_scan[i]);
    last = s_at_scan[i];
  }
  ASSERT_EQ(window_starts.size(), 3u);  // entry, 5 km, exit
  EXPECT_LT(window_starts[0], 5.0);
  EXPECT_NEAR(window_starts[1], 5000.0, 5.0);
  EXPECT_GT(window_starts[2], r.map.stats.path_length_m - 25.0);
}

double clearance(const MoverTrack& m, const Pose2& pose, const Eigen::Vector2d& point) {
  if (m.mover().shape == Mover::Shape::kCircle) return (point - pose.translation()).norm() - m.mover().radius_m;
  const Eigen::Vector2d q = pose.inverse().transform(point);
  const double dx = std::max(std::abs(q.x()) - 0.5 * m.mover().length_m, 0.0);
  const double dy = std::max(std::abs(q.y()) - 0.5 * m.mover().width_m, 0.0);
  return dx > 0.0 || dy > 0.0 ? std::hypot(dx, dy) : -1.0;
}

TEST(Worlds, StreetMoversIsTheStreetPlusMovers) {
  const Simulated& moving = world("street-movers");
  const Simulated& street = world("street");
  const World& a = moving.spec.world;
  const World& b = street.spec.world;
  // The static geometry and the drives are street.yaml's, value for value.
  ASSERT_EQ(a.polygons.size(), b.polygons.size());
  for (std::size_t i = 0; i < a.polygons.size(); ++i) {
    ASSERT_EQ(a.polygons[i].points.size(), b.polygons[i].points.size());
    for (std::size_t k = 0; k < a.polygons[i].points.size(); ++k)
      ASSERT_LT((a.polygons[i].points[k] - b.polygons[i].points[k]).norm(), 1e-12);
  }
  ASSERT_EQ(a.circles.size(), b.circles.size());
  ASSERT_EQ(a.foliage.size(), b.foliage.size());
  EXPECT_EQ(a.movers.size(), 45u);
  EXPECT_TRUE(b.movers.empty());
  // Same truth, bit for bit; the scans differ exactly in the beams that met a mover.
  for (const auto& [m, s] : {std::pair{&moving.map, &street.map}, std::pair{&moving.loc, &street.loc}}) {
    ASSERT_EQ(m->ground_truth.size(), s->ground_truth.size());
    std::uint64_t differ = 0;
    for (std::size_t i = 0; i < m->ground_truth.size(); ++i) {
      ASSERT_EQ(bits(m->ground_truth[i].pose.x), bits(s->ground_truth[i].pose.x));
      for (std::size_t k = 0; k < m->drive.scans[i].size(); ++k)
        differ += bits(m->drive.scans[i].ranges_m[k]) != bits(s->drive.scans[i].ranges_m[k]);
    }
    EXPECT_EQ(differ, m->stats.beams.mover_returns);
    const double share = static_cast<double>(m->stats.beams.mover_returns) / static_cast<double>(m->stats.beams.beams);
    EXPECT_GT(share, 0.005);
    EXPECT_LT(share, 0.1);
  }
  // No mover ever meets the vehicle: at every scan of both drives the laser is clear
  // of every mover's shape.
  std::vector<MoverTrack> tracks(a.movers.begin(), a.movers.end());
  double worst = 1e9;
  for (const SimulatedDrive* d : {&moving.map, &moving.loc})
    for (const TimedPose& g : d->ground_truth)
      for (const MoverTrack& m : tracks)
        if (const auto pose = m.pose_at(g.timestamp_s)) worst = std::min(worst, clearance(m, *pose, g.pose.translation()));
  EXPECT_GT(worst, 0.3);
}

TEST(Worlds, StreetGpsFaultsJumpsAtEntryAndExitAndFloatsBetween) {
  const Simulated& faulty = world("street-gps-faults");
  const Simulated& street = world("street");
  const std::vector<GpsFix>& f = faulty.map.drive.gps;
  const std::vector<GpsFix>& n = street.map.drive.gps;
  ASSERT_EQ(f.size(), n.size());
  const geo::LocalFrame frame(faulty.spec.world.origin);
  auto offset = [&](const GpsFix& fix) {
    const Eigen::Vector3d enu = frame.to_enu({fix.latitude_deg, fix.longitude_deg, fix.altitude_m});
    return Eigen::Vector2d(enu.head<2>() - truth_at(faulty.map, fix.timestamp_s).translation());
  };
  const std::size_t exit_jump = f.size() - 3;
  EXPECT_EQ(f[3].quality, 4);
  EXPECT_NEAR(offset(f[3]).norm(), 25.0, 0.2);
  EXPECT_EQ(f[exit_jump].quality, 4);
  EXPECT_NEAR(offset(f[exit_jump]).norm(), 35.0, 0.2);
  EXPECT_NEAR(angle_diff(std::atan2(offset(f[exit_jump]).y(), offset(f[exit_jump]).x()), deg_to_rad(135.0)), 0.0, 0.01);
  EXPECT_EQ(faulty.map.stats.gps_multipath, 2u);
  EXPECT_EQ(faulty.map.stats.gps_float, 15u);  // s = 480-540 m at 4 m/s
  std::size_t floats = 0;
  for (std::size_t k = 0; k < f.size(); ++k) {
    if (f[k].quality == 5) {
      ++floats;
      EXPECT_LT(offset(f[k]).norm(), 5.0 * 0.4 * std::sqrt(2.0));
      EXPECT_NEAR(f[k].hdop, 1.4, 1e-12);
    } else if (k != 3 && k != exit_jump) {  // every other fix is street.yaml's, bit for bit
      EXPECT_EQ(f[k].quality, n[k].quality) << k;
      EXPECT_EQ(bits(f[k].latitude_deg), bits(n[k].latitude_deg)) << k;
    }
  }
  EXPECT_EQ(floats, 15u);
  // The rest of the drive does not notice: the same scans; the localization drive
  // is street.yaml's.
  for (std::size_t i = 0; i < faulty.map.drive.scans.size(); ++i)
    ASSERT_EQ(faulty.map.drive.scans[i].ranges_m, street.map.drive.scans[i].ranges_m);
  ASSERT_EQ(faulty.loc.drive.gps.size(), street.loc.drive.gps.size());
  for (std::size_t k = 0; k < faulty.loc.drive.gps.size(); ++k)
    ASSERT_EQ(bits(faulty.loc.drive.gps[k].latitude_deg), bits(street.loc.drive.gps[k].latitude_deg));
}

}  // namespace
}  // namespace umbra::sim
