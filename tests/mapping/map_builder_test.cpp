// End to end on a synthetic city block with exact answers: the vehicle drives twice
// around an inner building, odometry has a scale error and a turn bias, GPS is only at
// the entry and the exit. The map must recover the true frame poses.
#include <gtest/gtest.h>

#include <random>
#include <utility>

#include "mapping/map_builder.hpp"
#include "scan/preprocess.hpp"
#include "support/synthetic_world.hpp"

namespace umbra::mapping {
namespace {

using umbra::testing::World;

struct SyntheticDrive {
  std::vector<KeyFrame> frames;
  std::vector<GpsObservation> gps;
  std::vector<Pose2> truth;
};

SyntheticDrive make_drive_along(std::vector<Pose2> truth, bool with_gps) {
  const World world = umbra::testing::city_block_world();
  SyntheticDrive d;
  d.truth = std::move(truth);
  std::mt19937 rng(17);
  std::normal_distribution<double> n(0.0, 1.0);
  umbra::testing::LaserSpec laser;
  laser.range_noise_m = 0.01;
  Pose2 odometry;  // 2 % scale error, 1 degree per 10 m turn bias, small noise
  for (std::size_t k = 0; k < d.truth.size(); ++k) {
    if (k > 0) {
      const Pose2 step = d.truth[k - 1].between(d.truth[k]);
      const double len = std::hypot(step.x, step.y);
      odometry = odometry * Pose2(1.02 * step.x + 0.005 * n(rng), 1.02 * step.y + 0.005 * n(rng),
                                  step.heading + deg_to_rad(0.1) * len + 0.001 * n(rng));
    }
    const double t = 100.0 + static_cast<double>(k);
    const LaserScan scan = umbra::testing::make_scan(world, d.truth[k], laser, static_cast<unsigned>(k + 1));
    d.frames.push_back({t, odometry, scan::preprocess(scan, SensorMounting{}, scan::PreprocessConfig{}).points});
    const bool entry = k < 12, exit = k + 12 >= d.truth.size();
    if (with_gps && (entry || exit)) {
      GpsObservation g;
      g.timestamp_s = t;
      g.odometry = odometry;
      g.position_m = d.truth[k].translation() + Eigen::Vector2d(0.02 * n(rng), 0.02 * n(rng));
      g.covariance = Eigen::Matrix2d::Identity() * 0.02 * 0.02;
      d.gps.push_back(g);
    }
  }
  return d;
}

SyntheticDrive make_drive(bool with_gps) { return make_drive_along(umbra::testing::two_laps_around_the_block(), with_gps); }

// Laps around the block of city_block_world(), each on its own lateral line: lap L drives
// the rectangle (10,10)-(70,40) moved inwards by offsets_m[L], a pose every 1 m, turning
// on the spot at the corners like two_laps_around_the_block().
std::vector<Pose2> laps_on_lines(const std::vector<double>& offsets_m) {
  std::vector<Pose2> out;
  double heading = 0.0;
  for (double o : offsets_m) {
    const std::vector<Eigen::Vector2d> corners = {{10 + o, 10 + o}, {70 - o, 10 + o}, {70 - o, 40 - o}, {10 + o, 40 - o}};
    for (std::size_t c = 0; c < 4; ++c) {
      const Eigen::Vector2d a = corners[c], b = corners[(c + 1) % 4];
      const int steps = static_cast<int>(std::round((b - a).norm()));
      for (int s = 0; s < steps; ++s) {
        const Eigen::Vector2d p = a + (b - a) * s / steps;
        out.emplace_back(p.x(), p.y(), heading);
      }
      for (int t = 0; t < 3; ++t) out.emplace_back(b.x(), b.y(), heading = wrap_angle(heading + kPi / 6));
    }
  }
  return out;
}

// The true poses of the frames that became map frames.
std::vector<Pose2> truth_of_map_frames(const SyntheticDrive& d, const MappingResult& r) {
  std::vector<Pose2> out;
  for (std::size_t k : r.map_frames) out.push_back(d.truth.at(k));
  return out;
}

// The largest translation and heading distance between two pose lists of one size.
std::pair<double, double> worst_distance(const std::vector<Pose2>& a, const std::vector<Pose2>& b) {
  double worst_m = 0.0, worst_rad = 0.0;
  for (std::size_t k = 0; k < a.size(); ++k) {
    worst_m = std::max(worst_m, translation_distance(a[k], b[k]));
    worst_rad = std::max(worst_rad, heading_distance(a[k], b[k]));
  }
  return {worst_m, worst_rad};
}

double rmse(const std::vector<Pose2>& a, const std::vector<Pose2>& b) {
  double s = 0.0;
  for (std::size_t k = 0; k < a.size(); ++k) s += std::pow(translation_distance(a[k], b[k]), 2);
  return std::sqrt(s / static_cast<double>(a.size()));
}

TEST(MapBuilder, RecoversTheTruePosesOfAGeoreferencedLoop) {
  const SyntheticDrive d = make_drive(true);
  const MappingResult r = build_map(d.frames, d.gps, MappingConfig{});
  ASSERT_TRUE(r.ok) << r.message;
  EXPECT_TRUE(r.georeferenced);
  const std::vector<Pose2> truth = truth_of_map_frames(d, r);
  ASSERT_EQ(r.poses.size(), truth.size());
  EXPECT_GT(rmse(r.initial_poses, truth), 2.0);  // dead reckoning is far off ...
  EXPECT_LT(rmse(r.poses, truth), 0.05);         // ... the map within 5 cm RMS
  double worst_heading = 0.0;
  for (std::size_t k = 0; k < truth.size(); ++k) worst_heading = std::max(worst_heading, heading_distance(r.poses[k], truth[k]));
  EXPECT_LT(rad_to_deg(worst_heading), 0.5);
  EXPECT_GT(r.loops.kept, 0u);  // the second lap closed onto the first
  EXPECT_TRUE(r.final_solve.converged);
  EXPECT_LE(r.final_solve.rounds, 5);
  ASSERT_EQ(r.covariances.size(), truth.size());
  for (const auto& c : r.covariances) EXPECT_GE(c.diagonal().minCoeff(), 0.0);
}

// The solves before the final one only find outliers and variance factors: stopped at a
// tenth of a millimetre they take fewer rounds, and the final solve, converged to the
// optimiser's own tolerances, lands where the strict working solves lead (same map).
TEST(MapBuilder, LooserWorkingSolvesTakeFewerRoundsAndLeaveTheMap) {
  const SyntheticDrive d = make_drive(true);
  MappingConfig strict;
  strict.working_convergence_m = strict.optimizer.convergence_translation_m;
  strict.working_convergence_deg = rad_to_deg(strict.optimizer.convergence_heading_rad);
  const MappingResult s = build_map(d.frames, d.gps, strict);
  const MappingResult w = build_map(d.frames, d.gps, MappingConfig{});
  ASSERT_TRUE(s.ok && w.ok) << s.message << w.message;
  EXPECT_LT(w.working_rounds, s.working_rounds);
  EXPECT_GT(w.working_rounds, 0u);
  EXPECT_TRUE(w.final_solve.converged);
  ASSERT_EQ(w.poses.size(), s.poses.size());
  const auto [worst_m, worst_rad] = worst_distance(w.poses, s.poses);
  EXPECT_LT(worst_m, 1e-3);
  EXPECT_LT(rad_to_deg(worst_rad), 0.01);
  EXPECT_LT(rmse(w.poses, truth_of_map_frames(d, w)), 0.05);
}

// The scan adjustment leaves the registrations out; when they contradict the adjusted map
// (here: any disagreement at all, by a limit of 1e-9) it is undone, and the map is the
// final solve's, exactly as without the adjustment. With the default limit it is kept.
TEST(MapBuilder, TheScanAdjustmentIsUndoneWhenTheRegistrationsContradictIt) {
  const SyntheticDrive d = make_drive(true);
  MappingConfig off, strict;
  off.scan_adjustment.enabled = false;
  strict.scan_adjustment_max_registration_d2 = 1e-9;
  const MappingResult kept = build_map(d.frames, d.gps, MappingConfig{});
  const MappingResult undone = build_map(d.frames, d.gps, strict);
  const MappingResult solved = build_map(d.frames, d.gps, off);
  ASSERT_TRUE(kept.ok && undone.ok && solved.ok) << kept.message << undone.message << solved.message;
  EXPECT_FALSE(kept.scan_adjustment_undone);
  EXPECT_TRUE(undone.scan_adjustment_undone);
  EXPECT_GT(kept.agreement_adjusted.links, 10u);
  EXPECT_GT(undone.agreement_adjusted.median_d2, 1e-9);
  EXPECT_LT(kept.agreement_adjusted.median_d2, MappingConfig{}.scan_adjustment_max_registration_d2);
  ASSERT_EQ(undone.poses.size(), solved.poses.size());
  ASSERT_EQ(kept.poses.size(), solved.poses.size());
  EXPECT_LT(worst_distance(undone.poses, solved.poses).first, 1e-12);
  EXPECT_GT(worst_distance(kept.poses, solved.poses).first, 1e-4);  // the adjustment does move the poses it keeps
  EXPECT_LT(rmse(kept.poses, truth_of_map_frames(d, kept)), 0.05);
}

TEST(MapBuilder, WithoutGpsTheMapIsInTheOdometryFrameFromTheFirstPose) {
  const SyntheticDrive d = make_drive(false);
  const MappingResult r = build_map(d.frames, d.gps, MappingConfig{});
  ASSERT_TRUE(r.ok) << r.message;
  EXPECT_FALSE(r.georeferenced);
  EXPECT_LT(translation_distance(r.poses.front(), d.frames.front().odometry), 1e-6);  // first pose held
  // The shape is right: truth seen from the first pose.
  std::vector<Pose2> truth_from_first;
  for (const auto& p : truth_of_map_frames(d, r)) truth_from_first.push_back(d.truth.front().between(p));
  EXPECT_LT(rmse(r.poses, truth_from_first), 0.10);
}

// The second lap drives over the first one's frames: with the frame budget most of its
// frames only revisit a map frame's place, the map holds about one lap, and it is as
// good as the map of every frame.
TEST(MapBuilder, TheSecondLapRefinesTheFirstInsteadOfDoublingIt) {
  const SyntheticDrive d = make_drive(true);
  MappingConfig all;
  all.budget.enabled = false;
  const MappingResult every = build_map(d.frames, d.gps, all);
  const MappingResult budget = build_map(d.frames, d.gps, MappingConfig{});
  ASSERT_TRUE(every.ok && budget.ok);
  EXPECT_EQ(every.map_frames.size(), d.frames.size());
  EXPECT_EQ(every.revisits, 0u);
  EXPECT_GT(budget.revisits, d.frames.size() / 4);
  EXPECT_EQ(budget.map_frames.size() + budget.revisits, d.frames.size());
  EXPECT_LT(rmse(budget.poses, truth_of_map_frames(d, budget)), 0.05);
  for (const auto& e : budget.edges) {  // edges are between map frames
    EXPECT_LT(static_cast<std::size_t>(e.to), budget.map_frames.size());
    EXPECT_LT(static_cast<std::size_t>(e.from), budget.map_frames.size());
  }
}

// Four laps, each on another lateral line (up to 1.2 m apart, as a driver keeps to a lane
// but not to a line): the map grows with the area, not with the laps. Later laps revisit
// the first one's places (the map frame nearest where their closures put them, not only
// the map frame a closure reached), a pass refines it, the later ones are ghosts that
// follow the drive on the map alone, and the ghosts cost the map nothing.
TEST(MapBuilder, LapsOnOtherLinesRevisitTheFirstLapsPlaces) {
  const SyntheticDrive d = make_drive_along(laps_on_lines({0.0, 1.2, -1.2, 0.8}), true);
  const std::size_t lap = d.frames.size() / 4;
  MappingConfig config;
  config.budget.gps_lead_m = 50.0;  // the drive is shorter than the default: ghosts up to 50 m before the exit
  const MappingResult r = build_map(d.frames, d.gps, config);
  ASSERT_TRUE(r.ok) << r.message;
  EXPECT_LE(r.map_frames.size(), lap + lap / 10);  // about one lap of map frames
  EXPECT_EQ(r.map_frames.size() + r.revisits, d.frames.size());
  EXPECT_GT(r.ghosts, lap);        // laps 3 and 4, mostly
  EXPECT_GT(r.followed, lap / 2);  // most of them placed like the localizer does
  EXPECT_LT(r.costs.full_steps, d.frames.size() - lap / 2);
  // GPS only at the entry and the exit, four laps apart: the middle of the lap is
  // held by the laps' closures alone (0.08 m with no ghosts at all, 0.08 m with them).
  EXPECT_GT(rmse(r.initial_poses, truth_of_map_frames(d, r)), 2.0);
  EXPECT_LT(rmse(r.poses, truth_of_map_frames(d, r)), 0.10);
  for (const auto& e : r.edges) EXPECT_LT(static_cast<std::size_t>(std::max(e.from, e.to)), r.map_frames.size());
}

// The share of visitor passes follows the map's uncertainty (budget.thin_sigma_m): where
// every map frame's marginal is above the level (1 mm), laps 3 and 4 stay visitors (their
// passes 2 and 3, the cap); where none is (1 km), they are ghosts as with the fixed share.
TEST(MapBuilder, AThinMapKeepsItsVisitorsAWellKnownOneGetsGhosts) {
  const SyntheticDrive d = make_drive_along(laps_on_lines({0.0, 1.2, -1.2, 0.8}), true);
  const std::size_t lap = d.frames.size() / 4;
  MappingConfig config;
  config.budget.gps_lead_m = 50.0;
  // The marginals come from the whole-network solves while registering: here the laps'
  // closures correct too little for any solve, so every closure solves (the whole network
  // for a closure onto a place not revisited before, at most once per 25 m).
  config.loops.reoptimise_correction_m = 0.0;
  config.budget.thin_max_passes = 1;  // the fixed share alone
  const MappingResult fixed = build_map(d.frames, d.gps, config);
  config.budget.thin_max_passes = 3;
  config.budget.thin_sigma_m = 1000.0;
  const MappingResult known = build_map(d.frames, d.gps, config);
  config.budget.thin_sigma_m = 0.001;
  const MappingResult thin = build_map(d.frames, d.gps, config);
  ASSERT_TRUE(fixed.ok && known.ok && thin.ok) << fixed.message << known.message << thin.message;
  EXPECT_EQ(fixed.costs.marginal_solves, 0u);  // the rule off reads no marginals
  EXPECT_GT(known.costs.marginal_solves, 0u);
  EXPECT_EQ(known.costs.thin_visitors, 0u);
  EXPECT_EQ(known.ghosts, fixed.ghosts);
  EXPECT_GT(fixed.ghosts, lap);
  EXPECT_GT(thin.costs.thin_visitors, lap);
  EXPECT_EQ(thin.ghosts, 0u);
  EXPECT_EQ(thin.map_frames.size() + thin.revisits, d.frames.size());
  EXPECT_LT(rmse(thin.poses, truth_of_map_frames(d, thin)), 0.10);
}

// Within budget.gps_lead_m before a GPS window no frame is a ghost when the chain into the
// exit window is trusted that far (gps_lead_sigma_m): the whole 768 m drive here.
TEST(MapBuilder, NoGhostsOnTheWayIntoAGpsWindow) {
  const SyntheticDrive d = make_drive_along(laps_on_lines({0.0, 1.2, -1.2, 0.8}), true);
  MappingConfig config;
  config.budget.gps_lead_m = 1000.0;
  config.budget.gps_lead_sigma_m = 1000.0;
  const MappingResult r = build_map(d.frames, d.gps, config);
  ASSERT_TRUE(r.ok) << r.message;
  EXPECT_EQ(r.ghosts, 0u);
  EXPECT_GT(r.revisits, d.frames.size() / 2);  // the later laps still only revisit
  EXPECT_LT(rmse(r.poses, truth_of_map_frames(d, r)), 0.10);
  EXPECT_DOUBLE_EQ(r.costs.gps_lead_m, 1000.0);
}

// The lead into a GPS window is where the chain of consecutive registrations into it has
// grown to gps_lead_sigma_m: a few tens of metres at 0.2 m, longer for a looser sigma, and
// ghosts before it, never within it.
TEST(MapBuilder, TheLeadIntoAGpsWindowIsWhereTheChainsUncertaintyReachesItsSigma) {
  const SyntheticDrive d = make_drive_along(laps_on_lines({0.0, 1.2, -1.2, 0.8}), true);
  MappingConfig config;
  config.budget.gps_lead_m = 1000.0;
  const MappingResult tight = build_map(d.frames, d.gps, config);
  config.budget.gps_lead_sigma_m = 1.0;
  const MappingResult loose = build_map(d.frames, d.gps, config);
  ASSERT_TRUE(tight.ok && loose.ok) << tight.message << loose.message;
  EXPECT_GT(tight.costs.gps_lead_m, 1.0);
  EXPECT_LT(tight.costs.gps_lead_m, 200.0);
  EXPECT_GT(loose.costs.gps_lead_m, tight.costs.gps_lead_m);
  EXPECT_GT(tight.ghosts, 0u);
  EXPECT_GE(tight.ghosts, loose.ghosts);
  EXPECT_LT(rmse(tight.poses, truth_of_map_frames(d, tight)), 0.10);
}

TEST(MapBuilder, TooFewFramesIsAnErrorNotACrash) {
  const MappingResult r = build_map({}, {}, MappingConfig{});
  EXPECT_FALSE(r.ok);
  EXPECT_NE(r.message.find("at least 2 frames"), std::string::npos);
}

}  // namespace
}  // namespace umbra::mapping
