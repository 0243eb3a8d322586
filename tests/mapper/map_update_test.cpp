// mapper --update (mapper/map_update.hpp): the priors of an old drive together hold it
// as firmly as prior_anchors of its frames per GPS window its kept fixes span.
#include "mapper/map_update.hpp"

#include <gtest/gtest.h>

#include <Eigen/Cholesky>

namespace umbra::mapper {
namespace {

// An old map of two drives, `per_drive` frames each with position sigma 0.1 m; drive 0
// kept fixes in two windows (three fixes 100 s apart), drive 1 none.
Map old_map(int per_drive) {
  Map m;
  m.georeferenced = true;
  m.drives = {"a", "b"};
  for (std::uint32_t d = 0; d < 2; ++d)
    for (int k = 0; k < per_drive; ++k) {
      MapFrame f;
      f.id = static_cast<std::uint32_t>(m.frames.size());
      f.timestamp_s = 1000.0 * d + k;
      f.pose = Pose2(k, 10.0 * d, 0.0);
      f.covariance = Eigen::Vector3d(0.01, 0.01, 1e-4).asDiagonal();
      f.drive = d;
      m.frames.push_back(f);
    }
  for (double t : {0.0, 1.0, 30.0}) {  // windows split by a gap of more than 20 s
    MapFix x;
    x.frame = static_cast<std::uint32_t>(t);
    x.timestamp_s = t;
    x.position_m = Eigen::Vector2d(t, 0.0);
    x.covariance = Eigen::Matrix2d::Identity() * 4e-4;
    m.fixes.push_back(x);
  }
  return m;
}

// Sum over a drive's priors of tr(position covariance^-1).
double prior_information(const DriveSet& set, int drive) {
  double sum = 0.0;
  for (const auto& p : set.priors)
    if (set.frames[static_cast<std::size_t>(p.frame)].drive == drive)
      sum += p.covariance.topLeftCorner<2, 2>().llt().solve(Eigen::Matrix2d::Identity()).trace();
  return sum;
}

TEST(MapUpdate, TheOldDrivesPriorsAreWorthTheirAnchorsPerKeptWindow) {
  DriveSet set;
  UpdateConfig config;
  config.prior_anchors = 1.0;
  add_old_map(&set, old_map(40), "old.map", config);
  ASSERT_EQ(set.priors.size(), 80u);
  EXPECT_EQ(set.gps.size(), 3u);
  const double one_frame = 2.0 / 0.01;  // tr of a frame's position information
  EXPECT_NEAR(prior_information(set, 0) / one_frame, 2.0, 0.02) << "two windows kept";
  EXPECT_NEAR(prior_information(set, 1) / one_frame, 1.0, 0.01) << "no fixes: one window's worth";

  DriveSet twenty;
  config.prior_anchors = 20.0;
  add_old_map(&twenty, old_map(40), "old.map", config);
  EXPECT_NEAR(prior_information(twenty, 1) / one_frame, 20.0, 0.2);
  EXPECT_NEAR(prior_information(twenty, 0) / one_frame, 40.0, 0.4) << "never above the frames' own";
}

}  // namespace
}  // namespace umbra::mapper
