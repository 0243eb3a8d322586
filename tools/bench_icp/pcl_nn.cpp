#include "tools/bench_icp/pcl_nn.hpp"

#include <pcl/kdtree/kdtree_flann.h>
#include <pcl/point_types.h>

#include <chrono>

#include "registration/kdtree2d.hpp"

namespace umbra::tools {

NnTiming time_nearest_neighbours(const std::vector<ScanPoints>& scans) {
  using Clock = std::chrono::steady_clock;
  NnTiming out;
  double ours = 0.0, theirs = 0.0, checksum = 0.0;
  std::size_t queries = 0;
  std::vector<int> index(1);
  std::vector<float> dist(1);
  for (std::size_t k = 1; k < scans.size(); ++k) {
    const auto& ref = scans[k - 1].points;
    const auto& src = scans[k].points;
    if (ref.empty() || src.empty()) continue;
    pcl::PointCloud<pcl::PointXY>::Ptr cloud(new pcl::PointCloud<pcl::PointXY>);
    for (const auto& p : ref) {
      pcl::PointXY q;
      q.x = static_cast<float>(p.x()), q.y = static_cast<float>(p.y());
      cloud->push_back(q);
    }
    pcl::KdTreeFLANN<pcl::PointXY> flann;
    flann.setInputCloud(cloud);
    const registration::KdTree2D tree(ref);
    auto t0 = Clock::now();
    for (const auto& p : src) {
      double d2 = 0.0;
      checksum += tree.nearest(p, 1e9, &d2) >= 0 ? d2 : 0.0;
    }
    auto t1 = Clock::now();
    for (const auto& p : src) {
      pcl::PointXY q;
      q.x = static_cast<float>(p.x()), q.y = static_cast<float>(p.y());
      flann.nearestKSearch(q, 1, index, dist);
      checksum -= static_cast<double>(dist[0]);
    }
    auto t2 = Clock::now();
    ours += std::chrono::duration<double, std::micro>(t1 - t0).count();
    theirs += std::chrono::duration<double, std::micro>(t2 - t1).count();
    queries += src.size();
  }
  (void)checksum;
  if (queries) out.ours_us = ours / static_cast<double>(queries), out.pcl_us = theirs / static_cast<double>(queries);
  return out;
}

}  // namespace umbra::tools
