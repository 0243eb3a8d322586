// The example map in maps/ (written by an earlier build, kept as written) must stay
// readable: a reader change that breaks version-1 files fails here.
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <cmath>
#include <string>

#include "io/map_file.hpp"

namespace umbra {
namespace {

TEST(ExampleMap, StreetMapReadsAndIsSane) {
  const std::string path = std::string(UMBRA_SOURCE_DIR) + "/maps/street.map";
  io::MapInfo info;
  const Map map = io::read_map(path, &info);
  EXPECT_TRUE(map.georeferenced);
  EXPECT_NEAR(map.origin.latitude_deg, 31.2005, 1e-3);
  EXPECT_NEAR(map.origin.longitude_deg, 121.431, 1e-3);
  ASSERT_EQ(map.frames.size(), 808u);
  std::size_t points = 0;
  double path_m = 0.0;
  for (std::size_t k = 0; k < map.frames.size(); ++k) {
    const MapFrame& f = map.frames[k];
    points += f.scan.size();
    ASSERT_EQ(f.scan.normals.size(), f.scan.points.size()) << k;
    if (k > 0) path_m += translation_distance(f.pose, map.frames[k - 1].pose);
    ASSERT_TRUE(std::isfinite(f.pose.x) && std::isfinite(f.pose.y) && std::isfinite(f.pose.heading)) << k;
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(f.covariance);
    ASSERT_EQ(eig.info(), Eigen::Success) << k;
    EXPECT_GT(eig.eigenvalues().minCoeff(), 0.0) << "frame " << k << " covariance not positive definite";
  }
  EXPECT_EQ(points, 140486u);
  EXPECT_NEAR(path_m, 1022.6, 1.0);  // umbra-map info: path length 1022.6 m
}

}  // namespace
}  // namespace umbra
